#pragma once
// A small walk-like Clip for tests that must not wait for the gait layer: sinusoidal joint angles with
// about Winter's ranges, points from the body layer's forward kinematics, contact for 60 % of each stride.
#include <cmath>

#include "fuzzygait/body/kinematics.hpp"
#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::testing {

inline motion::Clip synthetic_walk(double duration_s = 2.0, double fps = 60.0, double stride_s = 1.0) {
  motion::Clip clip;
  clip.fps = fps;
  const auto frame_count = static_cast<std::size_t>(duration_s * fps) + 1;
  for (std::size_t i = 0; i < frame_count; ++i) {
    motion::Frame frame;
    frame.time_s = static_cast<double>(i) / fps;
    frame.root = {1.3 * frame.time_s, clip.body.leg_length_m() - 0.03};
    frame.trunk_pitch_deg = 2.0;
    for (int side : {motion::kLeft, motion::kRight}) {
      const double phase = std::fmod(frame.time_s / stride_s + (side == motion::kLeft ? 0.5 : 0.0), 1.0);
      const double w = 2 * kPi * phase;
      auto& leg = frame.legs[side];
      leg.hip_deg = 8.0 + 16.0 * std::cos(w);
      leg.knee_deg = 30.0 - 28.0 * std::cos(w - 0.5);
      leg.ankle_deg = 5.0 * std::sin(w);
      leg.ball_deg = phase > 0.5 && phase < 0.6 ? 20.0 : 0.0;
      leg.contact = phase < 0.6;
      const body::LegAngles angles{degrees_to_radians(leg.hip_deg), degrees_to_radians(leg.knee_deg),
                                   degrees_to_radians(leg.ankle_deg), degrees_to_radians(leg.ball_deg)};
      const auto points = body::leg_points(clip.body, frame.root, degrees_to_radians(frame.trunk_pitch_deg), angles);
      leg.hip = points.hip;
      leg.knee = points.knee;
      leg.ankle = points.ankle;
      leg.heel = points.heel;
      leg.ball = points.ball;
      leg.toe = points.toe;
    }
    clip.frames.push_back(frame);
  }
  return clip;
}

}  // namespace fuzzygait::testing
