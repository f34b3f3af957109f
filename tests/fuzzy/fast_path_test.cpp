// The flat fast path (BuildOptions::fast_path): selected where the engine allows it, and the same results
// as the general path on the walk's controllers and on random additive and Takagi-Sugeno engines.
#include <filesystem>
#include <random>

#include "fuzzy_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "support/random_engine.hpp"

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
    testing::random_inputs(engine, random, row, {97, 5, 31, 3, 4}, inputs);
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
  for (const auto& path : testing::walk_controller_files()) {
    const Engine engine = testing::read_engine_or_fail(path);
    for (const bool exact : {true, false}) {
      auto controller = Controller::build(engine, BuildOptions{exact});
      ASSERT_TRUE(controller.ok()) << path;
      EXPECT_TRUE(controller->uses_fast_path()) << path;
      expect_same_results(engine, exact, path.string());
    }
    ++count;
  }
  EXPECT_GE(count, 9);
}

TEST(FastPath, SameResultsOnRandomAdditiveAndTakagiSugenoEngines) {
  std::mt19937 random(2012);
  for (int n = 0; n < 60; ++n) {
    const bool takagi_sugeno = n % 2 == 1;
    const std::string text = testing::random_flat_engine(random, takagi_sugeno);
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
  EXPECT_FALSE(uses_fast_path("  rule: if a is lo then z is very lo\n"));                 // consequent hedge
  EXPECT_FALSE(uses_fast_path("  rule: if a is lo and a is hi or a is lo then z is lo\n"));  // two operators
  EXPECT_FALSE(uses_fast_path("  activation: Highest 1\n  rule: if a is lo then z is lo\n"));
  EXPECT_FALSE(uses_fast_path("  rule: if z is lo then z is hi\n"));  // reads an output
}

}  // namespace
}  // namespace fuzzygait::fuzzy
