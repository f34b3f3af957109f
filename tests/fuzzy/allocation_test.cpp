// Evaluation allocates nothing: the global operator new is replaced by a counter for this binary
// (support/allocation_counter.cpp).
#include <gtest/gtest.h>

#include "fuzzygait/fuzzy/batch.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "support/allocation_counter.hpp"

namespace fuzzygait::fuzzy {
namespace {

class NoAllocation : public ::testing::TestWithParam<const char*> {};

TEST_P(NoAllocation, DuringEvaluation) {
  const std::string path = std::string("/usr/share/doc/fuzzylite/examples/") + GetParam();
  auto engine = read_fll_file(path);
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  for (const bool exact : {false, true}) {
    auto controller = Controller::build(*engine, BuildOptions{exact});
    ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
    const Dataset grid = grid_dataset(*engine, engine->inputs.size() > 1 ? 12 : 150);
    auto ws = controller->make_workspace();
    std::vector<double> outputs(controller->output_count(), kNaN);
    const long before = fuzzygait::testing::allocation_count();
    for (const auto& row : grid.rows) controller->evaluate(row, outputs, ws);
    EXPECT_EQ(fuzzygait::testing::allocation_count() - before, 0) << path << (exact ? " (exact)" : "");
    // Many rows at once (the block path for Takagi-Sugeno engines, row by row for others).
    std::vector<double> rows, row_outputs(grid.rows.size() * controller->output_count(), kNaN);
    for (const auto& row : grid.rows) rows.insert(rows.end(), row.begin(), row.end());
    auto batch_ws = controller->make_batch_workspace();
    const long before_rows = fuzzygait::testing::allocation_count();
    controller->evaluate_rows(rows, row_outputs, batch_ws);
    controller->evaluate_rows(rows, row_outputs, batch_ws);
    EXPECT_EQ(fuzzygait::testing::allocation_count() - before_rows, 0)
        << path << (exact ? " (exact, rows)" : " (rows)");
  }
}

// The walk's controllers, on the additive fast path, many rows at once.
TEST(NoAllocationRows, WalkControllers) {
  for (const char* stem : {"hip_swing", "knee_lift"}) {
    auto engine =
        read_fll_file(std::string(FUZZYGAIT_SOURCE_DIR) + "/data/controllers/default/" + stem + ".fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
    auto controller = Controller::build(*engine, BuildOptions{true});
    ASSERT_TRUE(controller.ok() && controller->uses_batch_path()) << stem;
    const Dataset grid = grid_dataset(*engine, 12);
    std::vector<double> rows, outputs(grid.rows.size() * controller->output_count(), kNaN);
    for (const auto& row : grid.rows) rows.insert(rows.end(), row.begin(), row.end());
    auto ws = controller->make_batch_workspace();
    const long before = fuzzygait::testing::allocation_count();
    controller->evaluate_rows(rows, outputs, ws);
    EXPECT_EQ(fuzzygait::testing::allocation_count() - before, 0) << stem;
  }
}

TEST(AllocationCounter, CountsAllocations) {
  const long before = fuzzygait::testing::allocation_count();
  // Through a volatile pointer: the compiler may otherwise elide a new-expression whose result nobody reads.
  std::vector<double>* volatile p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(fuzzygait::testing::allocation_count() - before, 2)
      << "the counter must see allocations, or the tests above prove nothing";
}

// Sampled Mamdani, Takagi-Sugeno with Function terms, Linear terms, rules on outputs, Tsukamoto, Discrete.
INSTANTIATE_TEST_SUITE_P(
    ShippedEngines, NoAllocation,
    ::testing::Values("mamdani/SimpleDimmer.fll", "mamdani/octave/investment_portfolio.fll",
                      "takagi-sugeno/approximation.fll", "mamdani/SimpleDimmerChained.fll",
                      "takagi-sugeno/octave/linear_tip_calculator.fll", "tsukamoto/tsukamoto.fll",
                      "mamdani/Laundry.fll", "hybrid/tipper.fll", "mamdani/AllTerms.fll",
                      "takagi-sugeno/octave/heart_disease_risk.fll",
                      "takagi-sugeno/octave/sugeno_tip_calculator.fll",
                      "takagi-sugeno/octave/cubic_approximator.fll", "takagi-sugeno/ObstacleAvoidance.fll"));

}  // namespace
}  // namespace fuzzygait::fuzzy
