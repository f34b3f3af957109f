#include "fuzzygait/body/joint_limits.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace fuzzygait::body {
namespace {

void check_range(Diagnostics& problems, const char* joint, const JointRangeDeg& range) {
  std::ostringstream text;
  text << joint << ": ";
  if (!std::isfinite(range.min_deg) || !std::isfinite(range.max_deg)) {
    text << "expected finite limits in degrees";
  } else if (range.min_deg > range.max_deg) {
    text << "minimum " << range.min_deg << " deg is above maximum " << range.max_deg << " deg";
  } else if (range.min_deg < -180.0 || range.max_deg > 180.0) {
    text << "expected limits within -180 to 180 deg, got " << range.min_deg << " to " << range.max_deg;
  } else {
    return;
  }
  problems.push_back({"", 0, 0, text.str()});
}

}  // namespace

Result<JointLimits> build_joint_limits(const JointLimitsDeg& d) {
  Diagnostics problems;
  check_range(problems, "hip", d.hip);
  check_range(problems, "knee", d.knee);
  check_range(problems, "ankle", d.ankle);
  check_range(problems, "ball", d.ball);
  if (!problems.empty()) return problems;
  JointLimits limits;
  limits.min = {degrees_to_radians(d.hip.min_deg), degrees_to_radians(d.knee.min_deg),
                degrees_to_radians(d.ankle.min_deg), degrees_to_radians(d.ball.min_deg)};
  limits.max = {degrees_to_radians(d.hip.max_deg), degrees_to_radians(d.knee.max_deg),
                degrees_to_radians(d.ankle.max_deg), degrees_to_radians(d.ball.max_deg)};
  return limits;
}

}  // namespace fuzzygait::body
