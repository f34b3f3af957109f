#include "fuzzygait/motion/metrics_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/cycle.hpp"

namespace fuzzygait::motion {
namespace {

using Json = nlohmann::ordered_json;

Json number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

Json per_leg(const std::array<double, 2>& values, const char* key) {
  Json json;
  json[std::string(key) + "_left"] = number(values[kLeft]);
  json[std::string(key) + "_right"] = number(values[kRight]);
  return json;
}

Json comparison_json(const CurveComparison& c) {
  Json json;
  const auto joint = [](const CurveSimilarity& s) {
    return Json{{"rmse_deg", number(s.rmse_deg)}, {"r", number(s.r)}};
  };
  json["hip"] = joint(c.hip);
  json["knee"] = joint(c.knee);
  json["ankle"] = joint(c.ankle);
  json["gait_profile_score_deg"] = number(c.gait_profile_score_deg);
  return json;
}

Json checks_json(const PhysicalChecks& c) {
  return Json{{"max_segment_deviation_m", number(c.max_segment_deviation_m)},
              {"max_penetration_m", number(c.max_penetration_m)},
              {"max_support_float_m", number(c.max_support_float_m)},
              {"max_contact_slide_m", number(c.max_contact_slide_m)},
              {"max_contact_slide_horizontal_m", number(c.max_contact_slide_horizontal_m)},
              {"min_swing_toe_clearance_m", number(c.min_swing_toe_clearance_m)},
              {"swings_judged", c.swings_judged}};
}

}  // namespace

WalkReport make_walk_report(const Clip& clip, const TerrainPolyline* terrain) {
  WalkReport report;
  const GaitEvents events = events_from_contacts(clip);
  report.gait = measure_gait(clip, events);
  if (terrain != nullptr) report.checks = check_physics(clip, *terrain);
  const auto left_strides = steady_strides(strides_of(events.legs[kLeft], kLeft));
  const auto right_strides = steady_strides(strides_of(events.legs[kRight], kRight));
  const JointCurves left = mean_joint_curves(clip, kLeft, left_strides);
  const JointCurves right = mean_joint_curves(clip, kRight, right_strides);
  const JointCurves& reference = winter2009_stride();
  report.winter_left = compare_joint_curves(left, reference);
  report.winter_right = compare_joint_curves(right, reference);
  report.winter = compare_joint_curves(average(left, right), reference);
  report.leg_length_m = clip.body.leg_length_m();
  return report;
}

std::string format_metrics_json(const WalkReport& report) {
  const GaitMetrics& g = report.gait;
  Json json;
  json["duration_s"] = number(g.duration_s);
  json["progress_m"] = number(g.progress_m);
  json["speed_m_per_s"] = number(g.speed_m_per_s);
  json["cadence_steps_per_min"] = number(g.cadence_steps_per_min);
  json["median_step_m"] = number(g.median_step_m);
  json["leg_length_m"] = number(report.leg_length_m);
  json["median_step_leg_lengths"] =
      number(report.leg_length_m > 0.0 ? g.median_step_m / report.leg_length_m : std::nan(""));
  Json steps = Json::array();
  for (const double s : g.step_lengths_m) steps.push_back(number(s));
  json["step_lengths_m"] = steps;
  json["stride_count_left"] = g.stride_count[kLeft];
  json["stride_count_right"] = g.stride_count[kRight];
  json.update(per_leg(g.stance_fraction, "stance_fraction"));
  json.update(per_leg(g.swing_knee_peak_deg, "swing_knee_peak_deg"));
  json["pelvis_vertical_excursion_m"] = number(g.pelvis_vertical_excursion_m);
  json["winter"] = comparison_json(report.winter);
  json["winter_left"] = comparison_json(report.winter_left);
  json["winter_right"] = comparison_json(report.winter_right);
  json["checks"] = report.checks ? checks_json(*report.checks) : Json(nullptr);
  return json.dump(2) + "\n";
}

std::string write_metrics_json(const std::filesystem::path& path, const WalkReport& report) {
  return io::write_file_atomically(path, format_metrics_json(report));
}

}  // namespace fuzzygait::motion
