#include "fuzzygait/motion/curves_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/reference_curves.hpp"

namespace fuzzygait::motion {
namespace {

void append_value(std::string& out, double value) {
  out += ',';
  if (!std::isfinite(value)) return;  // empty field: no strides for this leg
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.4f", value == 0.0 ? 0.0 : value);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

std::array<JointCurves, 2> leg_curves(const Clip& clip, const GaitEvents& events) {
  return {mean_joint_curves(clip, kLeft, steady_strides(strides_of(events.legs[kLeft], kLeft))),
          mean_joint_curves(clip, kRight, steady_strides(strides_of(events.legs[kRight], kRight)))};
}

std::string format_curves_csv(const std::array<JointCurves, 2>& legs) {
  std::string out =
      "percent_stride,L_hip_deg,L_knee_deg,L_ankle_deg,R_hip_deg,R_knee_deg,R_ankle_deg,winter_hip_deg,"
      "winter_knee_deg,winter_ankle_deg\n";
  const JointCurves& winter = winter2009_stride();
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    out += std::to_string(k);
    for (const JointCurves* curves : {&legs[kLeft], &legs[kRight], &winter}) {
      append_value(out, curves->hip[k]);
      append_value(out, curves->knee[k]);
      append_value(out, curves->ankle[k]);
    }
    out += '\n';
  }
  return out;
}

std::string write_curves_csv(const std::filesystem::path& path, const std::array<JointCurves, 2>& legs) {
  return io::write_file_atomically(path, format_curves_csv(legs));
}

std::string format_events_csv(const Clip& clip, const GaitEvents& events) {
  std::vector<std::tuple<std::size_t, int, bool>> rows;  // frame, side, is heel strike
  for (int side = 0; side < 2; ++side) {
    for (const std::size_t f : events.legs[side].heel_strikes) rows.emplace_back(f, side, true);
    for (const std::size_t f : events.legs[side].toe_offs) rows.emplace_back(f, side, false);
  }
  std::sort(rows.begin(), rows.end());
  std::string out = "frame,time_s,side,event\n";
  char buffer[96];
  for (const auto& [frame, side, strike] : rows) {
    const int n = std::snprintf(buffer, sizeof buffer, "%zu,%.6f,%s,%s\n", frame, clip.frames[frame].time_s,
                                side == kLeft ? "L" : "R", strike ? "heel_strike" : "toe_off");
    if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

std::string write_events_csv(const std::filesystem::path& path, const Clip& clip, const GaitEvents& events) {
  return io::write_file_atomically(path, format_events_csv(clip, events));
}

}  // namespace fuzzygait::motion
