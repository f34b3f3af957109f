// style.fll: the key poses and timing as functions of the walking speed, checked and compiled once.
#include "fuzzygait/gait/style_controller.hpp"

#include <algorithm>
#include <cmath>

#include "closed_form.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::gait {
namespace {

constexpr const char* kSpeedInput = "speed";
// Checked at this many points over the input's range: a value out of a member's range anywhere fails the set.
constexpr int kCheckSamples = 256;

}  // namespace

Result<fuzzy::Controller> build_closed_form(const fuzzy::Engine& engine, const std::string& file) {
  auto built = fuzzy::Controller::build(engine, {.exact = true});
  Diagnostics problems;
  if (!built) {
    for (auto d : built.errors()) {
      if (d.file.empty()) d.file = file;
      problems.push_back(std::move(d));
    }
    return problems;
  }
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
    if (!built->has_exact_form(o))
      problems.push_back({file, engine.outputs[o].line, 1,
                          "output " + engine.outputs[o].name +
                              ": expected a closed form (Takagi-Sugeno constant or linear terms with "
                              "WeightedAverage, or product implication, sum aggregation and centroid)"});
  }
  if (!problems.empty()) return problems;
  return built;
}

double dimensionless_speed(double speed_m_per_s, double leg_length_m) noexcept {
  return speed_m_per_s / std::sqrt(kGravityM_S2 * leg_length_m);
}

Result<StyleController> StyleController::build(const fuzzy::Engine& engine, const std::string& file) {
  Diagnostics problems;
  const auto speed = engine.input_index(kSpeedInput);
  if (!speed || engine.inputs.size() != 1) {
    problems.push_back({file, 0, 0, "expected exactly one input variable, named speed (v / sqrt(g L))"});
    return problems;
  }
  const auto& input = engine.inputs[*speed];
  if (!(std::isfinite(input.minimum) && std::isfinite(input.maximum) && input.minimum < input.maximum &&
        input.minimum >= 0.0)) {
    problems.push_back({file, input.line, 1,
                        "speed: expected a finite range from 0 or more, e.g. range: 0.1 0.9"});
  }
  StyleController style;
  if (engine.outputs.empty()) problems.push_back({file, 0, 0, "expected at least one output (a style.json key)"});
  for (const auto& output : engine.outputs) {
    const StyleMember* member = find_style_member(output.name);
    if (member == nullptr || output.name == "tempo_steps_per_min") {
      problems.push_back({file, output.line, 1,
                          "output " + output.name +
                              ": expected a style key of style.json other than tempo_steps_per_min (the tempo "
                              "follows from the speed and the step length), e.g. knee_loading_deg"});
      continue;
    }
    if (std::find(style.names_.begin(), style.names_.end(), output.name) != style.names_.end()) {
      problems.push_back({file, output.line, 1, "output " + output.name + ": named twice"});
      continue;
    }
    style.members_.push_back(member->member);
    style.ranges_.push_back({member->min, member->max});
    style.names_.push_back(output.name);
  }
  if (!problems.empty()) return problems;
  auto built = build_closed_form(engine, file);
  if (!built) return built.errors();
  style.controller_.emplace(std::move(built).value());
  style.speed_input_ = *speed;
  style.speed_min_ = input.minimum;
  style.speed_max_ = input.maximum;

  // Every output must be a value style.json would accept, over the whole range of speeds.
  auto ws = style.controller_->make_workspace();
  std::vector<double> in(1), out(engine.outputs.size());
  for (std::size_t o = 0; o < out.size(); ++o) {
    const StyleMember* member = find_style_member(style.names_[o]);
    for (int i = 0; i <= kCheckSamples; ++i) {
      in[0] = input.minimum + (input.maximum - input.minimum) * i / kCheckSamples;
      std::fill(out.begin(), out.end(), fuzzy::kNaN);
      style.controller_->evaluate(in, out, ws);
      // Between two values at a range's end, the weighted average may round an ulp past it: allowed, and
      // clamped in style_at.
      const double slack = 1e-9 * (std::abs(member->min) + std::abs(member->max));
      if (!(std::isfinite(out[o]) && out[o] >= member->min - slack && out[o] <= member->max + slack)) {
        problems.push_back({file, engine.outputs[o].line, 1,
                            "output " + style.names_[o] + ": expected " + fuzzy::format_number(member->min) + " to " +
                                fuzzy::format_number(member->max) + " at every speed; at speed " + fuzzy::format_number(in[0]) + " it is " +
                                fuzzy::format_number(out[o]) + (std::isfinite(out[o]) ? "" : " (no rule fires there)")});
        break;
      }
    }
  }
  if (!problems.empty()) return problems;
  return style;
}

Style StyleController::style_at(const Style& base, double speed, std::span<const std::string> keep) const {
  Style style = base;
  std::vector<double> in(controller_->input_count()), out(members_.size(), fuzzy::kNaN);
  in[speed_input_] = std::clamp(speed, speed_min_, speed_max_);
  auto ws = controller_->make_workspace();
  controller_->evaluate(in, out, ws);
  for (std::size_t o = 0; o < members_.size(); ++o) {
    if (std::find(keep.begin(), keep.end(), names_[o]) == keep.end())
      style.*(members_[o]) = std::clamp(out[o], ranges_[o].first, ranges_[o].second);
  }
  return style;
}

bool StyleController::sets(std::string_view member) const {
  return std::find(names_.begin(), names_.end(), member) != names_.end();
}

}  // namespace fuzzygait::gait
