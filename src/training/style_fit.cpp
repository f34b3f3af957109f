// The style controller fitted to speed groups by walking the set (style_fit.hpp).
#include "fuzzygait/training/style_fit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/style_controller.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::training {
namespace {

constexpr double kBroken = 1000.0;  // a walk that stalls or breaks a physical check
// Over stair nosings and down steep slopes the toes may pass a little lower than on level ground (the probes
// of tests/gait hold them to 5 mm).
constexpr double kLeastProbeClearanceM = 0.006;
// A walk beyond a smoothness limit (a snap, a jolt, a surge): this, and kBroken per share beyond.
constexpr double kRough = 300.0;
// Beyond a limit the starting set already passes by this share, a walk is held to the starting set's own.
constexpr double kRoughTolerance = 0.02;

double over(double x, double limit) { return std::max(0.0, x - limit); }

// The shortest text that reads back as the same double: the walk the fit judged is the walk the file makes.
std::string number(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return std::string(text.data(), end);
}

// People between two groups: the mean of their speeds, steps, stance and curves.
motion::SpeedGroup between(const motion::SpeedGroup& a, const motion::SpeedGroup& b) {
  motion::SpeedGroup m;
  m.name = a.name + "_to_" + b.name;
  m.speed = 0.5 * (a.speed + b.speed);
  m.step_leg_lengths = 0.5 * (a.step_leg_lengths + b.step_leg_lengths);
  m.foot_off_percent = 0.5 * (a.foot_off_percent + b.foot_off_percent);
  m.excursion_min_leg_lengths = m.excursion_max_leg_lengths = std::numeric_limits<double>::quiet_NaN();
  const auto mix = [](const motion::CycleCurve& x, const motion::CycleCurve& y) {
    motion::CycleCurve c{};
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = 0.5 * (x[i] + y[i]);
    return c;
  };
  m.mean = {mix(a.mean.hip, b.mean.hip), mix(a.mean.knee, b.mean.knee), mix(a.mean.ankle, b.mean.ankle)};
  m.sd = {mix(a.sd.hip, b.sd.hip), mix(a.sd.knee, b.sd.knee), mix(a.sd.ankle, b.sd.ankle)};
  return m;
}

struct Search {
  const std::array<fuzzy::Engine, gait::kControllerCount>& engines;
  const gait::Style& base;
  const std::vector<motion::SpeedGroup>& groups;
  const StyleFitOptions& options;
  std::vector<StyleKnob> knobs;
  std::vector<std::string> members;
  std::vector<gait::Style> styles;
  world::Terrain level;
  std::vector<world::Terrain> probes;
  std::vector<SmoothnessLimits> probe_limits;
  std::vector<double> group_score, midpoint_score;

  // kBroken for every probe the group's walk breaks a physical check on.
  bool with_probes = false;
  // Per group: the smoothness excess the starting set shows on each level walk (by body), each probe and the
  // midpoint after it; a candidate may not be rougher than that (nothing the starting set does well is lost).
  std::vector<std::vector<double>> level_allowance, probe_allowance;
  std::vector<double> midpoint_allowance;
  bool measuring_allowance = false;

  double rough_penalty(const GroupWalk& w, const SmoothnessLimits& limits, double& allowance) const {
    if (!options.hold_smoothness) return 0.0;
    const double excess = smoothness_excess(w, limits);
    if (measuring_allowance) allowance = excess;
    return excess > allowance + kRoughTolerance ? kRough + kBroken * (excess - allowance) : 0.0;
  }

  // The walk asked for no speed (style.json's step and tempo) keeps Winter's limits: kBroken if not.
  double default_penalty(const gait::ControllerSet& set) const {
    if (!options.hold_smoothness) return 0.0;
    const double h = options.heights_m[options.heights_m.size() / 2];
    return keeps_winter(walk_default(set, level, h, groups[groups.size() / 2], options.steps)) ? 0.0 : kBroken;
  }

  double probe_penalty(const gait::ControllerSet& set, std::size_t g) {
    if (!with_probes) return 0.0;
    const double h = options.heights_m[options.heights_m.size() / 2];
    double penalty = 0.0;
    for (std::size_t p = 0; p < probes.size(); ++p) {
      const auto& ground = probes[p];
      const auto w = walk_group(set, ground, h, groups[g], options.steps);
      if (!w.walked || !physically_clean(w.checks, kLeastProbeClearanceM)) penalty += kBroken;
      penalty += rough_penalty(w, probe_limits[p], probe_allowance[g][p]);
    }
    return penalty;
  }

  std::optional<gait::ControllerSet> set_of(const std::vector<gait::Style>& s) const {
    auto engine = fuzzy::read_fll(write_style_fll(groups, s, members), "style.fll");
    if (!engine) return std::nullopt;
    auto controller = gait::StyleController::build(*engine, "style.fll");
    if (!controller) return std::nullopt;
    auto set = gait::ControllerSet::build(engines, base, "fit", std::move(controller).value());
    if (!set) return std::nullopt;
    return std::move(set).value();
  }
  double score_group(const gait::ControllerSet& set, std::size_t g) {
    double loss = 0.0;
    for (std::size_t b = 0; b < options.heights_m.size(); ++b) {
      const auto w = walk_group(set, level, options.heights_m[b], groups[g], options.steps);
      loss += group_loss(w, groups[g]) + rough_penalty(w, SmoothnessLimits{}, level_allowance[g][b]);
    }
    return loss;
  }
  // Between groups g and g + 1 the controller interpolates; the walk there is judged against the groups'
  // mean, at the middle body, with the step the set chooses (half weight: it is not people's own figure).
  double score_midpoint(const gait::ControllerSet& set, std::size_t g) {
    const auto mid = between(groups[g], groups[g + 1]);
    const double h = options.heights_m[options.heights_m.size() / 2];
    const auto w = walk_group(set, level, h, mid, options.steps, true);
    return 0.5 * group_loss(w, mid) + rough_penalty(w, SmoothnessLimits{}, midpoint_allowance[g]);
  }
  double roughness(const std::vector<gait::Style>& s, std::size_t k) const {
    const auto* member = gait::find_style_member(knobs[k].member);
    const auto [lo, hi] = std::minmax_element(knobs[k].candidates.begin(), knobs[k].candidates.end());
    const double span = std::max(*hi - *lo, 1e-9);
    double r = 0.0;
    for (std::size_t g = 1; g + 1 < s.size(); ++g) {
      const double d = (s[g - 1].*(member->member) - 2.0 * s[g].*(member->member) + s[g + 1].*(member->member)) / span;
      r += d * d;
    }
    return options.smoothness * r;
  }
};

}  // namespace

std::vector<StyleKnob> default_style_knobs() {
  return {
      {"double_support_share", {0.1, 0.125, 0.15, 0.175, 0.2, 0.225, 0.25, 0.3, 0.35, 0.4}},
      {"max_heel_rise_deg", {30, 40, 50, 58, 65, 70}},
      {"toe_off_knee_deg", {0, 10, 20, 30, 35, 40, 50}},
      {"toe_off_heel_rise_deg", {15, 25, 35, 45, 55}},
      {"heel_rise_share", {0.35, 0.5, 0.6, 0.7, 0.8}},
      {"knee_lift", {0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 2.0}},
      {"toe_clearance_m", {0.0125, 0.015, 0.0175, 0.02, 0.025, 0.03}},
      {"knee_peak_share", {0.1, 0.125, 0.15, 0.175, 0.2, 0.24, 0.28, 0.35, 0.45}},
      {"knee_loading_deg", {3, 6, 9, 12, 15, 18, 21, 24, 27}},
      {"knee_midstance_deg", {0, 3, 5, 8, 12}},
      {"trail_knee_contact_deg", {0, 5, 10, 12, 15, 20, 25}},
      {"lead_knee_contact_deg", {0, 3, 6, 10, 15}},
      {"hip_retraction_deg", {0, 2, 4, 7, 10}},
      {"contact_split", {0.3, 0.4, 0.5, 0.6, 0.7}},
      {"heel_strike_ankle_deg", {-5, 0, 5, 10}},
      {"swing_sole_toes_up_deg", {-4, 0, 4, 8, 12, 16}},
      {"ankle_clear_share", {0.3, 0.4, 0.55, 0.65, 0.8, 0.9}},
      {"knee_reach_share", {0.8, 0.9, 1.0}},
      {"heel_strike_knee_deg", {0, 5, 10}},
  };
}

double group_loss(const GroupWalk& w, const motion::SpeedGroup& group) {
  if (!w.walked) return kBroken;
  const auto& c = w.curves;
  double loss = c.knee.rmse_deg + c.hip.rmse_deg + c.ankle.rmse_deg;
  loss += 30.0 * (1.0 - c.knee.inside_sd) + 20.0 * (1.0 - c.hip.inside_sd) + 20.0 * (1.0 - c.ankle.inside_sd);
  loss += 10.0 * over(std::abs(w.stance_percent - group.foot_off_percent), 1.5);
  loss += 5.0 * over(std::abs(c.swing_knee_peak_deg - c.group_swing_knee_peak_deg), 3.0);
  loss += 5.0 * over(std::abs(c.knee_loading_peak_deg - c.group_knee_loading_peak_deg), 4.0);
  loss += 200.0 * over(0.96, c.knee.r) + 100.0 * over(0.96, c.hip.r) + 100.0 * over(0.85, c.ankle.r);
  // Where people's excursion is known: 10 per centimetre (of a 0.93 m leg) outside it, with a margin of 0.3 cm.
  if (std::isfinite(group.excursion_min_leg_lengths) && w.leg_length_m > 0.0) {
    const double e = w.pelvis_excursion_m / w.leg_length_m, margin = 0.003 / 0.9275;
    loss += 1000.0 * 0.9275 * (over(group.excursion_min_leg_lengths + margin, e) + over(e, group.excursion_max_leg_lengths - margin));
  }
  if (!std::isfinite(loss)) return kBroken;
  if (!physically_clean(w.checks)) loss += kBroken;
  return loss;
}

std::string write_style_fll(const std::vector<motion::SpeedGroup>& groups, const std::vector<gait::Style>& styles,
                            const std::vector<std::string>& members) {
  std::ostringstream f;
  f << "# The style controller: the walk's key poses and timing as the walking speed changes.\n"
       "# Input speed: the dimensionless speed v / sqrt(g L) (L the leg length, hip height standing); its terms are\n"
       "# the speed groups of Schwartz et al. (2008). Each output is a key of style.json (style.hpp says what it\n"
       "# does); a rule gives its value in each group, and between two groups it moves linearly from one to the\n"
       "# other (Takagi-Sugeno, weighted average: exact). An output named here replaces style.json's value.\n"
       "# step_length_leg_lengths is the step people choose at that speed: `walk --speed` takes it.\n"
       "# Values found by walking the set against each group's curves (fuzzygait fit-style).\n";
  f << "Engine: style\nInputVariable: speed\n  enabled: true\n  range: 0 1\n  lock-range: true\n";
  const std::size_t n = groups.size();
  for (std::size_t g = 0; g < n; ++g) {
    f << "  term: " << groups[g].name << " ";
    if (g == 0)
      f << "Ramp " << number(groups[1].speed) << " " << number(groups[0].speed);
    else if (g + 1 == n)
      f << "Ramp " << number(groups[n - 2].speed) << " " << number(groups[n - 1].speed);
    else
      f << "Triangle " << number(groups[g - 1].speed) << " " << number(groups[g].speed) << " "
        << number(groups[g + 1].speed);
    f << "\n";
  }
  std::vector<std::string> outputs{"step_length_leg_lengths"};
  for (const auto& m : members)
    if (m != outputs.front()) outputs.push_back(m);
  for (const auto& name : outputs) {
    const auto* member = gait::find_style_member(name);
    f << "OutputVariable: " << name << "\n  enabled: true\n  range: " << number(member->min) << " "
      << number(member->max)
      << "\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n"
         "  lock-previous: false\n";
    for (std::size_t g = 0; g < n; ++g) {
      const double v = name == "step_length_leg_lengths" ? groups[g].step_leg_lengths : styles[g].*(member->member);
      f << "  term: " << groups[g].name << " Constant " << number(v) << "\n";
    }
  }
  f << "RuleBlock: by_speed\n  enabled: true\n  conjunction: none\n  disjunction: none\n  implication: none\n"
       "  activation: General\n";
  for (std::size_t g = 0; g < n; ++g) {
    f << "  rule: if speed is " << groups[g].name << " then ";
    for (std::size_t o = 0; o < outputs.size(); ++o) f << (o ? " and " : "") << outputs[o] << " is " << groups[g].name;
    f << "\n";
  }
  return f.str();
}

Result<StyleFit> fit_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                           const gait::ControllerSet& start_set, const std::vector<motion::SpeedGroup>& groups,
                           const StyleFitOptions& options, const StyleFitProgress& progress) {
  const gait::Style& base = start_set.style();
  Diagnostics problems;
  if (groups.size() < 2) problems.push_back({"", 0, 0, "the style fit needs at least two speed groups"});
  for (std::size_t g = 1; g < groups.size(); ++g)
    if (!(groups[g].speed > groups[g - 1].speed))
      problems.push_back({"", 0, 0, "speed groups: expected increasing speeds (" + groups[g].name + ")"});
  if (options.heights_m.empty() || options.rounds < 1 || options.level_rounds < 0 || options.steps < 6)
    problems.push_back({"", 0, 0, "style fit: expected a body height, a round and at least 6 steps"});
  for (double h : options.heights_m)
    if (!(h >= 0.5 && h <= 3.0)) problems.push_back({"", 0, 0, "style fit: body heights from 0.5 to 3 m"});
  auto knobs = default_style_knobs();
  for (const auto& key : options.keys) {
    if (std::none_of(knobs.begin(), knobs.end(), [&](const StyleKnob& k) { return key == k.member; })) {
      std::string known;
      for (const auto& k : knobs) known += std::string(known.empty() ? "" : ", ") + k.member;
      problems.push_back({"", 0, 0, "style fit: " + key + " is not a key the fit moves (" + known + ")"});
    }
  }
  if (!options.keys.empty())
    std::erase_if(knobs, [&](const StyleKnob& k) {
      return std::find(options.keys.begin(), options.keys.end(), k.member) == options.keys.end();
    });
  if (!problems.empty()) return problems;

  std::vector<gait::Style> starting;
  for (const auto& group : groups) starting.push_back(start_set.style_at(group.speed));
  Search s{engines, base, groups, options, knobs, {}, starting,
           world::Terrain::build(world::parse_terrain_spec("flat").value()).value(), {}, {}, {}, {}, false, {}, {}, {}, false};
  for (const auto& spec : options.probe_terrains) {
    auto scene = world::parse_terrain_spec(spec);
    if (!scene) return scene.errors();
    auto ground = world::Terrain::build(*scene);
    if (!ground) return ground.errors();
    s.probes.push_back(std::move(ground).value());
    s.probe_limits.push_back(smoothness_limits_for(spec));
  }
  for (const auto& k : s.knobs) s.members.push_back(k.member);
  const auto start = s.set_of(s.styles);
  if (!start) return Diagnostics{{"", 0, 0, "the starting set does not load with a style controller"}};
  s.level_allowance.assign(groups.size(), std::vector<double>(options.heights_m.size(), 0.0));
  s.probe_allowance.assign(groups.size(), std::vector<double>(s.probes.size(), 0.0));
  s.midpoint_allowance.assign(groups.size(), 0.0);
  s.measuring_allowance = true;
  s.with_probes = true;
  for (std::size_t g = 0; g < groups.size(); ++g) s.probe_penalty(*start, g);
  s.with_probes = false;
  for (std::size_t g = 0; g < groups.size(); ++g) s.group_score.push_back(s.score_group(*start, g));
  for (std::size_t g = 0; g + 1 < groups.size(); ++g) s.midpoint_score.push_back(s.score_midpoint(*start, g));
  s.measuring_allowance = false;

  const int rounds = options.level_rounds + options.rounds;
  for (int round = 1; round <= rounds; ++round) {
    if (round == options.level_rounds + 1) {
      s.with_probes = true;
      const auto now = s.set_of(s.styles);
      for (std::size_t g = 0; g < groups.size(); ++g) s.group_score[g] += s.probe_penalty(*now, g);
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (std::size_t k = 0; k < s.knobs.size(); ++k) {
        const auto* member = gait::find_style_member(s.knobs[k].member);
        for (double candidate : s.knobs[k].candidates) {
          if (s.styles[g].*(member->member) == candidate) continue;
          auto tried = s.styles;
          tried[g].*(member->member) = candidate;
          const auto set = s.set_of(tried);
          if (!set) continue;
          const double now = s.group_score[g] + (g > 0 ? s.midpoint_score[g - 1] : 0.0) +
                             (g + 1 < groups.size() ? s.midpoint_score[g] : 0.0) + s.roughness(s.styles, k);
          // The group's level walks first: a candidate already worse there needs no other walk.
          double own = s.score_group(*set, g);
          if (own + s.roughness(tried, k) >= now) continue;
          own += s.probe_penalty(*set, g) + s.default_penalty(*set);
          if (own + s.roughness(tried, k) >= now) continue;
          const double before = g > 0 ? s.score_midpoint(*set, g - 1) : 0.0;
          const double after = g + 1 < groups.size() ? s.score_midpoint(*set, g) : 0.0;
          if (own + before + after + s.roughness(tried, k) >= now) continue;
          s.styles = std::move(tried);
          s.group_score[g] = own;
          if (g > 0) s.midpoint_score[g - 1] = before;
          if (g + 1 < groups.size()) s.midpoint_score[g] = after;
        }
      }
      if (progress) progress(round, rounds, g, s.group_score[g]);
    }
  }
  StyleFit fit;
  fit.groups = groups;
  fit.styles = s.styles;
  fit.losses = s.group_score;
  fit.members = {"step_length_leg_lengths"};
  fit.members.insert(fit.members.end(), s.members.begin(), s.members.end());
  fit.style_fll = write_style_fll(groups, s.styles, s.members);
  return fit;
}

}  // namespace fuzzygait::training
