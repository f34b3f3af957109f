// Every shipped FLL read, written, read back and evaluated to the same outputs; fuzzylite reads what we
// write to the same outputs as the original.
#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::testing {
namespace {

class ShippedEngine : public ::testing::TestWithParam<std::filesystem::path> {};

fuzzy::Dataset evaluate_grid(const fuzzy::Engine& engine, int points) {
  auto controller = fuzzy::Controller::build(engine);
  EXPECT_TRUE(controller.ok()) << to_string(controller.errors());
  if (!controller.ok()) return {};
  auto result = fuzzy::evaluate_dataset(engine, *controller, fuzzy::grid_dataset(engine, points), "grid");
  EXPECT_TRUE(result.ok());
  return result.ok() ? *result : fuzzy::Dataset{};
}

int grid_points(const fuzzy::Engine& engine) { return engine.inputs.size() > 2 ? 7 : (engine.inputs.size() == 2 ? 23 : 301); }

TEST_P(ShippedEngine, WrittenAndReadBackGivesTheSameEngineAndOutputs) {
  const auto original = read_engine_or_fail(GetParam());
  const std::string written = fuzzy::write_fll(original);
  auto reread = fuzzy::read_fll(written, "written.fll");
  ASSERT_TRUE(reread.ok()) << to_string(reread.errors()) << written;
  EXPECT_EQ(fuzzy::write_fll(*reread), written) << "the canonical form is a fixed point";
  const int points = grid_points(original);
  expect_same_dataset(evaluate_grid(original, points), evaluate_grid(*reread, points), 0.0, GetParam().string());
}

TEST_P(ShippedEngine, FuzzyliteReadsOurFllToTheSameOutputs) {
  if (!fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary (Debian package fuzzylite) is not installed";
  const auto original = read_engine_or_fail(GetParam());
  const auto inputs = fuzzy::grid_dataset(original, grid_points(original));
  const auto tag = example_name(GetParam());
  const auto from_original = fuzzylite_outputs(read_text(GetParam()), inputs, tag + "_original");
  const auto from_ours = fuzzylite_outputs(fuzzy::write_fll(original), inputs, tag + "_ours");
  // The originals print 3 decimals; every shipped number is exact at 3 decimals, so the outputs agree.
  expect_same_dataset(from_original, from_ours, 1e-12, GetParam().string());
  // And our evaluation agrees with fuzzylite's on the same grid.
  expect_same_dataset(from_original, evaluate_grid(original, grid_points(original)), 1e-6, GetParam().string());
}

TEST(ShippedEngines, AllThirtyOneArePresent) { EXPECT_EQ(example_files(".fll").size(), 31u); }

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, ShippedEngine, ::testing::ValuesIn(example_files(".fll")),
                         [](const auto& param_info) { return example_name(param_info.param); });

TEST(FllWriter, WritesEveryDigitAndEveryKey) {
  fuzzy::Engine engine;
  engine.name = "precise";
  fuzzy::InputVariable x;
  x.name = "x";
  x.minimum = 0.1;
  x.maximum = 1.0 / 3.0;
  x.terms.push_back({"t", fuzzy::TermType::Triangle, {0.1, 0.2, 1.0 / 3.0}, 0.7, "", 0});
  engine.inputs.push_back(x);
  const std::string text = fuzzy::write_fll(engine);
  EXPECT_NE(text.find("  range: 0.1 0.3333333333333333\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  term: t Triangle 0.1 0.2 0.3333333333333333 0.7\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  lock-range: false\n"), std::string::npos) << text;
  auto back = fuzzy::read_fll(text, "precise.fll");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_EQ(back->inputs[0].maximum, 1.0 / 3.0);
  EXPECT_EQ(back->inputs[0].terms[0].height, 0.7);
}

TEST(FllWriter, RuleTextKeepsPrecedence) {
  auto engine = fuzzy::read_fll(
      "Engine: e\nInputVariable: a\n  range: 0 1\n  term: t Ramp 0 1\nOutputVariable: y\n  range: 0 1\n"
      "  defuzzifier: WeightedAverage\n  term: c Constant 1\nRuleBlock: r\n  conjunction: Minimum\n"
      "  disjunction: Maximum\n"
      "  rule: if (a is t or a is very t) and a is not t then y is c with 0.25\n"
      "  rule: if a is t or (a is t and a is t) then y is c\n",
      "precedence.fll");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  const auto& rules = engine->rule_blocks[0].rules;
  EXPECT_EQ(fuzzy::rule_text(rules[0]), "if (a is t or a is very t) and a is not t then y is c with 0.25");
  EXPECT_EQ(fuzzy::rule_text(rules[1]), "if a is t or a is t and a is t then y is c");
}

}  // namespace
}  // namespace fuzzygait::testing
