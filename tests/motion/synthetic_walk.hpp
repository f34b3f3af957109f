#pragma once
// A kinematically exact walk for the tests: each foot flat on level ground while in contact (so it cannot
// slide or sink), a sine arc in swing, the knee placed by two-link inverse kinematics so every segment
// stays rigid. Its events, steps and stance fraction are known in closed form.
#include <algorithm>
#include <cmath>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::testing {

struct SyntheticWalk {
  double fps = 100.0;
  double step_m = 0.6;
  double stride_s = 1.0;  // heel strike to heel strike of one leg
  double stance_fraction = 0.6;
  double swing_height_m = 0.06;
  double root_height_m = 0.80;
  double ground_m = 0.0;
  int strides = 4;
};

inline Vec2 knee_from_ik(Vec2 hip, Vec2 ankle, double thigh, double shank) {
  const Vec2 to_ankle = ankle - hip;
  const double d = to_ankle.length();
  const double cos_a = std::clamp((thigh * thigh + d * d - shank * shank) / (2.0 * thigh * d), -1.0, 1.0);
  const double a = std::acos(cos_a);
  const Vec2 u = to_ankle * (1.0 / d);
  // Rotating the hip-ankle direction counter-clockwise puts the knee forward of it.
  return hip + Vec2{u.x * std::cos(a) - u.y * std::sin(a), u.x * std::sin(a) + u.y * std::cos(a)} * thigh;
}

// Heel position of one leg at time t; `phase_offset` 0 for the left leg, 0.5 for the right.
inline Vec2 heel_at(const SyntheticWalk& w, double t, double phase_offset, bool& contact) {
  const double cycles = t / w.stride_s + phase_offset;
  const double k = std::floor(cycles);
  const double u = cycles - k;
  // The foot is planted at stride k at x = 2 step k + (its offset), so the right leg lands one step ahead.
  const double planted = 2.0 * w.step_m * (k - phase_offset) + w.step_m * 0.5;
  contact = u < w.stance_fraction;
  if (contact) return {planted, w.ground_m};
  const double s = (u - w.stance_fraction) / (1.0 - w.stance_fraction);
  const double smooth = 0.5 - 0.5 * std::cos(kPi * s);
  return {planted + 2.0 * w.step_m * smooth, w.ground_m + w.swing_height_m * std::sin(kPi * s)};
}

inline motion::Clip make_synthetic_walk(const SyntheticWalk& w) {
  motion::Clip clip;
  clip.fps = w.fps;
  const auto& b = clip.body;
  const int frames = static_cast<int>(std::lround(w.strides * w.stride_s * w.fps)) + 1;
  const double speed = 2.0 * w.step_m / w.stride_s;
  for (int i = 0; i < frames; ++i) {
    motion::Frame f;
    f.time_s = i / w.fps;
    // The root is over each ankle at the middle of that foot's stance, so both feet stay reachable.
    f.root = {speed * f.time_s + b.heel_back_m + w.step_m * (0.5 - w.stance_fraction),
              w.ground_m + w.root_height_m};
    for (int side = 0; side < 2; ++side) {
      motion::LegFrame& leg = f.legs[side];
      leg.heel = heel_at(w, f.time_s, side == motion::kLeft ? 0.0 : 0.5, leg.contact);
      leg.ankle = leg.heel + Vec2{b.heel_back_m, b.ankle_height_m};
      leg.ball = leg.heel + Vec2{b.heel_back_m + b.ball_forward_m, 0.0};
      leg.toe = leg.ball + Vec2{b.toe_m, 0.0};
      leg.hip = f.root;
      leg.knee = knee_from_ik(leg.hip, leg.ankle, b.thigh_m, b.shank_m);
      const Vec2 thigh = leg.knee - leg.hip;
      const Vec2 shank = leg.ankle - leg.knee;
      leg.hip_deg = radians_to_degrees(std::atan2(thigh.x, -thigh.y));
      leg.knee_deg = radians_to_degrees(std::atan2(cross(shank, thigh), dot(thigh, shank)));
      leg.ankle_deg = radians_to_degrees(std::atan2(-shank.x, -shank.y));
    }
    clip.frames.push_back(f);
  }
  return clip;
}

}  // namespace fuzzygait::testing
