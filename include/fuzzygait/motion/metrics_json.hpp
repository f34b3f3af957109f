#pragma once
// metrics.json: every figure of a walk with its unit in the key name, the same file for a synthesized
// walk and for an analyzed capture. NaN and infinity (a figure without events) are written as null.
#include <filesystem>
#include <optional>
#include <string>

#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/reference_curves.hpp"

namespace fuzzygait::motion {

struct WalkReport {
  GaitMetrics gait;
  std::optional<PhysicalChecks> checks;  // absent for a capture (no terrain to judge against)
  CurveComparison winter;                // both legs' mean curves against Winter (2009)
  CurveComparison winter_left, winter_right;
  double leg_length_m = 0.0;
};

// Everything measure_gait, check_physics and compare_joint_curves give for one walk.
WalkReport make_walk_report(const Clip& clip, const TerrainPolyline* terrain);

std::string format_metrics_json(const WalkReport& report);
std::string write_metrics_json(const std::filesystem::path& path, const WalkReport& report);

}  // namespace fuzzygait::motion
