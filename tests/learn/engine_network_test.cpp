// Engine <-> network: the controllers the network can model, evaluated like fuzzylite evaluates them;
// the ones it cannot, refused with the reason; trained parameters written back at full precision.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fld.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/engine_network.hpp"
#include "fuzzygait/learn/training.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::learn {
namespace {

const std::filesystem::path kExamples = "/usr/share/doc/fuzzylite/examples";

fuzzy::Engine load(const std::filesystem::path& path) {
  auto engine = fuzzy::read_fll_file(path);
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  return engine.value();
}

std::string problems_of(const std::string& fll) {
  auto engine = fuzzy::read_fll(fll, "c.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  const auto d = network_from_engine(engine.value(), "c.fll");
  EXPECT_FALSE(d.ok());
  return to_string(d.errors());
}

// fuzzylite's own datasets for its Takagi-Sugeno examples that the network can model: the network
// reproduces them (the shipped FLD rounds to 9 decimals).
TEST(EngineNetwork, ReproducesFuzzylitesTakagiSugenoDatasets) {
  // ObstacleAvoidance has Ramp input terms: fixed terms of the network.
  for (const char* name : {"takagi-sugeno/SimpleDimmer", "takagi-sugeno/octave/cubic_approximator",
                           "takagi-sugeno/ObstacleAvoidance"}) {
    const auto engine = load(kExamples / (std::string(name) + ".fll"));
    const auto d = network_from_engine(engine, name);
    ASSERT_TRUE(d.ok()) << to_string(d.errors());
    const auto network = Network::build(d.value()).value();
    const auto fld = kExamples / (std::string(name) + ".fld");
    const auto table = fuzzy::read_fld(testing::read_text(fld), fld.string());
    ASSERT_TRUE(table.ok()) << to_string(table.errors());
    auto ws = network.make_workspace();
    std::size_t compared = 0;
    for (const auto& row : table->rows) {
      const double y = network.evaluate(std::span<const double>(row).first(1), ws);
      if (std::isnan(row[1])) {  // no rule fires: fuzzylite's default, nan, like ours
        EXPECT_TRUE(std::isnan(y));
        continue;
      }
      EXPECT_NEAR(y, row[1], 1e-8 * std::max(1.0, std::abs(row[1]))) << name << " at " << row[0];
      ++compared;
    }
    EXPECT_GT(compared, 100u);
  }
}

TEST(EngineNetwork, RefusesMinMaxMamdaniWithTheReason) {
  const auto engine = load(kExamples / "mamdani/SimpleDimmer.fll");
  const auto d = network_from_engine(engine, "SimpleDimmer.fll");
  ASSERT_FALSE(d.ok());
  const std::string text = to_string(d.errors());
  EXPECT_NE(text.find("SimpleDimmer.fll:9: output variable `Power` aggregates with Maximum: the additive Mamdani "
                      "form the network models needs UnboundedSum"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("SimpleDimmer.fll:20: the implication is Minimum: the additive Mamdani form the network models "
                      "needs AlgebraicProduct"),
            std::string::npos)
      << text;
}

TEST(EngineNetwork, RefusesSeveralOutputs) {
  const auto engine = load(kExamples / "takagi-sugeno/approximation.fll");
  const auto d = network_from_engine(engine, "approximation.fll");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(to_string(d.errors()).find("the engine has 3 output variables: the network trains exactly one"),
            std::string::npos);
}

const char* kTwoInputs = R"(Engine: e
InputVariable: a
  range: 0 1
  term: lo Bell 0 0.5 2
  term: hi Bell 1 0.5 2
InputVariable: b
  range: 0 1
  term: lo Gaussian 0 0.4
  term: hi Gaussian 1 0.4
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedAverage TakagiSugeno
  term: c1 Linear 1 2 3
  term: c2 Constant 0.5
RuleBlock: rules
  conjunction: %CONJUNCTION%
  disjunction: Maximum
  activation: General
  rule: %RULE%
  rule: if a is hi then y is c2
)";

std::string two_inputs(const std::string& conjunction, const std::string& rule) {
  std::string text = kTwoInputs;
  text.replace(text.find("%CONJUNCTION%"), 13, conjunction);
  text.replace(text.find("%RULE%"), 6, rule);
  return text;
}

TEST(EngineNetwork, RefusesRulesTheProductLayerCannotModel) {
  EXPECT_NE(problems_of(two_inputs("Minimum", "if a is lo and b is lo then y is c1"))
                .find("c.fll:15: the conjunction is Minimum: the network's rule layer is the product (AlgebraicProduct)"),
            std::string::npos);
  EXPECT_NE(problems_of(two_inputs("AlgebraicProduct", "if a is lo or b is lo then y is c1")).find("uses `or`"),
            std::string::npos);
  EXPECT_NE(problems_of(two_inputs("AlgebraicProduct", "if a is very lo and b is lo then y is c1")).find("has hedges"),
            std::string::npos);
}

TEST(EngineNetwork, TrainedParametersGoBackWithNamesAndRulesUnchanged) {
  auto engine = fuzzy::read_fll(two_inputs("AlgebraicProduct", "if a is lo and b is lo then y is c1"), "e.fll").value();
  auto network = Network::build(network_from_engine(engine, "e.fll").value()).value();
  Dataset data;
  data.input_count = 2;
  for (double a = 0; a <= 1.0; a += 0.1)
    for (double b = 0; b <= 1.0; b += 0.1) {
      const double x[] = {a, b};
      data.add_row(x, std::sin(3 * a) * b + 0.1 / (0.2 + a * b));
    }
  TrainingOptions options;
  options.epochs = 20;
  options.step_size = 0.05;
  ASSERT_TRUE(train(network, data, nullptr, options).ok());
  const std::string before = fuzzy::write_fll(engine);
  write_parameters(network, engine);
  const auto back = fuzzy::read_fll(fuzzy::write_fll(engine), "trained.fll").value();
  ASSERT_EQ(back.inputs.size(), 2u);
  EXPECT_EQ(back.inputs[0].terms[1].name, "hi");
  EXPECT_EQ(back.outputs[0].terms[0].name, "c1");
  EXPECT_EQ(back.rule_blocks[0].rules[0].text, "if a is lo and b is lo then y is c1");
  const auto trained = Network::build(network_from_engine(back, "trained.fll").value()).value();
  EXPECT_EQ(std::vector<double>(trained.parameters().begin(), trained.parameters().end()),
            std::vector<double>(network.parameters().begin(), network.parameters().end()));
  EXPECT_NE(fuzzy::write_fll(back), before);

  // The compiled controller of the written engine computes what the network computes.
  const auto controller = fuzzy::Controller::build(back, {.exact = true}).value();
  auto ws = controller.make_workspace();
  for (std::size_t r = 0; r < data.rows(); ++r) {
    double y[] = {std::nan("")};
    controller.evaluate(data.input_row(r), y, ws);
    EXPECT_NEAR(y[0], predict(trained, data)[r], 1e-12);
  }
}

const char* kAdditive = R"(Engine: additive
InputVariable: a
  range: 0 1
  term: lo Triangle -1 0 1
  term: hi Gaussian 1 0.4
OutputVariable: y
  range: 0 2
  aggregation: UnboundedSum
  defuzzifier: Centroid 2000
  default: nan
  term: small Triangle 0 0.25 0.5
  term: large Trapezoid 0.5 1 1.2 1.5 0.8
RuleBlock: rules
  conjunction: AlgebraicProduct
  implication: AlgebraicProduct
  activation: General
  rule: if a is lo then y is small
  rule: if a is hi then y is large
)";

// Additive Mamdani: the network learns the centroids of the output terms and moves the terms whole,
// inside the output range; the compiled controller's exact form and fuzzylite's sampled centroid agree.
TEST(EngineNetwork, AdditiveMamdaniLearnsCentroidsAndShiftsTheTerms) {
  auto engine = fuzzy::read_fll(kAdditive, "additive.fll").value();
  const auto d = network_from_engine(engine, "additive.fll");
  ASSERT_TRUE(d.ok()) << to_string(d.errors());
  EXPECT_NEAR(d->consequents[0].area, 0.25, 1e-15);
  EXPECT_NEAR(d->consequents[0].coefficients[0], 0.25, 1e-15);
  EXPECT_NEAR(d->consequents[0].highest, 1.75, 1e-15);   // the triangle may move 1.5 to the right
  EXPECT_NEAR(d->consequents[1].area, 0.8 * 0.5 * (0.2 + 1.0), 1e-15);
  auto network = Network::build(d.value()).value();

  Dataset data;
  data.input_count = 1;
  for (double a = 0; a <= 1.0; a += 0.05) {
    const double x[] = {a};
    data.add_row(x, 0.3 + 1.6 * a * a);  // reaches beyond what the terms can give: the bounds hold
  }
  TrainingOptions options;
  options.epochs = 30;
  options.step_size = 0.05;
  ASSERT_TRUE(train(network, data, nullptr, options).ok());
  write_parameters(network, engine);
  const auto& terms = engine.outputs[0].terms;
  EXPECT_EQ(terms[0].name, "small");
  EXPECT_NEAR(terms[0].parameters[2] - terms[0].parameters[0], 0.5, 1e-12);  // moved, not reshaped
  EXPECT_GE(terms[0].parameters[0], 0.0);
  EXPECT_LE(terms[1].parameters[3], 2.0 + 1e-12);
  EXPECT_NEAR(terms[1].height, 0.8, 0.0);

  const auto controller = fuzzy::Controller::build(engine, {.exact = true}).value();
  ASSERT_TRUE(controller.exact());
  auto ws = controller.make_workspace();
  const auto y = predict(network, data);
  for (std::size_t r = 0; r < data.rows(); ++r) {
    double out[] = {std::nan("")};
    controller.evaluate(data.input_row(r), out, ws);
    EXPECT_NEAR(out[0], y[r], 1e-12) << "a = " << data.input_row(r)[0];
  }
}

// The trained FLL evaluates in the fuzzylite 6 binary to the network's outputs.
TEST(EngineNetwork, FuzzyliteEvaluatesTheTrainedControllerToTheNetworksOutputs) {
  const auto data = three_input_example();
  const auto d = grid_partition(data.training, 2);
  const std::vector<std::string> names = {"x", "y", "z"};
  auto engine = fuzzy::read_fll(takagi_sugeno_fll(d, "three", names, "out", 0.0, 30.0), "three.fll").value();
  auto network = Network::build(network_from_engine(engine, "three.fll").value()).value();
  TrainingOptions options;
  options.epochs = 30;
  options.step_size = 1.0;
  ASSERT_TRUE(train(network, data.training, &data.checking, options).ok());
  write_parameters(network, engine);

  const auto dir = std::filesystem::temp_directory_path() / ("fuzzygait_learn_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "trained.fll") << fuzzy::write_fll(engine); }
  { std::ofstream(dir / "check.fld") << write_fld(data.checking); }
  const auto run = testing::run_command("fuzzylite -i " + (dir / "trained.fll").string() + " -of fld -d " +
                                        (dir / "check.fld").string() + " -o " + (dir / "out.fld").string() +
                                        " -decimals 9");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto table = fuzzy::read_fld(testing::read_text(dir / "out.fld"), "out.fld").value();
  std::filesystem::remove_all(dir);
  const auto y = predict(network, data.checking);
  ASSERT_EQ(table.rows.size(), y.size());
  for (std::size_t r = 0; r < y.size(); ++r) EXPECT_NEAR(table.rows[r].back(), y[r], 2e-9 * std::max(1.0, std::abs(y[r])));
}

}  // namespace
}  // namespace fuzzygait::learn
