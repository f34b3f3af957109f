// The compiled controller: indices, in/out outputs, methods chosen, errors, threads, determinism.
#include <cstring>
#include <thread>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::fuzzy {
namespace {

Engine parse(std::string_view text) {
  auto engine = read_fll(text, "test.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  return engine.ok() ? *engine : Engine{};
}

constexpr std::string_view kTwoOutputs =
    "Engine: two\n"
    "InputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n"
    "InputVariable: b\n  range: 0 1\n  lock-range: true\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n"
    "OutputVariable: mam\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n"
    "  term: lo Triangle 0 0.25 0.5\n  term: hi Triangle 0.5 0.75 1\n"
    "OutputVariable: add\n  range: 0 1\n  aggregation: UnboundedSum\n  defuzzifier: Centroid 100\n"
    "  term: lo Triangle 0 0.25 0.5\n  term: hi Triangle 0.5 0.75 1\n"
    "OutputVariable: ts\n  range: 0 1\n  lock-previous: true\n  defuzzifier: WeightedAverage TakagiSugeno\n"
    "  term: lo Constant 0.1\n  term: hi Linear 0.5 0.5 0\n"
    "RuleBlock: mamdani\n  conjunction: Minimum\n  implication: Minimum\n"
    "  rule: if a is lo and b is lo then mam is lo\n  rule: if a is hi and b is hi then mam is hi\n"
    "RuleBlock: additive\n  conjunction: AlgebraicProduct\n  implication: AlgebraicProduct\n"
    "  rule: if a is lo and b is lo then add is lo\n  rule: if a is hi then add is hi\n"
    "RuleBlock: sugeno\n  conjunction: Minimum\n  rule: if a is lo and b is lo then ts is lo\n"
    "  rule: if a is hi and b is hi then ts is hi\n";

TEST(Controller, NamesToIndicesAndCounts) {
  auto controller = Controller::build(parse(kTwoOutputs));
  ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
  EXPECT_EQ(controller->input_count(), 2u);
  EXPECT_EQ(controller->output_count(), 3u);
  EXPECT_EQ(controller->input_index("b"), 1u);
  EXPECT_EQ(controller->output_index("ts"), 2u);
  EXPECT_FALSE(controller->input_index("ts"));
  EXPECT_EQ(controller->output_method(0), OutputMethod::Sampled);
  EXPECT_EQ(controller->output_method(1), OutputMethod::SampledAdditive);
  EXPECT_EQ(controller->output_method(2), OutputMethod::Weighted);
  EXPECT_FALSE(controller->exact());
  EXPECT_FALSE(controller->has_exact_form(1));
  EXPECT_TRUE(controller->has_exact_form(2));

  auto exact = Controller::build(parse(kTwoOutputs), BuildOptions{true});
  ASSERT_TRUE(exact.ok());
  EXPECT_EQ(exact->output_method(1), OutputMethod::ExactAdditive);
  EXPECT_TRUE(exact->has_exact_form(1));
  EXPECT_EQ(exact->output_method(0), OutputMethod::ExactMinMax);  // piecewise linear terms: exact centroid
  EXPECT_TRUE(exact->exact());
}

TEST(Controller, OutputsAreInOutForLockPrevious) {
  auto controller = Controller::build(parse(kTwoOutputs));
  ASSERT_TRUE(controller.ok());
  auto ws = controller->make_workspace();
  std::vector<double> outputs{kNaN, kNaN, kNaN};
  const std::vector<double> both_high{1.0, 1.0};
  controller->evaluate(both_high, outputs, ws);
  EXPECT_DOUBLE_EQ(outputs[2], 1.0);  // Linear 0.5 a + 0.5 b
  EXPECT_NEAR(outputs[0], 0.75, 1e-9);
  // a high, b low: no Takagi-Sugeno rule fires, so ts keeps the previous value; mam takes its default.
  const std::vector<double> mixed{1.0, 0.0};
  controller->evaluate(mixed, outputs, ws);
  EXPECT_DOUBLE_EQ(outputs[2], 1.0);
  EXPECT_TRUE(std::isnan(outputs[0]));
  outputs[2] = kNaN;  // no previous value: the default (nan)
  controller->evaluate(mixed, outputs, ws);
  EXPECT_TRUE(std::isnan(outputs[2]));
}

TEST(Controller, LockRangeClampsInputs) {
  auto controller = Controller::build(parse(kTwoOutputs));
  ASSERT_TRUE(controller.ok());
  auto ws = controller->make_workspace();
  std::vector<double> clamped(3, kNaN), inside(3, kNaN);
  controller->evaluate(std::vector<double>{1.0, 7.0}, clamped, ws);  // b is locked to [0, 1]
  controller->evaluate(std::vector<double>{1.0, 1.0}, inside, ws);
  EXPECT_EQ(clamped, inside);
}

TEST(Controller, WrongSizesGiveNaNNotACrash) {
  auto controller = Controller::build(parse(kTwoOutputs));
  ASSERT_TRUE(controller.ok());
  auto ws = controller->make_workspace();
  std::vector<double> outputs(3, 0.0);
  controller->evaluate(std::vector<double>{1.0}, outputs, ws);
  for (double v : outputs) EXPECT_TRUE(std::isnan(v));
  Controller::Workspace foreign;
  std::fill(outputs.begin(), outputs.end(), 0.0);
  controller->evaluate(std::vector<double>{1.0, 1.0}, outputs, foreign);
  for (double v : outputs) EXPECT_TRUE(std::isnan(v));
}

TEST(Controller, RefusesInvalidDescriptionsMadeInCode) {
  Engine engine;
  InputVariable x;
  x.name = "x";
  x.minimum = 0;
  x.maximum = 1;
  x.terms.push_back({"t", TermType::Triangle, {0.0, 1.0}, 1.0, "", 0});
  engine.inputs.push_back(x);
  auto controller = Controller::build(engine);
  ASSERT_FALSE(controller.ok());
  EXPECT_NE(to_string(controller.errors()).find("expected 3 parameters, found 2"), std::string::npos)
      << to_string(controller.errors());
}

TEST(Controller, SameBitsAcrossThreadsWorkspacesAndRuns) {
  const auto engine = testing::read_engine_or_fail(testing::fuzzylite_examples() / "mamdani/octave/investment_portfolio.fll");
  auto controller = Controller::build(engine);
  ASSERT_TRUE(controller.ok());
  const auto grid = grid_dataset(engine, 40);
  const auto run_all = [&](std::vector<double>& results) {
    auto ws = controller->make_workspace();
    for (const auto& row : grid.rows) {
      double out = kNaN;
      controller->evaluate(row, std::span<double>(&out, 1), ws);
      results.push_back(out);
    }
  };
  std::vector<double> reference;
  run_all(reference);
  std::vector<std::vector<double>> per_thread(4);
  std::vector<std::thread> threads;
  for (auto& results : per_thread) threads.emplace_back([&] { run_all(results); });
  for (auto& t : threads) t.join();
  for (const auto& results : per_thread) {
    ASSERT_EQ(results.size(), reference.size());
    EXPECT_EQ(std::memcmp(results.data(), reference.data(), reference.size() * sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace fuzzygait::fuzzy
