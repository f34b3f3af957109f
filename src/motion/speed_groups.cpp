// Schwartz 2008's speed groups and a walk judged against one.
#include "fuzzygait/motion/speed_groups.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

struct PublishedGroup {
  const char* name;
  double speed, step_leg_lengths, foot_off_percent;
};
// Schwartz et al. (2008), table 1 and figures (gait_facts.md): dimensionless speed, step length, foot off.
constexpr std::array<PublishedGroup, 5> kGroups{{
    {"very_slow", 0.172, 0.51, 68.0},
    {"slow", 0.290, 0.64, 62.0},
    {"free", 0.429, 0.76, 59.0},
    {"fast", 0.560, 0.85, 58.0},
    {"very_fast", 0.694, 0.92, 56.0},
}};
constexpr std::size_t kColumns = 2 + 2 * kGroups.size();

CycleCurve* curve_of(JointCurves& curves, std::string_view angle) {
  if (angle == "hip_flexion") return &curves.hip;
  if (angle == "knee_flexion") return &curves.knee;
  if (angle == "ankle_dorsiflexion") return &curves.ankle;
  return nullptr;
}

double peak_between(const CycleCurve& c, std::size_t from, std::size_t to) {
  return *std::max_element(c.begin() + static_cast<std::ptrdiff_t>(from), c.begin() + static_cast<std::ptrdiff_t>(to) + 1);
}

GroupFit fit(CycleCurve walk, const CycleCurve& mean, const CycleCurve& sd, bool remove_offset) {
  if (remove_offset) {
    double offset = 0.0;
    for (std::size_t i = 0; i < kCycleSamples; ++i) offset += mean[i] - walk[i];
    offset /= static_cast<double>(kCycleSamples);
    for (auto& v : walk) v += offset;
  }
  const auto similarity = compare_curves(walk, mean);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < kCycleSamples; ++i) inside += std::abs(walk[i] - mean[i]) <= sd[i] ? 1 : 0;
  return {similarity.rmse_deg, similarity.r, static_cast<double>(inside) / static_cast<double>(kCycleSamples)};
}

}  // namespace

Result<std::vector<SpeedGroup>> read_speed_groups(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_speed_groups(*text, path.string());
}

Result<std::vector<SpeedGroup>> parse_speed_groups(std::string_view text, const std::string& file) {
  Diagnostics errors;
  // Per group, per joint: the percentages and the mean and sd there.
  struct Table {
    std::vector<double> percent, mean, sd;
  };
  std::array<std::array<Table, 3>, kGroups.size()> tables;
  bool header_seen = false;
  for (const auto& line : detail::split_lines(text)) {
    if (line.text.empty() || line.text.front() == '#') continue;
    const auto fields = detail::split_commas(line.text);
    if (!header_seen) {
      header_seen = true;
      if (fields.size() != kColumns || fields[0].text != "angle" || fields[1].text != "percent_cycle" ||
          fields[2].text != "very_slow_mean") {
        errors.push_back({file, line.number, 1,
                          "expected the header angle,percent_cycle,very_slow_mean,very_slow_sd,...,very_fast_sd"});
        return errors;
      }
      continue;
    }
    if (fields.size() != kColumns) {
      errors.push_back({file, line.number, 1,
                        "expected " + std::to_string(kColumns) + " columns, found " + std::to_string(fields.size())});
      continue;
    }
    JointCurves probe;
    const CycleCurve* joint = curve_of(probe, fields[0].text);
    if (joint == nullptr) continue;  // the other planes
    const auto j = static_cast<std::size_t>(joint == &probe.hip ? 0 : joint == &probe.knee ? 1 : 2);
    std::array<double, kColumns> v{};
    bool ok = true;
    for (std::size_t c = 1; c < kColumns; ++c) {
      if (!detail::parse_number(fields[c].text, v[c]) || !std::isfinite(v[c])) {
        errors.push_back({file, line.number, fields[c].column, "expected a number"});
        ok = false;
      }
    }
    if (!ok) continue;
    for (std::size_t g = 0; g < kGroups.size(); ++g) {
      auto& t = tables[g][j];
      if (!t.percent.empty() && !(v[1] > t.percent.back())) {
        errors.push_back({file, line.number, fields[1].column, "expected percent_cycle to increase for " +
                                                                   std::string(fields[0].text)});
        break;
      }
      t.percent.push_back(v[1]);
      t.mean.push_back(v[2 + 2 * g]);
      t.sd.push_back(v[3 + 2 * g]);
    }
  }
  if (!header_seen) errors.push_back({file, 0, 0, "expected a header line, found none"});
  for (std::size_t j = 0; j < 3 && errors.empty(); ++j) {
    const auto& t = tables[0][j];
    if (t.percent.size() < 2 || t.percent.front() != 0.0 || t.percent.back() != 100.0) {
      const char* names[] = {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"};
      errors.push_back({file, 0, 0, std::string("expected ") + names[j] + " rows from 0 to 100 % of the cycle"});
    }
  }
  if (!errors.empty()) return errors;
  std::vector<SpeedGroup> groups;
  for (std::size_t g = 0; g < kGroups.size(); ++g) {
    SpeedGroup group;
    group.name = kGroups[g].name;
    group.speed = kGroups[g].speed;
    group.step_leg_lengths = kGroups[g].step_leg_lengths;
    group.foot_off_percent = kGroups[g].foot_off_percent;
    CycleCurve* means[] = {&group.mean.hip, &group.mean.knee, &group.mean.ankle};
    CycleCurve* sds[] = {&group.sd.hip, &group.sd.knee, &group.sd.ankle};
    for (std::size_t j = 0; j < 3; ++j) {
      *means[j] = resample_percent(tables[g][j].percent, tables[g][j].mean);
      *sds[j] = resample_percent(tables[g][j].percent, tables[g][j].sd);
    }
    if (group.name == "free") {
      group.excursion_min_leg_lengths = 0.035 / 0.9275;
      group.excursion_max_leg_lengths = 0.055 / 0.9275;
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

GroupComparison compare_with_group(const JointCurves& walk, const SpeedGroup& group) {
  GroupComparison c;
  c.hip = fit(walk.hip, group.mean.hip, group.sd.hip, true);
  c.knee = fit(walk.knee, group.mean.knee, group.sd.knee, false);
  c.ankle = fit(walk.ankle, group.mean.ankle, group.sd.ankle, false);
  c.swing_knee_peak_deg = peak_between(walk.knee, 50, 100);
  c.group_swing_knee_peak_deg = peak_between(group.mean.knee, 50, 100);
  c.knee_loading_peak_deg = peak_between(walk.knee, 0, 25);
  c.group_knee_loading_peak_deg = peak_between(group.mean.knee, 0, 25);
  return c;
}

}  // namespace fuzzygait::motion
