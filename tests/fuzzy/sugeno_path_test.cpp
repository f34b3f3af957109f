// The flat Takagi-Sugeno path (Controller::uses_sugeno_path): selected for every shipped Takagi-Sugeno
// engine and for random ones (Constant, Linear and Function consequents, consequent hedges, several blocks
// and outputs), with the general evaluator's results on random inputs.
#include <random>

#include "fuzzy_support.hpp"
#include "support/random_engine.hpp"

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
    testing::random_inputs(engine, random, row, {89, 5, 23, 3, 8}, inputs);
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

TEST(SugenoPath, SameResultsOnRandomTakagiSugenoEngines) {
  std::mt19937 random(2026);
  int compared = 0;
  for (int n = 0; n < 150; ++n) {
    const std::string text = testing::random_takagi_sugeno_engine(random);
    auto engine = read_fll(text, "random.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
    compared += compare_with_general_path(*engine, text, 400);
  }
  EXPECT_GT(compared, 30000);
}

}  // namespace
}  // namespace fuzzygait::fuzzy
