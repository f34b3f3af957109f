#include "fuzzygait/render/controller_plots.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::render {
namespace {

std::vector<double> linspace(Range range, int samples) {
  std::vector<double> x(static_cast<std::size_t>(std::max(2, samples)));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = range.lo + (range.hi - range.lo) * static_cast<double>(i) / static_cast<double>(x.size() - 1);
  return x;
}

bool depends_on_other_variables(fuzzy::TermType type) {
  return type == fuzzy::TermType::Linear || type == fuzzy::TermType::Function;
}

// Takagi-Sugeno consequents (Constant, Linear, Function) are values, not membership functions over the
// output: an output made only of them gets no membership panel (its control curve shows what it does).
bool has_membership_functions(const fuzzy::Variable& variable) {
  for (const auto& term : variable.terms)
    if (!depends_on_other_variables(term.type) && term.type != fuzzy::TermType::Constant) return true;
  return false;
}

// Distinct, readable colours for up to eight terms; they repeat after that.
Rgb term_colour(std::size_t index) {
  static constexpr Rgb kColours[] = {{0.12, 0.38, 0.75}, {0.85, 0.33, 0.10}, {0.20, 0.60, 0.25}, {0.60, 0.25, 0.65},
                                     {0.85, 0.65, 0.10}, {0.10, 0.65, 0.70}, {0.55, 0.35, 0.20}, {0.90, 0.40, 0.60}};
  return kColours[index % (sizeof kColours / sizeof kColours[0])];
}

Panel terms_panel(const fuzzy::Variable& variable, bool is_output) {
  Panel panel;
  panel.title = (is_output ? "output " : "input ") + variable.name + ": membership functions";
  panel.x_label = variable.name;
  panel.y_label = "membership";
  panel.x_range = variable_range(variable);
  panel.y_range = Range{0.0, 1.05};
  const auto curves = sample_terms(variable, 301);
  for (std::size_t i = 0; i < curves.size(); ++i)
    panel.series.push_back({curves[i].name, curves[i].x, curves[i].membership, term_colour(i), 2.0, false});
  return panel;
}

Panel control_curve_panel(const fuzzy::Engine& engine, const fuzzy::Controller& controller, std::size_t output) {
  const auto& input = engine.inputs[0];
  Panel panel;
  panel.title = "control curve: " + engine.outputs[output].name + " over " + input.name;
  panel.x_label = input.name;
  panel.y_label = engine.outputs[output].name;
  panel.x_range = variable_range(input);
  const auto held = middle_inputs(engine);
  panel.series.push_back({"", linspace(*panel.x_range, 301),
                          sample_control_curve(controller, engine, 0, output, held, 301), {0.1, 0.1, 0.1}, 2.4, false});
  panel.legend = false;
  return panel;
}

Panel control_surface_panel(const fuzzy::Engine& engine, const fuzzy::Controller& controller, std::size_t output) {
  Panel panel;
  panel.title = "control surface: " + engine.outputs[output].name;
  panel.x_label = engine.inputs[0].name;
  panel.y_label = engine.inputs[1].name;
  panel.heatmap = sample_control_surface(controller, engine, 0, 1, output, middle_inputs(engine), 80, 60);
  panel.legend = false;
  return panel;
}

}  // namespace

Range variable_range(const fuzzy::Variable& variable) {
  Range range{variable.minimum, variable.maximum};
  if (std::isfinite(range.lo) && std::isfinite(range.hi) && range.hi > range.lo) return range;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& term : variable.terms)
    for (double p : term.parameters)
      if (std::isfinite(p)) {
        lo = std::min(lo, p);
        hi = std::max(hi, p);
      }
  if (!std::isfinite(range.lo)) range.lo = std::isfinite(lo) ? lo : -1.0;
  if (!std::isfinite(range.hi)) range.hi = std::isfinite(hi) ? hi : 1.0;
  if (range.hi <= range.lo) range.hi = range.lo + 1.0;
  return range;
}

std::vector<TermCurve> sample_terms(const fuzzy::Variable& variable, int samples) {
  const auto x = linspace(variable_range(variable), samples);
  std::vector<TermCurve> curves;
  for (const auto& term : variable.terms) {
    TermCurve curve{term.name, x, std::vector<double>(x.size(), NAN)};
    if (!depends_on_other_variables(term.type))
      for (std::size_t i = 0; i < x.size(); ++i) curve.membership[i] = fuzzy::shape_membership(term, x[i]);
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::vector<double> middle_inputs(const fuzzy::Engine& engine) {
  std::vector<double> middles;
  for (const auto& input : engine.inputs) {
    const Range range = variable_range(input);
    middles.push_back(0.5 * (range.lo + range.hi));
  }
  return middles;
}

std::vector<double> sample_control_curve(const fuzzy::Controller& controller, const fuzzy::Engine& engine,
                                         std::size_t input, std::size_t output, std::span<const double> held,
                                         int samples) {
  const auto x = linspace(variable_range(engine.inputs[input]), samples);
  std::vector<double> inputs(held.begin(), held.end());
  inputs.resize(controller.input_count(), 0.0);
  std::vector<double> outputs(controller.output_count(), NAN);
  auto workspace = controller.make_workspace();
  std::vector<double> y(x.size(), NAN);
  for (std::size_t i = 0; i < x.size(); ++i) {
    inputs[input] = x[i];
    std::fill(outputs.begin(), outputs.end(), NAN);  // each sample on its own, no lock-previous carry-over
    controller.evaluate(inputs, outputs, workspace);
    if (output < outputs.size()) y[i] = outputs[output];
  }
  return y;
}

Heatmap sample_control_surface(const fuzzy::Controller& controller, const fuzzy::Engine& engine, std::size_t input_x,
                               std::size_t input_y, std::size_t output, std::span<const double> held, int columns,
                               int rows) {
  Heatmap map;
  map.x = variable_range(engine.inputs[input_x]);
  map.y = variable_range(engine.inputs[input_y]);
  map.columns = columns;
  map.rows = rows;
  map.value_label = output < engine.outputs.size() ? engine.outputs[output].name : "";
  std::vector<double> inputs(held.begin(), held.end());
  inputs.resize(controller.input_count(), 0.0);
  std::vector<double> outputs(controller.output_count(), NAN);
  auto workspace = controller.make_workspace();
  for (int row = 0; row < rows; ++row) {
    // Cell centres, so the map covers the ranges exactly.
    inputs[input_y] = map.y.lo + (map.y.hi - map.y.lo) * (row + 0.5) / rows;
    for (int col = 0; col < columns; ++col) {
      inputs[input_x] = map.x.lo + (map.x.hi - map.x.lo) * (col + 0.5) / columns;
      std::fill(outputs.begin(), outputs.end(), NAN);
      controller.evaluate(inputs, outputs, workspace);
      map.values.push_back(output < outputs.size() ? outputs[output] : NAN);
    }
  }
  return map;
}

Figure controller_figure(const fuzzy::Engine& engine, const fuzzy::Controller& controller, const std::string& title) {
  Figure figure;
  figure.title = title;
  for (const auto& input : engine.inputs) figure.panels.push_back(terms_panel(input, false));
  for (const auto& output : engine.outputs)
    if (has_membership_functions(output)) figure.panels.push_back(terms_panel(output, true));
  for (std::size_t o = 0; o < engine.outputs.size() && !engine.inputs.empty(); ++o) {
    figure.panels.push_back(engine.inputs.size() == 1 ? control_curve_panel(engine, controller, o)
                                                      : control_surface_panel(engine, controller, o));
  }
  figure.columns = figure.panels.size() <= 4 ? static_cast<int>(std::max<std::size_t>(1, figure.panels.size())) : 3;
  if (figure.panels.size() == 4) figure.columns = 2;
  return figure;
}

}  // namespace fuzzygait::render
