#include "fuzzygait/gait/frontal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "closed_form.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::gait {
namespace {

constexpr int kCheckSamples = 200;

struct OutputSpec {
  const char* name;
  bool over_phase;  // a shape over phase (else a figure over speed)
  double min, max;  // what the 3D body accepts
};
// In FrontalController's output order: the shapes, then the speed figures.
constexpr std::array<OutputSpec, 8> kSpecs = {{{"pelvis_obliquity", true, -1.0, 1.0},
                                                 {"pelvis_rotation", true, -1.0, 1.0},
                                                 {"pelvis_shift", true, -1.0, 1.0},
                                                 {"obliquity_peak_deg", false, 0.0, 15.0},
                                                 {"rotation_peak_deg", false, 0.0, 20.0},
                                                 {"shift_peak_leg_lengths", false, 0.0, 0.1},
                                                 {"step_width_leg_lengths", false, 0.02, 0.3},
                                                 {"foot_progression_deg", false, -30.0, 30.0}}};

// Every output inside its range over its input (the other input at the middle of its range).
void check_ranges(const fuzzy::Engine& engine, const fuzzy::Controller& controller, std::size_t phase,
                  std::size_t speed, const std::array<std::size_t, 8>& outputs, const std::string& file,
                  Diagnostics& problems) {
  auto ws = controller.make_workspace();
  std::vector<double> in(2), out(engine.outputs.size());
  for (std::size_t k = 0; k < kSpecs.size(); ++k) {
    const auto& spec = kSpecs[k];
    const auto& varied = engine.inputs[spec.over_phase ? phase : speed];
    const auto& held = engine.inputs[spec.over_phase ? speed : phase];
    in[spec.over_phase ? speed : phase] = 0.5 * (held.minimum + held.maximum);
    const double lo = spec.over_phase ? 0.0 : varied.minimum, hi = spec.over_phase ? 1.0 : varied.maximum;
    for (int i = 0; i <= kCheckSamples; ++i) {
      in[spec.over_phase ? phase : speed] = lo + (hi - lo) * i / kCheckSamples;
      std::fill(out.begin(), out.end(), fuzzy::kNaN);
      controller.evaluate(in, out, ws);
      const double v = out[outputs[k]];
      const double slack = 1e-9 * (std::abs(spec.min) + std::abs(spec.max));
      if (std::isfinite(v) && v >= spec.min - slack && v <= spec.max + slack) continue;
      problems.push_back({file, engine.outputs[outputs[k]].line, 1,
                          std::string("output ") + spec.name + ": expected " + fuzzy::format_number(spec.min) +
                              " to " + fuzzy::format_number(spec.max) + " at every " +
                              (spec.over_phase ? "phase" : "speed") + "; at " + fuzzy::format_number(in[spec.over_phase ? phase : speed]) +
                              " it is " + fuzzy::format_number(v) + (std::isfinite(v) ? "" : " (no rule fires there)")});
      break;
    }
  }
}

}  // namespace

Result<FrontalController> FrontalController::build(const fuzzy::Engine& engine, const std::string& file) {
  Diagnostics problems;
  const auto phase = engine.input_index("phase");
  const auto speed = engine.input_index("speed");
  if (!phase || !speed || engine.inputs.size() != 2) {
    problems.push_back({file, 0, 0,
                        "expected two input variables, phase (0 at heel strike to 1 at the next) and speed (v / "
                        "sqrt(g L))"});
    return problems;
  }
  const auto& phase_input = engine.inputs[*phase];
  if (!(phase_input.minimum <= 0.0 && phase_input.maximum >= 1.0))
    problems.push_back({file, phase_input.line, 1, "phase: expected a range that covers 0 to 1, e.g. range: 0 1"});
  const auto& speed_input = engine.inputs[*speed];
  if (!(std::isfinite(speed_input.minimum) && std::isfinite(speed_input.maximum) &&
        speed_input.minimum < speed_input.maximum && speed_input.minimum >= 0.0))
    problems.push_back({file, speed_input.line, 1, "speed: expected a finite range from 0 or more, e.g. range: 0 1"});
  FrontalController frontal;
  for (std::size_t k = 0; k < kSpecs.size(); ++k) {
    const auto index = engine.output_index(kSpecs[k].name);
    if (!index) {
      problems.push_back({file, 0, 0, std::string("expected an output variable named ") + kSpecs[k].name});
      continue;
    }
    frontal.output_[k] = *index;
  }
  for (const auto& output : engine.outputs) {
    const bool known = std::any_of(kSpecs.begin(), kSpecs.end(),
                                   [&](const OutputSpec& s) { return output.name == s.name; });
    if (!known)
      problems.push_back({file, output.line, 1,
                          "output " + output.name +
                              ": expected one of pelvis_obliquity, pelvis_rotation, pelvis_shift, obliquity_peak_deg, "
                              "rotation_peak_deg, shift_peak_leg_lengths, step_width_leg_lengths, foot_progression_deg"});
  }
  if (!problems.empty()) return problems;
  auto built = build_closed_form(engine, file);
  if (!built) return built.errors();
  frontal.controller_.emplace(std::move(built).value());
  frontal.phase_input_ = *phase;
  frontal.speed_input_ = *speed;
  frontal.speed_min_ = speed_input.minimum;
  frontal.speed_max_ = speed_input.maximum;
  check_ranges(engine, *frontal.controller_, *phase, *speed, frontal.output_, file, problems);
  if (!problems.empty()) return problems;
  auto ws = frontal.controller_->make_workspace();
  frontal.samples_.reserve(kShapeSamples);
  for (std::size_t k = 0; k < kShapeSamples; ++k)
    frontal.samples_.push_back(frontal.shape_at(static_cast<double>(k) / kShapeSamples, ws));
  return frontal;
}

FrontalStyle FrontalController::style_at(double speed) const {
  std::vector<double> in(2, 0.5), out(controller_->output_count(), fuzzy::kNaN);
  in[speed_input_] = std::clamp(speed, speed_min_, speed_max_);
  auto ws = controller_->make_workspace();
  controller_->evaluate(in, out, ws);
  // Between the build's samples a gap in the rules could leave an output unfired: it then rests at 0 (or the
  // nearest value its range allows), never NaN.
  const auto value = [&](std::size_t k) {
    const double v = std::isfinite(out[output_[k]]) ? out[output_[k]] : 0.0;
    return std::clamp(v, kSpecs[k].min, kSpecs[k].max);
  };
  return {value(3), value(4), value(5), value(6), value(7)};
}

FrontalShape FrontalController::shape_at(double phase, fuzzy::Controller::Workspace& workspace) const noexcept {
  std::array<double, 2> in{};
  std::array<double, kSpecs.size()> out{};
  out.fill(fuzzy::kNaN);
  in[phase_input_] = phase - std::floor(phase);
  in[speed_input_] = 0.5 * (speed_min_ + speed_max_);
  controller_->evaluate(in, std::span<double>(out.data(), controller_->output_count()), workspace);
  const auto value = [&](std::size_t k) { return std::isfinite(out[output_[k]]) ? std::clamp(out[output_[k]], -1.0, 1.0) : 0.0; };
  return {value(0), value(1), value(2)};
}


FrontalShape FrontalController::curve_at(double phase) const noexcept {
  static_assert((kShapeSamples & (kShapeSamples - 1)) == 0, "a power of two: the wrap is a mask");
  constexpr std::size_t kMask = kShapeSamples - 1;
  // The sample below and the share of the way to the next, by integer truncation (std::floor is a library
  // call on x86-64's baseline): the phase is a stride or two from its heel strike, far inside 64 bits.
  const double u = std::isfinite(phase) && std::abs(phase) < 1e9 ? phase * kShapeSamples : 0.0;
  auto whole = static_cast<std::int64_t>(u);
  if (static_cast<double>(whole) > u) --whole;
  const double t = u - static_cast<double>(whole);
  const auto k = static_cast<std::size_t>(whole) & kMask;
  const auto at = [this, k](std::size_t offset) -> const FrontalShape& {
    return samples_[(k + offset + kMask) & kMask];
  };
  const FrontalShape &a = at(0), &b = at(1), &c = at(2), &d = at(3);  // samples k - 1, k, k + 1, k + 2
  // Catmull-Rom through b (t = 0) and c (t = 1), its slopes from the neighbours.
  const auto spline = [t](double p0, double p1, double p2, double p3) {
    const double v = p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
    return std::clamp(v, -1.0, 1.0);
  };
  return {spline(a.obliquity, b.obliquity, c.obliquity, d.obliquity), spline(a.rotation, b.rotation, c.rotation, d.rotation),
          spline(a.shift, b.shift, c.shift, d.shift)};
}

}  // namespace fuzzygait::gait
