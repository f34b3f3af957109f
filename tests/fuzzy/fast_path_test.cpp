// The flat fast path (BuildOptions::fast_path): selected where the engine allows it, and the same results
// as the general path on the walk's controllers and on random additive and Takagi-Sugeno engines.
#include <filesystem>
#include <random>
#include <sstream>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::fuzzy {
namespace {

Engine parse(const std::string& text) {
  auto engine = read_fll(text, "test.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
  return engine.ok() ? *engine : Engine{};
}

// Inputs over and beyond each range, NaN included, and both paths fed the same previous outputs.
void expect_same_results(const Engine& engine, bool exact, const std::string& what) {
  auto fast = Controller::build(engine, BuildOptions{exact, true});
  auto general = Controller::build(engine, BuildOptions{exact, false});
  ASSERT_TRUE(fast.ok() && general.ok()) << what;
  EXPECT_FALSE(general->uses_fast_path()) << what;
  auto fast_ws = fast->make_workspace();
  auto general_ws = general->make_workspace();
  std::mt19937 random(7);
  std::vector<double> inputs(engine.inputs.size());
  std::vector<double> a(engine.outputs.size(), kNaN), b(engine.outputs.size(), kNaN);
  int compared = 0;  // finite results: the comparison must not be NaN against NaN throughout
  for (int row = 0; row < 2000; ++row) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto& input = engine.inputs[i];
      const double span = input.maximum - input.minimum;
      inputs[i] = std::uniform_real_distribution<double>(input.minimum - 0.2 * span, input.maximum + 0.2 * span)(random);
      if (row % 97 == 5) inputs[i] = kNaN;
      if (row % 31 == 3) inputs[i] = input.minimum + span * static_cast<double>(row % 5) / 4.0;  // on vertices
    }
    fast->evaluate(inputs, a, fast_ws);
    general->evaluate(inputs, b, general_ws);
    for (std::size_t o = 0; o < a.size(); ++o) {
      if (std::isnan(b[o])) {
        EXPECT_TRUE(std::isnan(a[o])) << what << " row " << row;
      } else {
        EXPECT_NEAR(a[o], b[o], 1e-12 * (1.0 + std::abs(b[o]))) << what << " row " << row;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 100) << what;
}

TEST(FastPath, SelectedForEveryWalkControllerWithTheSameResults) {
  int count = 0;
  for (const auto& set : std::filesystem::directory_iterator(std::filesystem::path(FUZZYGAIT_SOURCE_DIR) / "data/controllers")) {
    for (const auto& file : std::filesystem::directory_iterator(set.path())) {
      if (file.path().extension() != ".fll") continue;
      const Engine engine = testing::read_engine_or_fail(file.path());
      for (const bool exact : {true, false}) {
        auto controller = Controller::build(engine, BuildOptions{exact});
        ASSERT_TRUE(controller.ok()) << file.path();
        EXPECT_TRUE(controller->uses_fast_path()) << file.path();
        expect_same_results(engine, exact, file.path().string());
      }
      ++count;
    }
  }
  EXPECT_GE(count, 9);
}

// A random engine: 1-3 inputs of Ramp/Triangle/Trapezoid/Gaussian terms (some lock-range), rules that
// chain one operator over propositions with hedges or `any`, weights, and outputs either additive Mamdani or Takagi-Sugeno constants.
std::string random_engine(std::mt19937& random, bool takagi_sugeno) {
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
      switch (pick(4)) {
        case 0: fll << "  term: t" << t << " Ramp " << c << " " << (pick(2) ? c + w : c - w) << "\n"; break;
        case 1: fll << "  term: t" << t << " Triangle " << c - w << " " << c << " " << c + uniform(0.1, 1) << "\n"; break;
        case 2: fll << "  term: t" << t << " Trapezoid " << c - w << " " << c - 0.3 * w << " " << c + 0.2 * w << " " << c + w << "\n"; break;
        default: fll << "  term: t" << t << " Gaussian " << c << " " << w << " " << uniform(0.5, 1.0) << "\n"; break;
      }
    }
  }
  const int outputs = 1 + pick(2);
  for (int o = 0; o < outputs; ++o) {
    fll << "OutputVariable: out" << o << "\n  range: -2 3\n  lock-range: " << (pick(2) ? "true" : "false")
        << "\n  lock-previous: " << (pick(2) ? "true" : "false") << "\n  default: " << (pick(2) ? "nan" : "0.25") << "\n";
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
  fll << "RuleBlock: rules\n  conjunction: " << conjunctions[pick(4)] << "\n  disjunction: " << disjunctions[pick(4)]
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

TEST(FastPath, SameResultsOnRandomAdditiveAndTakagiSugenoEngines) {
  std::mt19937 random(2012);
  for (int n = 0; n < 60; ++n) {
    const bool takagi_sugeno = n % 2 == 1;
    const std::string text = random_engine(random, takagi_sugeno);
    const Engine engine = parse(text);
    auto controller = Controller::build(engine, BuildOptions{true});
    ASSERT_TRUE(controller.ok()) << text;
    EXPECT_TRUE(controller->uses_fast_path()) << text;
    expect_same_results(engine, true, text);
    if (!takagi_sugeno) expect_same_results(engine, false, text);
  }
}

TEST(FastPath, GeneralPathWhereTheEngineNeedsIt) {
  const std::string base =
      "Engine: e\nInputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n"
      "OutputVariable: z\n  range: 0 1\n  aggregation: UnboundedSum\n  defuzzifier: Centroid 100\n"
      "  term: lo Triangle 0 0.25 0.5\n  term: hi Triangle 0.5 0.75 1\n"
      "RuleBlock: b\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: AlgebraicProduct\n";
  const auto uses_fast_path = [&](const std::string& rules) {
    const Engine engine = parse(base + rules);
    auto controller = Controller::build(engine, BuildOptions{true});
    EXPECT_TRUE(controller.ok() && !engine.rule_blocks.empty()) << rules;
    return controller.ok() && controller->uses_fast_path();
  };
  EXPECT_TRUE(uses_fast_path("  rule: if a is lo then z is lo\n  rule: if a is hi then z is hi with 0.5\n"));
  EXPECT_TRUE(uses_fast_path("  rule: if a is very not lo or a is any then z is lo\n"));  // hedges, `any`
  EXPECT_FALSE(uses_fast_path("  rule: if a is lo then z is very lo\n"));      // consequent hedge
  EXPECT_FALSE(uses_fast_path("  rule: if a is lo and a is hi or a is lo then z is lo\n"));  // two operators
  EXPECT_FALSE(uses_fast_path("  activation: Highest 1\n  rule: if a is lo then z is lo\n"));
  EXPECT_FALSE(uses_fast_path("  rule: if z is lo then z is hi\n"));           // reads an output
}

}  // namespace
}  // namespace fuzzygait::fuzzy
