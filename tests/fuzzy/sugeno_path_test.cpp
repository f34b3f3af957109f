// The flat Takagi-Sugeno path (Controller::uses_sugeno_path): selected for every shipped Takagi-Sugeno
// engine and for random ones (Constant, Linear and Function consequents, consequent hedges, several blocks
// and outputs), with the general evaluator's results on random inputs.
#include <random>
#include <sstream>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::fuzzy {
namespace {

// Inputs over and beyond each range, NaN and vertices included; each path keeps its own previous outputs
// (lock-previous, Function terms that read outputs), which stay equal while the results do.
int compare_with_general_path(const Engine& engine, const std::string& what, int rows = 3000) {
  auto flat = Controller::build(engine, BuildOptions{true, true});
  auto general = Controller::build(engine, BuildOptions{true, false});
  EXPECT_TRUE(flat.ok() && general.ok()) << what;
  if (!flat.ok() || !general.ok()) return 0;
  EXPECT_TRUE(flat->uses_sugeno_path()) << what;
  EXPECT_FALSE(general->uses_fast_path()) << what;
  auto flat_ws = flat->make_workspace();
  auto general_ws = general->make_workspace();
  std::mt19937 random(11);
  std::vector<double> inputs(engine.inputs.size());
  std::vector<double> a(engine.outputs.size(), kNaN), b(engine.outputs.size(), kNaN);
  int compared = 0;
  for (int row = 0; row < rows; ++row) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto& input = engine.inputs[i];
      const double span = input.maximum - input.minimum;
      inputs[i] = std::uniform_real_distribution<double>(input.minimum - 0.2 * span, input.maximum + 0.2 * span)(random);
      if (row % 89 == 5) inputs[i] = kNaN;
      if (row % 23 == 3) inputs[i] = input.minimum + span * static_cast<double>(row % 9) / 8.0;  // on vertices
    }
    flat->evaluate(inputs, a, flat_ws);
    general->evaluate(inputs, b, general_ws);
    for (std::size_t o = 0; o < a.size(); ++o) {
      if (std::isnan(b[o])) {
        EXPECT_TRUE(std::isnan(a[o])) << what << " row " << row << " output " << o << ": " << a[o];
      } else {
        EXPECT_NEAR(a[o], b[o], 1e-12 * (1.0 + std::abs(b[o]))) << what << " row " << row << " output " << o;
        ++compared;
      }
    }
  }
  return compared;
}

bool is_takagi_sugeno(const Engine& engine) {
  for (const auto& output : engine.outputs) {
    const auto type = output.defuzzifier.type;
    if (type != DefuzzifierType::WeightedAverage && type != DefuzzifierType::WeightedSum) return false;
    for (const auto& term : output.terms)
      if (term.type != TermType::Constant && term.type != TermType::Linear && term.type != TermType::Function) return false;
  }
  return !engine.outputs.empty();
}

TEST(SugenoPath, EveryShippedTakagiSugenoEngineWithTheGeneralResults) {
  int engines = 0;
  for (const auto& path : testing::example_files(".fll")) {
    const Engine engine = testing::read_engine_or_fail(path);
    if (!is_takagi_sugeno(engine)) continue;
    EXPECT_GT(compare_with_general_path(engine, path.string()), 1000) << path;
    ++engines;
  }
  EXPECT_GE(engines, 12);  // takagi-sugeno/ (3), its octave/ (4), and their copies under original/
}

TEST(SugenoPath, NotForOtherOutputs) {
  for (const char* name : {"tsukamoto/tsukamoto.fll", "hybrid/tipper.fll", "mamdani/SimpleDimmer.fll"}) {
    const Engine engine = testing::read_engine_or_fail(testing::fuzzylite_examples() / name);
    auto controller = Controller::build(engine, BuildOptions{true});
    ASSERT_TRUE(controller.ok()) << name;
    EXPECT_FALSE(controller->uses_sugeno_path()) << name;
  }
}

// A random Takagi-Sugeno engine: 1-3 inputs, 1-3 outputs of Constant, Linear and Function terms (some
// reading outputs), one or two blocks of rules with hedges, `any`, weights and consequent hedges.
std::string random_engine(std::mt19937& random) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  std::ostringstream fll;
  fll.precision(17);
  fll << "Engine: random\n";
  const int inputs = 1 + pick(3);
  std::vector<int> term_counts;
  for (int i = 0; i < inputs; ++i) {
    fll << "InputVariable: in" << i << "\n  range: -1 1\n  lock-range: " << (pick(2) ? "true" : "false") << "\n";
    term_counts.push_back(2 + pick(4));
    for (int t = 0; t < term_counts.back(); ++t) {
      const double c = uniform(-1.2, 1.2), w = uniform(0.1, 1.0);
      switch (pick(5)) {
        case 0: fll << "  term: t" << t << " Ramp " << c << " " << (pick(2) ? c + w : c - w) << "\n"; break;
        case 1: fll << "  term: t" << t << " Triangle " << c - w << " " << c << " " << c + uniform(0.1, 1) << "\n"; break;
        case 2: fll << "  term: t" << t << " Trapezoid " << c - w << " " << c - 0.3 * w << " " << c + 0.2 * w << " " << c + w << "\n"; break;
        case 3: fll << "  term: t" << t << " Bell " << c << " " << w << " 2\n"; break;
        default: fll << "  term: t" << t << " Gaussian " << c << " " << w << " " << uniform(0.5, 1.0) << "\n"; break;
      }
    }
  }
  const int outputs = 1 + pick(3);
  for (int o = 0; o < outputs; ++o) {
    fll << "OutputVariable: out" << o << "\n  enabled: " << (pick(8) ? "true" : "false") << "\n  range: -2 3\n"
        << "  lock-range: " << (pick(2) ? "true" : "false") << "\n  lock-previous: " << (pick(2) ? "true" : "false")
        << "\n  default: " << (pick(2) ? "nan" : "0.25") << "\n  defuzzifier: " << (pick(3) ? "WeightedAverage" : "WeightedSum")
        << (pick(2) ? " TakagiSugeno" : " Automatic") << "\n";
    for (int t = 0; t < 4; ++t) {
      fll << "  term: o" << t;
      switch (pick(4)) {
        case 0: {
          fll << " Linear";
          for (int i = 0; i <= inputs; ++i) fll << " " << uniform(-2, 2);
          break;
        }
        case 1: fll << " Function " << (o > 0 && pick(2) ? "out0 * x + in0" : "sin(in0) * x - 0.5 ^ x"); break;
        default: fll << " Constant " << uniform(-2, 3); break;
      }
      fll << "\n";
    }
  }
  const char* conjunctions[] = {"Minimum", "AlgebraicProduct", "BoundedDifference", "EinsteinProduct", "HamacherProduct"};
  const char* disjunctions[] = {"Maximum", "AlgebraicSum", "BoundedSum", "NormalizedSum", "DrasticSum"};
  const char* hedges[] = {"", "", "", "very ", "not ", "somewhat ", "seldom ", "extremely very "};
  // Not `seldom` on conclusions: near a degree of 1 it turns the ulps by which the paths' memberships may
  // differ (reciprocal edge widths) into 1e-8 (1 - sqrt((1 - w) / 2)), after an or-chain that saturates.
  const char* conclusion_hedges[] = {"", "very ", "not ", "somewhat ", "extremely very "};
  for (int block = 1 + pick(2); block > 0; --block) {
    fll << "RuleBlock: rules\n  conjunction: " << conjunctions[pick(5)] << "\n  disjunction: " << disjunctions[pick(5)]
        << "\n  activation: General\n";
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
      fll << " then out" << pick(outputs) << " is " << (pick(4) ? "" : conclusion_hedges[pick(5)]) << "o" << pick(4);
      if (outputs > 1 && pick(2)) fll << " and out" << (outputs - 1) << " is " << conclusion_hedges[pick(5)] << "o" << pick(4);
      if (pick(3) == 0) fll << " with " << uniform(0.0, 1.0);
      fll << "\n";
    }
  }
  return fll.str();
}

TEST(SugenoPath, SameResultsOnRandomTakagiSugenoEngines) {
  std::mt19937 random(2026);
  int compared = 0;
  for (int n = 0; n < 150; ++n) {
    const std::string text = random_engine(random);
    auto engine = read_fll(text, "random.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
    compared += compare_with_general_path(*engine, text, 400);
  }
  EXPECT_GT(compared, 30000);
}

}  // namespace
}  // namespace fuzzygait::fuzzy
