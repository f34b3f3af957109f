#include "fuzzygait/body/anthropometry.hpp"

#include <cassert>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace fuzzygait::body {
namespace {

std::string metres(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value << " m";
  return text.str();
}

bool in_range(double value, double lo, double hi) {
  return std::isfinite(value) && value >= lo && value <= hi;
}

void check_range(Diagnostics& problems, const char* name, double value, double lo, double hi) {
  if (in_range(value, lo, hi)) return;
  problems.push_back({"", 0, 0,
                      std::string(name) + ": expected " + metres(lo) + " to " + metres(hi) + ", got " +
                          (std::isfinite(value) ? metres(value) : std::string("a non-finite number"))});
}

// Ankle height and the heel / ball / toe split from the foot length, by the same ratios as from_height.
SegmentLengths with_foot(double thigh_m, double shank_m, double foot_m, const AnthropometricRatios& r) {
  SegmentLengths s;
  s.thigh_m = thigh_m;
  s.shank_m = shank_m;
  s.ankle_height_m = foot_m * (r.ankle_height / r.foot_length);
  s.heel_back_m = foot_m * r.heel_back_share;
  s.ball_forward_m = foot_m * r.ball_forward_share;
  s.toe_m = foot_m * r.toe_share;
  return s;
}

}  // namespace

SegmentLengths from_height(double height_m, const AnthropometricRatios& ratios) {
  assert(in_range(height_m, kMinBodyHeightM, kMaxBodyHeightM));
  return with_foot(ratios.thigh * height_m, ratios.shank * height_m, ratios.foot_length * height_m, ratios);
}

Result<SegmentLengths> build_segments_from_height(double height_m) {
  Diagnostics problems;
  check_range(problems, "body height", height_m, kMinBodyHeightM, kMaxBodyHeightM);
  if (!problems.empty()) return problems;
  return from_height(height_m);
}

Result<SegmentLengths> build_segments_from_lengths(double thigh_m, double shank_m, double foot_m) {
  Diagnostics problems;
  check_range(problems, "thigh_m", thigh_m, kMinSegmentM, kMaxSegmentM);
  check_range(problems, "shank_m", shank_m, kMinSegmentM, kMaxSegmentM);
  check_range(problems, "foot_m", foot_m, kMinSegmentM, kMaxSegmentM);
  if (!problems.empty()) return problems;
  return with_foot(thigh_m, shank_m, foot_m, kWinterRatios);
}

Diagnostics check_segments(const SegmentLengths& s) {
  Diagnostics problems;
  check_range(problems, "thigh_m", s.thigh_m, kMinSegmentM, kMaxSegmentM);
  check_range(problems, "shank_m", s.shank_m, kMinSegmentM, kMaxSegmentM);
  // The foot's parts of a small child are only a few centimetres: positive is the only lower bound.
  const double tiny = 1e-6;
  check_range(problems, "ankle_height_m", s.ankle_height_m, tiny, kMaxSegmentM);
  check_range(problems, "heel_back_m", s.heel_back_m, tiny, kMaxSegmentM);
  check_range(problems, "ball_forward_m", s.ball_forward_m, tiny, kMaxSegmentM);
  check_range(problems, "toe_m", s.toe_m, tiny, kMaxSegmentM);
  for (const auto& [name, value] : {std::pair{"hip_width_m", s.hip_width_m}, {"shoulder_width_m", s.shoulder_width_m},
                                    {"upper_arm_m", s.upper_arm_m}, {"forearm_m", s.forearm_m}}) {
    if (value == 0.0 || in_range(value, kMinWidthM, kMaxWidthM)) continue;
    problems.push_back({"", 0, 0,
                        std::string(name) + ": expected 0 (from the body's proportions) or " + metres(kMinWidthM) +
                            " to " + metres(kMaxWidthM) + ", got " +
                            (std::isfinite(value) ? metres(value) : std::string("a non-finite number"))});
  }
  return problems;
}

UpperBody upper_body_of(const SegmentLengths& s) {
  UpperBody u;
  u.stature_m = s.leg_length_m() / kHipJointHeightRatio;
  const auto given_or = [](double given, double made) { return given != 0.0 ? given : made; };
  u.hip_width_m = given_or(s.hip_width_m, kHipWidthLegLengths * s.leg_length_m());
  u.shoulder_width_m = given_or(s.shoulder_width_m, kShoulderWidthRatio * u.stature_m);
  u.upper_arm_m = given_or(s.upper_arm_m, kUpperArmRatio * u.stature_m);
  u.forearm_m = given_or(s.forearm_m, kForearmRatio * u.stature_m);
  u.hand_m = kHandRatio * u.stature_m;
  return u;
}

}  // namespace fuzzygait::body
