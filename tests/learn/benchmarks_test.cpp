// Jang's benchmark data from their recipes, and genfis1's starting point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fuzzygait/learn/benchmarks.hpp"

namespace fuzzygait::learn {
namespace {

TEST(Benchmarks, ThreeInputGrids) {
  const auto data = three_input_example();
  EXPECT_EQ(data.training.rows(), 216u);
  EXPECT_EQ(data.checking.rows(), 125u);
  EXPECT_EQ(data.training.input_row(0)[0], 1.0);
  EXPECT_DOUBLE_EQ(data.training.targets[0], 16.0);  // (1 + 1 + 1 + 1)^2
  EXPECT_EQ(data.checking.input_row(124)[2], 5.5);
}

TEST(Benchmarks, SincGrid) {
  const auto data = sinc_example();
  ASSERT_EQ(data.training.rows(), 121u);
  EXPECT_EQ(data.checking.rows(), 0u);
  EXPECT_EQ(data.training.targets[60], 1.0);  // the centre, sinc(0)^2
}

TEST(Benchmarks, MackeyGlassSeries) {
  const auto x = mackey_glass_series(1200);
  EXPECT_EQ(x[0], 1.2);
  // Bounded chaotic oscillation between about 0.2 and 1.4 once the transient has passed.
  const auto [low, high] = std::minmax_element(x.begin() + 100, x.end());
  EXPECT_GT(*low, 0.2);
  EXPECT_LT(*high, 1.45);
  const auto data = mackey_glass_example();
  EXPECT_EQ(data.training.rows(), 500u);
  EXPECT_EQ(data.checking.rows(), 500u);
  EXPECT_EQ(data.training.input_row(0)[3], x[118]);
  EXPECT_EQ(data.training.input_row(0)[0], x[100]);
  EXPECT_EQ(data.training.targets[0], x[124]);
  EXPECT_EQ(data.checking.targets[499], x[1123]);
}

TEST(Benchmarks, GridPartitionIsGenfis1) {
  const auto d = grid_partition(mackey_glass_example().training, 2);
  ASSERT_EQ(d.inputs.size(), 4u);
  EXPECT_EQ(d.rules.size(), 16u);
  const auto& t = d.inputs[0].terms;
  EXPECT_EQ(t[0].parameters[0], d.inputs[0].minimum);
  EXPECT_EQ(t[1].parameters[0], d.inputs[0].maximum);
  EXPECT_DOUBLE_EQ(t[0].parameters[1], (d.inputs[0].maximum - d.inputs[0].minimum) / 2.0);
  EXPECT_EQ(t[0].parameters[2], 2.0);
  // The centres of MATLAB's data (anfis_benchmarks.md): the same integrator gives the same series.
  EXPECT_NEAR(d.inputs[0].minimum, 0.425606, 5e-7);
  EXPECT_NEAR(d.inputs[0].maximum, 1.313696, 5e-7);
  EXPECT_EQ(d.rules[1].antecedent, (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(d.rules[8].antecedent, (std::vector<int>{1, 0, 0, 0}));
}

}  // namespace
}  // namespace fuzzygait::learn
