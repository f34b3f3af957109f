#pragma once
// A fuzzy controller drawn the way the paper's Fig. 2 shows one: each variable's membership functions over
// its range, and the control curve (the output over its input) or, with two inputs, the control surface.
// The sampling functions are shared with the viewer, which draws the same curves live.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/render/plot.hpp"

namespace fuzzygait::render {

// The variable's range; where it is unbounded, the extent of its terms' parameters (or -1..1).
Range variable_range(const fuzzy::Variable& variable);

struct TermCurve {
  std::string name;
  std::vector<double> x, membership;
};

// Each term's membership at `samples` evenly spaced points of the variable's range. Terms whose value
// depends on other variables (Linear, Function) give NaN.
std::vector<TermCurve> sample_terms(const fuzzy::Variable& variable, int samples);

// The output `output` as input `input` sweeps its range, the other inputs held at `held` (one value per
// input; the swept one is ignored). NaN where no rule fires and there is no default.
std::vector<double> sample_control_curve(const fuzzy::Controller& controller, const fuzzy::Engine& engine,
                                         std::size_t input, std::size_t output, std::span<const double> held,
                                         int samples);
// The output over inputs x and y, the others held: a heat map of columns x rows samples.
Heatmap sample_control_surface(const fuzzy::Controller& controller, const fuzzy::Engine& engine, std::size_t input_x,
                               std::size_t input_y, std::size_t output, std::span<const double> held, int columns,
                               int rows);

// The middle of each input's range: where a sweep holds the inputs it does not move.
std::vector<double> middle_inputs(const fuzzy::Engine& engine);

// One panel per variable's terms, then per output its control curve (one input) or surface (two or more:
// the first two inputs, the rest held at their middles).
Figure controller_figure(const fuzzy::Engine& engine, const fuzzy::Controller& controller, const std::string& title);

}  // namespace fuzzygait::render
