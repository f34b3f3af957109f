#pragma once
// curves.csv and events.csv: the cycle-normalized mean curves and the gait events of a walk, written the
// same way for a synthesized walk and for an analyzed capture so the two can be plotted together.
//   curves.csv: header percent_stride,L_hip_deg,L_knee_deg,L_ankle_deg,R_hip_deg,R_knee_deg,R_ankle_deg,
//               winter_hip_deg,winter_knee_deg,winter_ankle_deg; 101 rows, 0..100 % (heel strike to heel
//               strike, mean over strides after the first); a leg without strides has empty fields.
//   events.csv: header frame,time_s,side,event (side L or R, event heel_strike or toe_off), by frame.
#include <array>
#include <filesystem>
#include <string>

#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/gait_events.hpp"

namespace fuzzygait::motion {

// Each leg's mean curves over its own strides (cycle.hpp).
std::array<JointCurves, 2> leg_curves(const Clip& clip, const GaitEvents& events);

std::string format_curves_csv(const std::array<JointCurves, 2>& legs);
std::string write_curves_csv(const std::filesystem::path& path, const std::array<JointCurves, 2>& legs);

std::string format_events_csv(const Clip& clip, const GaitEvents& events);
std::string write_events_csv(const std::filesystem::path& path, const Clip& clip, const GaitEvents& events);

}  // namespace fuzzygait::motion
