#pragma once
// Random fuzzy engines (FLL text) and random input rows for the tests that compare two ways of evaluating
// one engine (the flat paths against the general one, many rows at once against one row at a time).
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::testing {

// Where a row of random_inputs() puts NaN and where vertices: row % nan_period == nan_phase gives NaN in
// every input, row % vertex_period == vertex_phase the point (row % (vertex_steps + 1)) / vertex_steps of
// each range (on or near term vertices); other rows are uniform over each range widened by 20 % per side.
struct InputPattern {
  int nan_period = 97, nan_phase = 5;
  int vertex_period = 31, vertex_phase = 3, vertex_steps = 4;
};

inline void random_inputs(const fuzzy::Engine& engine, std::mt19937& random, int row,
                          const InputPattern& pattern, std::vector<double>& inputs) {
  inputs.resize(engine.inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto& input = engine.inputs[i];
    const double span = input.maximum - input.minimum;
    inputs[i] = std::uniform_real_distribution<double>(input.minimum - 0.2 * span,
                                                       input.maximum + 0.2 * span)(random);
    if (row % pattern.nan_period == pattern.nan_phase) inputs[i] = std::nan("");
    if (row % pattern.vertex_period == pattern.vertex_phase)
      inputs[i] = input.minimum + span * static_cast<double>(row % (pattern.vertex_steps + 1)) /
                                      static_cast<double>(pattern.vertex_steps);
  }
}

// 1-3 inputs over [-1, 1] (some lock-range), each of 2-5 Ramp, Triangle, Trapezoid, Gaussian terms (and Bell
// ones when `bell`); returns the term count of each input. Draws in the same order whichever engine asks.
inline std::vector<int> random_input_variables(std::ostringstream& fll, std::mt19937& random, bool bell) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  const int inputs = 1 + pick(3);
  std::vector<int> term_counts;
  for (int i = 0; i < inputs; ++i) {
    fll << "InputVariable: in" << i << "\n  range: -1 1\n  lock-range: " << (pick(2) ? "true" : "false")
        << "\n";
    term_counts.push_back(2 + pick(4));
    for (int t = 0; t < term_counts.back(); ++t) {
      const double c = uniform(-1.2, 1.2), w = uniform(0.1, 1.0);
      const int shape = pick(bell ? 5 : 4);
      if (shape == 0) {
        fll << "  term: t" << t << " Ramp " << c << " " << (pick(2) ? c + w : c - w) << "\n";
      } else if (shape == 1) {
        fll << "  term: t" << t << " Triangle " << c - w << " " << c << " " << c + uniform(0.1, 1) << "\n";
      } else if (shape == 2) {
        fll << "  term: t" << t << " Trapezoid " << c - w << " " << c - 0.3 * w << " " << c + 0.2 * w << " "
            << c + w << "\n";
      } else if (shape == 3 && bell) {
        fll << "  term: t" << t << " Bell " << c << " " << w << " 2\n";
      } else {
        fll << "  term: t" << t << " Gaussian " << c << " " << w << " " << uniform(0.5, 1.0) << "\n";
      }
    }
  }
  return term_counts;
}

// A random engine: 1-3 inputs of Ramp/Triangle/Trapezoid/Gaussian terms (some lock-range), rules that
// chain one operator over propositions with hedges or `any`, weights, and outputs either additive Mamdani or
// Takagi-Sugeno constants.
inline std::string random_flat_engine(std::mt19937& random, bool takagi_sugeno) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  std::ostringstream fll;
  fll.precision(17);
  fll << "Engine: random\n";
  const std::vector<int> term_counts = random_input_variables(fll, random, false);
  const int inputs = static_cast<int>(term_counts.size());
  const int outputs = 1 + pick(2);
  for (int o = 0; o < outputs; ++o) {
    fll << "OutputVariable: out" << o << "\n  range: -2 3\n  lock-range: " << (pick(2) ? "true" : "false")
        << "\n  lock-previous: " << (pick(2) ? "true" : "false")
        << "\n  default: " << (pick(2) ? "nan" : "0.25") << "\n";
    if (takagi_sugeno) {
      fll << "  defuzzifier: " << (pick(3) ? "WeightedAverage" : "WeightedSum") << " TakagiSugeno\n";
      for (int t = 0; t < 4; ++t) fll << "  term: o" << t << " Constant " << uniform(-2, 3) << "\n";
    } else {
      fll << "  aggregation: UnboundedSum\n  defuzzifier: Centroid 100\n";
      for (int t = 0; t < 4; ++t) {
        const double c = uniform(-2.5, 3.5);
        fll << "  term: o" << t << " Triangle " << c - 0.5 << " " << c << " " << c + uniform(0.2, 1) << "\n";
      }
    }
  }
  const char* conjunctions[] = {"Minimum", "AlgebraicProduct", "BoundedDifference", "EinsteinProduct"};
  const char* disjunctions[] = {"Maximum", "AlgebraicSum", "BoundedSum", "NormalizedSum"};
  fll << "RuleBlock: rules\n  conjunction: " << conjunctions[pick(4)]
      << "\n  disjunction: " << disjunctions[pick(4)]
      << "\n  implication: AlgebraicProduct\n  activation: General\n";
  const int rules = 1 + pick(8);
  for (int r = 0; r < rules; ++r) {
    const char* op = pick(2) ? " and " : " or ";
    const int operands = 1 + pick(3);
    fll << "  rule: if ";
    for (int k = 0; k < operands; ++k) {
      const int i = pick(inputs);
      const char* hedges[] = {"", "", "", "very ", "not ", "somewhat ", "seldom ", "extremely very "};
      fll << (k ? op : "") << "in" << i << " is ";
      if (pick(12) == 0) {
        fll << "any";
      } else {
        fll << hedges[pick(8)] << "t" << pick(term_counts[static_cast<std::size_t>(i)]);
      }
    }
    fll << " then out" << pick(outputs) << " is o" << pick(4);
    if (outputs > 1 && pick(2)) fll << " and out" << (outputs - 1) << " is o" << pick(4);
    if (pick(3) == 0) fll << " with " << uniform(0.0, 1.0);
    fll << "\n";
  }
  return fll.str();
}

// A random Takagi-Sugeno engine: 1-3 inputs, 1-3 outputs of Constant, Linear and Function terms (some
// reading outputs), one or two blocks of rules with hedges, `any`, weights and consequent hedges.
inline std::string random_takagi_sugeno_engine(std::mt19937& random) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  std::ostringstream fll;
  fll.precision(17);
  fll << "Engine: random\n";
  const std::vector<int> term_counts = random_input_variables(fll, random, true);
  const int inputs = static_cast<int>(term_counts.size());
  const int outputs = 1 + pick(3);
  for (int o = 0; o < outputs; ++o) {
    fll << "OutputVariable: out" << o << "\n  enabled: " << (pick(8) ? "true" : "false")
        << "\n  range: -2 3\n"
        << "  lock-range: " << (pick(2) ? "true" : "false")
        << "\n  lock-previous: " << (pick(2) ? "true" : "false")
        << "\n  default: " << (pick(2) ? "nan" : "0.25")
        << "\n  defuzzifier: " << (pick(3) ? "WeightedAverage" : "WeightedSum")
        << (pick(2) ? " TakagiSugeno" : " Automatic") << "\n";
    for (int t = 0; t < 4; ++t) {
      fll << "  term: o" << t;
      switch (pick(4)) {
        case 0: {
          fll << " Linear";
          for (int i = 0; i <= inputs; ++i) fll << " " << uniform(-2, 2);
          break;
        }
        case 1:
          fll << " Function " << (o > 0 && pick(2) ? "out0 * x + in0" : "sin(in0) * x - 0.5 ^ x");
          break;
        default:
          fll << " Constant " << uniform(-2, 3);
          break;
      }
      fll << "\n";
    }
  }
  const char* conjunctions[] = {"Minimum", "AlgebraicProduct", "BoundedDifference", "EinsteinProduct",
                                "HamacherProduct"};
  const char* disjunctions[] = {"Maximum", "AlgebraicSum", "BoundedSum", "NormalizedSum", "DrasticSum"};
  const char* hedges[] = {"", "", "", "very ", "not ", "somewhat ", "seldom ", "extremely very "};
  // Not `seldom` on conclusions: near a degree of 1 it turns the ulps by which the paths' memberships may
  // differ (reciprocal edge widths) into 1e-8 (1 - sqrt((1 - w) / 2)), after an or-chain that saturates.
  const char* conclusion_hedges[] = {"", "very ", "not ", "somewhat ", "extremely very "};
  for (int block = 1 + pick(2); block > 0; --block) {
    fll << "RuleBlock: rules\n  conjunction: " << conjunctions[pick(5)]
        << "\n  disjunction: " << disjunctions[pick(5)] << "\n  activation: General\n";
    for (int r = 1 + pick(10); r > 0; --r) {
      const char* op = pick(2) ? " and " : " or ";
      fll << "  rule: if ";
      for (int k = 0, operands = 1 + pick(4); k < operands; ++k) {
        const int i = pick(inputs);
        fll << (k ? op : "") << "in" << i << " is ";
        if (pick(12) == 0) {
          fll << "any";
        } else {
          fll << hedges[pick(8)] << "t" << pick(term_counts[static_cast<std::size_t>(i)]);
        }
      }
      fll << " then out" << pick(outputs) << " is " << (pick(4) ? "" : conclusion_hedges[pick(5)]) << "o"
          << pick(4);
      if (outputs > 1 && pick(2))
        fll << " and out" << (outputs - 1) << " is " << conclusion_hedges[pick(5)] << "o" << pick(4);
      if (pick(3) == 0) fll << " with " << uniform(0.0, 1.0);
      fll << "\n";
    }
  }
  return fll.str();
}

}  // namespace fuzzygait::testing
