#pragma once
// Gait events (heel strike, toe off) per leg and the strides between them. A synthesized walk carries
// contact flags; a capture gets them from foot kinematics (detect_contacts), so both are judged the same
// way from then on (gait_facts.md, "define and compute them the same way on reference and output").
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::motion {

struct LegEvents {
  std::vector<std::size_t> heel_strikes;  // frames where contact begins (0 -> 1)
  std::vector<std::size_t> toe_offs;      // frames where contact ends (1 -> 0): first frame in swing
};

struct GaitEvents {
  std::array<LegEvents, 2> legs;  // [kLeft], [kRight]
};

// One stride of one leg: heel strike to the next heel strike of the same leg.
struct Stride {
  int side = kLeft;
  std::size_t begin_frame = 0;    // heel strike
  std::size_t toe_off_frame = 0;  // first swing frame inside the stride
  std::size_t end_frame = 0;      // next heel strike
};

GaitEvents events_from_contacts(const Clip& clip);
// Strides of one leg, in order; only complete ones (heel strike, toe off, heel strike).
std::vector<Stride> strides_of(const LegEvents& events, int side);
// The strides of steady walking: those lasting 2/3 to 3/2 of the median stride. A capture's pauses and
// stops (a "stride" spanning a rest) would otherwise count; a steady synthesized walk keeps them all.
std::vector<Stride> steady_strides(std::vector<Stride> strides);

// Contact from foot kinematics, for captures: a foot point (ankle or ball) is in contact while it is
// within `height_above_ground_m` of the local ground (its lowest height within +-`ground_window_s`) and
// moving slower than `speed_m_per_s` horizontally. Runs shorter than `min_run_s` are merged away.
struct ContactDetection {
  double height_above_ground_m = 0.05;  // gait_facts.md: "with a 5 cm height threshold"
  double speed_m_per_s = 0.5;           // stance foot moves 3-11 cm/s in the captures, swing ~2-4 m/s
  double ground_window_s = 0.3;         // short enough that a slope's rise does not lift the ground
  double min_run_s = 0.06;
};

// Per frame, the two points of one foot the detection looks at: heights (m, up) and horizontal speeds (m/s).
struct FootSample {
  double ankle_height_m = 0.0, ankle_speed_m_per_s = 0.0;
  double ball_height_m = 0.0, ball_speed_m_per_s = 0.0;
};

// Contact flags of one foot over a clip (1 = supporting).
std::vector<char> detect_foot_contact(std::span<const FootSample> samples, double fps,
                                      const ContactDetection& settings = {});

// Sets every frame's contact flags from the leg point positions.
void detect_contacts(Clip& clip, const ContactDetection& settings = {});

}  // namespace fuzzygait::motion
