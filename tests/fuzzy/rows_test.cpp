// Controller::evaluate_rows: the same results as evaluate() row by row (each row with its own previous
// outputs) for every shipped Takagi-Sugeno engine, the walk's controllers and random engines of both flat
// paths, on rows over and beyond the ranges,
// NaN and vertices included, in counts that are not whole blocks; other engines row by row; sizes checked;
// and dataset evaluation through it.
#include <filesystem>
#include <random>
#include <thread>

#include "fuzzy_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "sugeno_rows.hpp"  // src/fuzzy: the versions of the block loops
#include "support/random_engine.hpp"

namespace fuzzygait::fuzzy {
namespace {

bool is_takagi_sugeno(const Engine& engine) {
  for (const auto& output : engine.outputs) {
    const auto type = output.defuzzifier.type;
    if (type != DefuzzifierType::WeightedAverage && type != DefuzzifierType::WeightedSum) return false;
    for (const auto& term : output.terms)
      if (term.type != TermType::Constant && term.type != TermType::Linear && term.type != TermType::Function)
        return false;
  }
  return !engine.outputs.empty();
}

struct Rows {
  std::vector<double> inputs, previous;  // row major
};

// Random rows, and random previous outputs per row (NaN in a third of them), as characters would carry.
Rows random_rows(const Engine& engine, std::size_t rows, unsigned seed) {
  std::mt19937 random(seed);
  Rows result;
  std::vector<double> row;
  for (std::size_t r = 0; r < rows; ++r) {
    testing::random_inputs(engine, random, static_cast<int>(r), {41, 7, 13, 2, 6}, row);
    result.inputs.insert(result.inputs.end(), row.begin(), row.end());
    for (std::size_t o = 0; o < engine.outputs.size(); ++o)
      result.previous.push_back(random() % 3 == 0 ? kNaN
                                                  : std::uniform_real_distribution<double>(-2, 3)(random));
  }
  return result;
}

// evaluate_rows against evaluate on each row; returns how many finite results were compared.
int compare_rows(const Controller& controller, const Engine& engine, std::size_t rows,
                 const std::string& what) {
  const Rows data = random_rows(engine, rows, 5);
  const std::size_t ni = engine.inputs.size(), no = engine.outputs.size();
  std::vector<double> batch = data.previous, single = data.previous;
  auto batch_ws = controller.make_batch_workspace();
  controller.evaluate_rows(data.inputs, batch, batch_ws);
  auto ws = controller.make_workspace();
  for (std::size_t r = 0; r < rows; ++r)
    controller.evaluate(std::span<const double>(data.inputs).subspan(r * ni, ni),
                        std::span<double>(single).subspan(r * no, no), ws);
  int compared = 0;
  for (std::size_t k = 0; k < batch.size(); ++k) {
    if (std::isnan(single[k])) {
      EXPECT_TRUE(std::isnan(batch[k]))
          << what << " row " << k / no << " output " << k % no << ": " << batch[k];
    } else {
      EXPECT_NEAR(batch[k], single[k], 1e-12 * std::max(1.0, std::abs(single[k])))
          << what << " row " << k / no << " output " << k % no;
      compared += std::isfinite(single[k]) ? 1 : 0;
    }
  }
  return compared;
}

TEST(Rows, EveryShippedTakagiSugenoEngineAsRowByRow) {
  int engines = 0;
  for (const auto& path : testing::example_files(".fll")) {
    const Engine engine = testing::read_engine_or_fail(path);
    if (!is_takagi_sugeno(engine)) continue;
    for (const bool exact : {true, false}) {
      auto controller = Controller::build(engine, BuildOptions{exact});
      ASSERT_TRUE(controller.ok()) << path;
      EXPECT_TRUE(controller->uses_batch_path()) << path;
      for (const std::size_t rows : {std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{129}})
        compare_rows(*controller, engine, rows, path.string());
      EXPECT_GT(compare_rows(*controller, engine, 1000, path.string()), 500) << path;
    }
    ++engines;
  }
  EXPECT_GE(engines, 12);
}

TEST(Rows, RandomTakagiSugenoEnginesAsRowByRow) {
  std::mt19937 random(77);
  int compared = 0;
  for (int n = 0; n < 120; ++n) {
    const std::string text = testing::random_takagi_sugeno_engine(random);
    auto engine = read_fll(text, "random.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
    auto controller = Controller::build(*engine, BuildOptions{true});
    ASSERT_TRUE(controller.ok()) << text;
    EXPECT_TRUE(controller->uses_batch_path()) << text;
    compared += compare_rows(*controller, *engine, 200, text);
  }
  EXPECT_GT(compared, 20000);
}

// The additive fast path in blocks too: the walk's controllers (sampled and exact) and random additive
// and Takagi-Sugeno-constant engines of the fast path's form.
TEST(Rows, FastPathEnginesAsRowByRow) {
  int count = 0;
  for (const auto& path : testing::walk_controller_files()) {
    const Engine engine = testing::read_engine_or_fail(path);
    for (const bool exact : {true, false}) {
      auto controller = Controller::build(engine, BuildOptions{exact});
      ASSERT_TRUE(controller.ok()) << path;
      EXPECT_TRUE(controller->uses_batch_path()) << path;
      EXPECT_GT(compare_rows(*controller, engine, 777, path.string()), 300) << path;
    }
    ++count;
  }
  EXPECT_GE(count, 9);
  std::mt19937 random(4);
  int compared = 0;
  for (int n = 0; n < 60; ++n) {
    const std::string text = testing::random_flat_engine(random, n % 2 == 1);
    auto engine = read_fll(text, "random.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
    auto controller = Controller::build(*engine, BuildOptions{n % 4 < 2});
    ASSERT_TRUE(controller.ok()) << text;
    EXPECT_TRUE(controller->uses_batch_path()) << text;
    compared += compare_rows(*controller, *engine, 150, text);
  }
  EXPECT_GT(compared, 4000);
}

// Every compiled version of the block loops the processor can run (AVX-512, AVX2, plain x86-64: only the
// best one runs otherwise), on the shipped Takagi-Sugeno engines, the walk's controllers and random engines.
TEST(Rows, EveryInstructionSetAsRowByRow) {
  std::vector<std::filesystem::path> files;
  for (const auto& path : testing::example_files(".fll")) files.push_back(path);
  for (const auto& path : testing::walk_controller_files()) files.push_back(path);
  int versions = 0;
  for (const auto isa : {detail::RowsIsa::Avx512, detail::RowsIsa::Avx2, detail::RowsIsa::Baseline}) {
    if (!detail::has_rows_isa(isa)) continue;
    detail::force_rows_isa(isa);
    int engines = 0, compared = 0;
    for (const auto& path : files) {
      const Engine engine = testing::read_engine_or_fail(path);
      auto controller = Controller::build(engine, BuildOptions{true});
      ASSERT_TRUE(controller.ok()) << path;
      if (!controller->uses_batch_path()) continue;
      compared += compare_rows(*controller, engine, 300,
                               path.string() + " isa " + std::to_string(static_cast<int>(isa)));
      ++engines;
    }
    std::mt19937 random(12);
    for (int n = 0; n < 30; ++n) {
      const std::string text = n % 3 == 0 ? testing::random_flat_engine(random, n % 2 == 1)
                                          : testing::random_takagi_sugeno_engine(random);
      auto engine = read_fll(text, "random.fll");
      ASSERT_TRUE(engine.ok()) << text;
      auto controller = Controller::build(*engine, BuildOptions{true});
      ASSERT_TRUE(controller.ok()) << text;
      compared += compare_rows(*controller, *engine, 150, text);
    }
    EXPECT_GE(engines, 21) << static_cast<int>(isa);  // 12 shipped Takagi-Sugeno engines, 9+ walk controllers
    EXPECT_GT(compared, 5000) << static_cast<int>(isa);
    ++versions;
  }
  detail::force_rows_isa(detail::RowsIsa::Best);
  EXPECT_GE(versions, 1);
}

TEST(Rows, OtherEnginesRowByRow) {
  for (const char* name :
       {"mamdani/SimpleDimmer.fll", "hybrid/tipper.fll", "tsukamoto/tsukamoto.fll", "mamdani/Laundry.fll"}) {
    const Engine engine = testing::read_engine_or_fail(testing::fuzzylite_examples() / name);
    auto controller = Controller::build(engine);
    ASSERT_TRUE(controller.ok()) << name;
    EXPECT_FALSE(controller->uses_batch_path()) << name;
    EXPECT_GT(compare_rows(*controller, engine, 100, name), 50) << name;
  }
}

TEST(Rows, WrongSizesOrWorkspaceGiveNaN) {
  const Engine engine = testing::read_engine_or_fail(testing::fuzzylite_examples() /
                                                     "takagi-sugeno/octave/linear_tip_calculator.fll");
  auto controller = Controller::build(engine);
  ASSERT_TRUE(controller.ok());
  auto ws = controller->make_batch_workspace();
  std::vector<double> inputs(2 * 3, 5.0), outputs(3, 0.0);  // three rows of inputs, three of outputs
  controller->evaluate_rows(std::span<const double>(inputs).first(5), outputs, ws);
  for (const double y : outputs) EXPECT_TRUE(std::isnan(y));
  outputs.assign(3, 0.0);
  Controller::BatchWorkspace empty;
  controller->evaluate_rows(inputs, outputs, empty);
  for (const double y : outputs) EXPECT_TRUE(std::isnan(y));
  controller->evaluate_rows(inputs, outputs, ws);
  for (const double y : outputs) EXPECT_TRUE(std::isfinite(y));
  std::vector<double> none;
  controller->evaluate_rows(none, none, ws);  // no rows: nothing to do
}

TEST(Rows, OneWorkspacePerThread) {
  const Engine engine =
      testing::read_engine_or_fail(testing::fuzzylite_examples() / "takagi-sugeno/approximation.fll");
  auto controller = Controller::build(engine, BuildOptions{true});
  ASSERT_TRUE(controller.ok());
  const Rows data = random_rows(engine, 5000, 9);
  std::vector<double> expected = data.previous;
  auto ws = controller->make_batch_workspace();
  controller->evaluate_rows(data.inputs, expected, ws);
  std::vector<std::vector<double>> results(4, data.previous);
  std::vector<std::thread> threads;
  for (auto& result : results)
    threads.emplace_back([&controller, &data, &result] {
      auto own = controller->make_batch_workspace();
      for (int pass = 0; pass < 5; ++pass) {
        result = data.previous;
        controller->evaluate_rows(data.inputs, result, own);
      }
    });
  for (auto& thread : threads) thread.join();
  for (const auto& result : results)
    for (std::size_t k = 0; k < expected.size(); ++k)
      EXPECT_TRUE(result[k] == expected[k] || (std::isnan(result[k]) && std::isnan(expected[k]))) << k;
}

// Dataset evaluation takes the block path where no row reads the one before (no lock-previous, no formula
// reading an output) and stays row after row otherwise: both as the plain loop over evaluate().
TEST(Rows, DatasetEvaluationAsRowAfterRow) {
  for (const char* name : {"takagi-sugeno/octave/heart_disease_risk.fll", "takagi-sugeno/approximation.fll",
                           "takagi-sugeno/octave/sugeno_tip_calculator.fll"}) {
    const Engine engine = testing::read_engine_or_fail(testing::fuzzylite_examples() / name);
    auto controller = Controller::build(engine, BuildOptions{true});
    ASSERT_TRUE(controller.ok()) << name;
    const Rows data = random_rows(engine, 300, 3);
    Dataset input;
    for (const auto& variable : engine.inputs) input.names.push_back(variable.name);
    const std::size_t ni = engine.inputs.size(), no = engine.outputs.size();
    for (std::size_t r = 0; r < 300; ++r)
      input.rows.emplace_back(data.inputs.begin() + static_cast<std::ptrdiff_t>(r * ni),
                              data.inputs.begin() + static_cast<std::ptrdiff_t>((r + 1) * ni));
    auto result = evaluate_dataset(engine, *controller, input, "in.fld");
    ASSERT_TRUE(result.ok()) << name;
    auto ws = controller->make_workspace();
    std::vector<double> previous(no, kNaN), outputs(no);
    for (std::size_t r = 0; r < 300; ++r) {
      outputs = previous;
      controller->evaluate(input.rows[r], outputs, ws);
      for (std::size_t o = 0; o < no; ++o) {
        if (std::isfinite(outputs[o])) previous[o] = outputs[o];
        const double got = result->rows[r][ni + o];
        EXPECT_TRUE(got == outputs[o] || (std::isnan(got) && std::isnan(outputs[o]))) << name << " row " << r;
      }
    }
  }
  const Engine heart = testing::read_engine_or_fail(testing::fuzzylite_examples() /
                                                    "takagi-sugeno/octave/heart_disease_risk.fll");
  const Engine approximation =
      testing::read_engine_or_fail(testing::fuzzylite_examples() / "takagi-sugeno/approximation.fll");
  EXPECT_FALSE(Controller::build(heart)->reads_previous_outputs());
  EXPECT_TRUE(
      Controller::build(approximation)->reads_previous_outputs());  // lock-previous, outputs in formulas
}

}  // namespace
}  // namespace fuzzygait::fuzzy
