#pragma once
// People's walk at five speeds (Schwartz, Rozumalski & Trost 2008, J Biomech 41(8):1639-1650): the mean and
// 1 SD of the sagittal hip, knee and ankle over the cycle for each speed group, with the group's dimensionless
// speed, step length and stance, and a walk's curves judged against a group the way the speed sweep is.
#include <array>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/cycle.hpp"

namespace fuzzygait::motion {

struct SpeedGroup {
  std::string name;                 // very_slow, slow, free, fast, very_fast
  double speed = 0.0;               // v / sqrt(g L)
  double step_leg_lengths = 0.0;    // s / L
  double foot_off_percent = 0.0;    // stance, % of the cycle
  // The hip's vertical excursion people show, in leg lengths, where it is known (NaN elsewhere): at free speed
  // 3.5-5.5 cm for a 0.93 m leg, about Winter's (2009) 4.8 cm at 1.43 m/s.
  double excursion_min_leg_lengths = std::numeric_limits<double>::quiet_NaN();
  double excursion_max_leg_lengths = std::numeric_limits<double>::quiet_NaN();
  JointCurves mean, sd;             // degrees; the hip relative to a pelvis tilted about 12 deg forward
};

// The five groups' published figures (speed, step, foot off) with the curves read from a table in the form
// of schwartz2008_all_planes.csv (angle,percent_cycle, then mean and sd per group; hip_flexion,
// knee_flexion and ankle_dorsiflexion rows are used, '#' comment lines allowed).
Result<std::vector<SpeedGroup>> read_speed_groups(const std::filesystem::path& path);
// The same from the table's text (file names it in messages).
Result<std::vector<SpeedGroup>> parse_speed_groups(std::string_view text, const std::string& file);

struct GroupFit {
  double rmse_deg = 0.0, r = 0.0;
  double inside_sd = 0.0;  // share of the cycle (0..1) within the group's mean +- 1 SD
};

struct GroupComparison {
  GroupFit hip, knee, ankle;  // the hip with its mean offset removed (Schwartz's pelvis is tilted)
  double swing_knee_peak_deg = 0.0, group_swing_knee_peak_deg = 0.0;  // of the mean curves
  double knee_loading_peak_deg = 0.0, group_knee_loading_peak_deg = 0.0;  // the knee's peak in 0-25 %
};

GroupComparison compare_with_group(const JointCurves& walk, const SpeedGroup& group);

}  // namespace fuzzygait::motion
