#include "fuzzygait/motion/reference_curves.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"
#include "winter2009_data.hpp"

namespace fuzzygait::motion {

const JointCurves& winter2009_stride() {
  static const JointCurves curves{resample_percent(detail::kWinterPercent, detail::kWinterHipDeg),
                                  resample_percent(detail::kWinterPercent, detail::kWinterKneeDeg),
                                  resample_percent(detail::kWinterPercent, detail::kWinterAnkleDeg)};
  return curves;
}

Result<JointCurves> read_reference_curves(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  const std::string file = path.string();
  Diagnostics errors;
  std::vector<double> percent, hip, knee, ankle;
  bool header_seen = false;
  for (const auto& line : detail::split_lines(*text)) {
    if (line.text.empty() || line.text.front() == '#') continue;
    const auto fields = detail::split_commas(line.text);
    if (!header_seen) {
      header_seen = true;
      if (line.text != "frame,percent_stride,hip_flexion_deg,knee_flexion_deg,ankle_dorsiflexion_deg") {
        errors.push_back({file, line.number, 1,
                          "expected the header frame,percent_stride,hip_flexion_deg,knee_flexion_deg,"
                          "ankle_dorsiflexion_deg"});
        return errors;
      }
      continue;
    }
    if (fields.size() != 5) {
      errors.push_back({file, line.number, 0, "expected 5 columns, found " + std::to_string(fields.size())});
      continue;
    }
    std::array<double, 5> v{};
    bool ok = true;
    for (std::size_t c = 0; c < 5; ++c) {
      if (!detail::parse_number(fields[c].text, v[c])) {
        errors.push_back({file, line.number, fields[c].column, "expected a number"});
        ok = false;
      }
    }
    if (!ok) continue;
    if (!percent.empty() && !(v[1] > percent.back())) {
      errors.push_back({file, line.number, fields[1].column, "expected percent_stride to increase"});
    }
    percent.push_back(v[1]);
    hip.push_back(v[2]);
    knee.push_back(v[3]);
    ankle.push_back(v[4]);
  }
  if (percent.size() < 2 && errors.empty()) errors.push_back({file, 0, 0, "expected at least two rows"});
  if (!errors.empty()) return errors;
  return JointCurves{resample_percent(percent, hip), resample_percent(percent, knee),
                     resample_percent(percent, ankle)};
}

CurveSimilarity compare_curves(const CycleCurve& curve, const CycleCurve& reference) {
  const auto n = static_cast<double>(kCycleSamples);
  double mean_a = 0.0, mean_b = 0.0, squared = 0.0;
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    mean_a += curve[k] / n;
    mean_b += reference[k] / n;
    squared += (curve[k] - reference[k]) * (curve[k] - reference[k]);
  }
  double covariance = 0.0, var_a = 0.0, var_b = 0.0;
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    covariance += (curve[k] - mean_a) * (reference[k] - mean_b);
    var_a += (curve[k] - mean_a) * (curve[k] - mean_a);
    var_b += (reference[k] - mean_b) * (reference[k] - mean_b);
  }
  CurveSimilarity similarity;
  similarity.rmse_deg = std::sqrt(squared / n);
  similarity.r = var_a > 0.0 && var_b > 0.0 ? covariance / std::sqrt(var_a * var_b)
                                            : std::numeric_limits<double>::quiet_NaN();
  return similarity;
}

CurveComparison compare_joint_curves(const JointCurves& curves, const JointCurves& reference) {
  CurveComparison comparison;
  comparison.hip = compare_curves(curves.hip, reference.hip);
  comparison.knee = compare_curves(curves.knee, reference.knee);
  comparison.ankle = compare_curves(curves.ankle, reference.ankle);
  const double sum = comparison.hip.rmse_deg * comparison.hip.rmse_deg +
                     comparison.knee.rmse_deg * comparison.knee.rmse_deg +
                     comparison.ankle.rmse_deg * comparison.ankle.rmse_deg;
  comparison.gait_profile_score_deg = std::sqrt(sum / 3.0);
  return comparison;
}

}  // namespace fuzzygait::motion
