// Hybrid learning: the least-squares half against Jang's anchor, the step-size rules, the kept snapshot,
// the error goal, and Jang's examples at reduced epochs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/training.hpp"

namespace fuzzygait::learn {
namespace {

Network genfis1_network(const Dataset& data) { return Network::build(grid_partition(data, 2)).value(); }

TrainingOptions epochs_and_step(std::size_t epochs, double step_size) {
  TrainingOptions options;
  options.epochs = epochs;
  options.step_size = step_size;
  return options;
}

TEST(LeastSquares, SincAfterTheFirstSolveMatchesTheReference) {
  const auto data = sinc_example();
  auto network = Network::build(grid_partition(data.training, 4)).value();
  EXPECT_EQ(network.parameters().size(), 72u);
  // ../shared/reference/anfis_benchmarks.md: RMSE after the first least-squares solve = 0.10499.
  EXPECT_NEAR(solve_consequents(network, data.training), 0.10499, 5e-6);
}

TEST(LeastSquares, RecoversAConsequentExactlyWhenTheDataIsLinear) {
  Dataset data;
  data.input_count = 2;
  for (double a = 0; a <= 1.0; a += 0.1)
    for (double b = 0; b <= 1.0; b += 0.25) {
      const double x[] = {a, b};
      data.add_row(x, 3.0 * a - 2.0 * b + 0.5);
    }
  auto network = genfis1_network(data);
  EXPECT_LT(solve_consequents(network, data), 1e-12);
  const auto c = network.consequent_parameters();
  for (std::size_t k = 0; k < 4; ++k) {  // every rule's consequent is the plane itself
    EXPECT_NEAR(c[3 * k], 3.0, 1e-9);
    EXPECT_NEAR(c[3 * k + 1], -2.0, 1e-9);
    EXPECT_NEAR(c[3 * k + 2], 0.5, 1e-9);
  }
}

TEST(StepSizeRule, GrowsAfterFourDecreasesAndShrinksAfterTwoUpDownAlternations) {
  TrainingOptions options;
  options.step_size = 1.0;
  StepSizeRule rule(options);
  std::vector<double> e;
  for (double v : {5.0, 4.0, 3.0, 2.0}) {
    e.push_back(v);
    EXPECT_EQ(rule.update(e), 1.0);
  }
  e.push_back(1.0);  // four consecutive decreases
  EXPECT_NEAR(rule.update(e), 1.1, 1e-15);
  for (double v : {0.9, 0.8, 0.7}) {  // fewer than four decreases since the last increase
    e.push_back(v);
    EXPECT_NEAR(rule.update(e), 1.1, 1e-15);
  }
  e.push_back(0.6);
  EXPECT_NEAR(rule.update(e), 1.21, 1e-15);

  StepSizeRule oscillating(options);
  std::vector<double> o;
  for (double v : {1.0, 2.0, 1.5, 2.5}) {
    o.push_back(v);
    EXPECT_EQ(oscillating.update(o), 1.0);
  }
  o.push_back(2.0);  // up, down, up, down
  EXPECT_NEAR(oscillating.update(o), 0.9, 1e-15);
}

TEST(HybridTrainer, KeepsTheEpochWithTheLowestCheckingError) {
  const auto data = three_input_example();
  auto network = genfis1_network(data.training);
  const auto options = epochs_and_step(40, 0.1);
  const auto summary = train(network, data.training, &data.checking, options).value();
  ASSERT_EQ(summary.epochs.size(), 40u);
  double lowest = INFINITY;
  std::size_t lowest_epoch = 0;
  for (const auto& e : summary.epochs)
    if (e.checking_rmse < lowest) lowest = e.checking_rmse, lowest_epoch = e.epoch;
  EXPECT_EQ(summary.best_epoch, lowest_epoch);
  EXPECT_EQ(summary.best_checking_rmse, lowest);
  // The network holds that snapshot.
  EXPECT_NEAR(root_mean_square_error(predict(network, data.checking), data.checking.targets), lowest, 1e-12);
  EXPECT_NEAR(root_mean_square_error(predict(network, data.training), data.training.targets),
              summary.best_training_rmse, 1e-12);
  EXPECT_LT(summary.epochs.back().training_rmse, 0.2 * summary.epochs.front().training_rmse);
}

TEST(HybridTrainer, StopsAtTheErrorGoal) {
  const auto data = three_input_example();
  auto network = genfis1_network(data.training);
  auto options = epochs_and_step(500, 1.0);
  options.error_goal = 0.05;
  std::size_t reports = 0;
  const auto summary = train(network, data.training, nullptr, options, [&](const EpochReport&) { ++reports; }).value();
  EXPECT_TRUE(summary.goal_reached);
  EXPECT_LT(summary.epochs.size(), 500u);
  EXPECT_EQ(reports, summary.epochs.size());
  EXPECT_LE(summary.epochs.back().training_rmse, 0.05);
  EXPECT_GT(summary.epochs[summary.epochs.size() - 2].training_rmse, 0.05);
  EXPECT_TRUE(std::isnan(summary.best_checking_rmse));
}

TEST(HybridTrainer, KeepsTheControllerReadable) {
  const auto data = three_input_example();
  auto network = genfis1_network(data.training);
  ASSERT_TRUE(train(network, data.training, &data.checking, epochs_and_step(100, 1.0)).ok());
  for (const auto& input : network.describe().inputs) {
    const auto& low = input.terms[0].parameters;
    const auto& high = input.terms[1].parameters;
    EXPECT_LE(low[0], high[0]);
    for (const auto* p : {&low, &high}) {
      EXPECT_GE((*p)[0], input.minimum);
      EXPECT_LE((*p)[0], input.maximum);
      EXPECT_GT((*p)[1], 0.0);
      EXPECT_GT((*p)[2], 0.0);
    }
  }
}

TEST(HybridTrainer, RejectsDataOfTheWrongShape) {
  const auto data = three_input_example();
  auto network = genfis1_network(sinc_example().training);
  const auto trainer = HybridTrainer::create(network, data.training, &data.checking, {});
  ASSERT_FALSE(trainer.ok());
  EXPECT_EQ(trainer.errors().size(), 2u);
  EXPECT_NE(to_string(trainer.errors()).find("training data has 3 inputs, the controller 2"), std::string::npos);
}

// Jang's example 2 at 200 epochs, k = 0.5 (0.016 % and 0.71 % here; k = 1 is on the edge of stability,
// where the last bits of the least squares decide the path): APE at most 0.05 % on
// training and 1.1 % on checking (Jang: 0.043 % and 1.066 %).
TEST(JangExamples, ThreeInputFunction) {
  const auto data = three_input_example();
  auto network = genfis1_network(data.training);
  EXPECT_EQ(network.parameters().size(), 50u);
  ASSERT_TRUE(train(network, data.training, &data.checking, epochs_and_step(200, 0.5)).ok());
  EXPECT_LE(average_percentage_error(predict(network, data.training), data.training.targets), 0.05);
  EXPECT_LE(average_percentage_error(predict(network, data.checking), data.checking.targets), 1.1);
}

TEST(JangExamples, MackeyGlassShort) {
  const auto data = mackey_glass_example();
  auto network = genfis1_network(data.training);
  EXPECT_EQ(network.parameters().size(), 104u);
  const auto summary = train(network, data.training, &data.checking, epochs_and_step(50, 0.01)).value();
  // 50 epochs here give 0.00163 / 0.00152, about Jang's 500-epoch figures (0.0016 / 0.0015).
  EXPECT_LT(summary.best_training_rmse, 0.0018);
  EXPECT_LT(summary.best_checking_rmse, 0.0017);
}

}  // namespace
}  // namespace fuzzygait::learn
