// Training's all-rows-at-once form (src/learn: batch, bell_rows, lanes, gram, least_squares) against the
// per-sample reference path of Network and plain loops: the same numbers within rounding.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "batch.hpp"
#include "bell_rows.hpp"
#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/training.hpp"
#include "gram.hpp"
#include "least_squares.hpp"

namespace fuzzygait::learn {
namespace {

long ulps_apart(double a, double b) {
  std::int64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return static_cast<long>(x > y ? x - y : y - x);
}

TEST(Lanes, ExpAndLogWithinTwoUlpOfTheStandardLibrary) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> argument(-700.0, 700.0), decade(-300.0, 300.0);
  long worst_exp = 0, worst_log = 0;
  for (int i = 0; i < 80000; ++i) {
    using Native = lanes::Native<16>;  // the width this file compiles for (SSE2)
    Native::Doubles y, a, e, l;
    for (std::size_t k = 0; k < Native::kWidth; ++k) {
      y[k] = argument(random);
      a[k] = std::pow(10.0, decade(random));
    }
    a[0] = 1.0 + 1e-9 * static_cast<double>(i % 100);  // near 1, where log is small
    lanes::exp(e, y);
    lanes::log(l, a);
    for (std::size_t k = 0; k < Native::kWidth; ++k) {
      worst_exp = std::max(worst_exp, ulps_apart(e[k], std::exp(y[k])));
      worst_log = std::max(worst_log, ulps_apart(l[k], std::log(a[k])));
    }
  }
  EXPECT_LE(worst_exp, 2);
  EXPECT_LE(worst_log, 2);
}

TEST(BellRows, AgreesWithTheScalarMembershipAndItsGradient) {
  const double p[] = {0.4, 0.7, 1.8};
  std::vector<double> x;
  for (int i = 0; i < 21; ++i) x.push_back(-3.0 + 0.3 * i);  // 21 rows: a padded tail, x = 0.4 exactly at centre
  x[11] = 0.4;
  const std::size_t stride = padded_rows(x.size());
  x.resize(stride, 0.0);
  for (const bool lock : {false, true}) {
    std::vector<double> mu(stride, -1.0), gradient(3 * stride, -1.0);
    bell_rows({p, 0.9, lock, -1.0, 2.0}, x.data(), 21, stride, mu.data(), gradient.data());
    for (std::size_t r = 0; r < 21; ++r) {
      double g[3];
      const double value = lock ? std::clamp(x[r], -1.0, 2.0) : x[r];
      const double expected = membership(TermType::Bell, p, 3, 0.9, value, g);
      EXPECT_NEAR(mu[r], expected, 1e-14) << r;
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(gradient[k * stride + r], g[k], 1e-13 * (1 + std::fabs(g[k])));
    }
    EXPECT_EQ(mu[11], 0.9);
    for (std::size_t r = 21; r < stride; ++r) {
      EXPECT_EQ(mu[r], 0.0);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(gradient[k * stride + r], 0.0);
    }
  }
}

TEST(PairSums, EqualPlainLoops) {
  const std::size_t rows = 37, stride = padded_rows(rows);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> v(5 * stride, 0.0), w(7 * stride, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < 5; ++k) v[k * stride + r] = value(random);
    for (std::size_t s = 0; s < 7; ++s) w[s * stride + r] = value(random);
  }
  std::vector<double> out(15 * 7);
  pair_sums(v.data(), 5, w.data(), 7, stride, out.data());
  std::size_t pair = 0;
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t l = k; l < 5; ++l, ++pair)
      for (std::size_t s = 0; s < 7; ++s) {
        double expected = 0.0;
        for (std::size_t r = 0; r < rows; ++r) expected += v[k * stride + r] * v[l * stride + r] * w[s * stride + r];
        EXPECT_NEAR(out[pair * 7 + s], expected, 1e-13);
      }
  EXPECT_NEAR(lane_dot(&v[0], &w[0], stride), [&] {
    double sum = 0.0;
    for (std::size_t r = 0; r < rows; ++r) sum += v[r] * w[r];
    return sum;
  }(), 1e-13);
}

// Two inputs with every learnable shape and a fixed one, lock-range, consequents of both kinds shared by
// several rules, rule weights, a rule that ignores an input.
NetworkDescription mixed_network() {
  NetworkDescription d;
  d.inputs.push_back({-2.0, 2.0,
                      {{TermType::Bell, {-1.0, 0.9, 1.7}, 1.0},
                       {TermType::Gaussian, {0.2, 0.8}, 0.9},
                       {TermType::Triangle, {0.3, 1.2, 2.4}, 1.0},
                       {TermType::Sigmoid, {0.5, 3.0}, 1.0}},
                      true});
  d.inputs.push_back({0.0, 5.0, {{TermType::Trapezoid, {-1.0, 0.5, 1.5, 3.5}, 1.0}, {TermType::Bell, {3.5, 1.5, 2.2}, 0.8}}});
  d.consequents = {{ConsequentKind::Linear, {0.5, -1.0, 2.0}, 1.0},
                   {ConsequentKind::Constant, {3.0}, 0.7},
                   {ConsequentKind::Linear, {-0.7, 0.3, 0.1}, 1.0}};
  d.rules = {{{0, 0}, 0, 1.0}, {{1, 0}, 1, 0.8}, {{2, 1}, 2, 1.0}, {{0, 1}, 1, 1.0}, {{kAnyTerm, 1}, 0, 0.5},
             {{1, 1}, 2, 1.0}, {{3, 0}, 2, 1.0}};
  return d;
}

Dataset mixed_data(std::size_t rows) {
  Dataset data;
  data.names = {"a", "b", "y"};
  data.input_count = 2;
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = static_cast<double>(r) / static_cast<double>(rows);
    const double x[] = {-2.5 + 5.0 * t, 5.0 * std::fabs(std::sin(7.0 * t))};
    data.add_row(x, std::sin(x[0]) + 0.3 * x[1]);
  }
  return data;
}

TEST(BatchEvaluation, OutputsAndPremiseGradientEqualThePerSamplePath) {
  const auto network = Network::build(mixed_network()).value();
  const auto data = mixed_data(53);
  BatchEvaluation batch(network, data, true);
  batch.fuzzify(network);
  std::vector<double> outputs(data.rows());
  batch.evaluate(network, outputs);
  auto ws = network.make_workspace();
  std::vector<double> expected_gradient(network.parameters().size(), 0.0);
  std::vector<double> gradient(network.premise_parameter_count(), 0.0);
  for (std::size_t r = 0; r < data.rows(); ++r) {
    const double y = network.evaluate(data.input_row(r), ws);
    EXPECT_NEAR(outputs[r], y, 1e-12) << r;
    network.add_gradient(data.input_row(r), -2.0 * (data.targets[r] - outputs[r]), expected_gradient, ws);
  }
  batch.add_premise_gradient(network, data.targets, outputs, gradient);
  for (std::size_t p = 0; p < gradient.size(); ++p)
    EXPECT_NEAR(gradient[p], expected_gradient[p], 1e-9 * (1.0 + std::fabs(expected_gradient[p]))) << p;
}

TEST(BatchEvaluation, RowsWhereNoRuleFiresGiveTheDefaultAndNoGradient) {
  NetworkDescription d;
  d.inputs.push_back({0.0, 1.0, {{TermType::Triangle, {0.0, 0.5, 1.0}, 1.0}}});
  d.consequents = {{ConsequentKind::Linear, {2.0, 1.0}, 1.0}};
  d.rules = {{{0}, 0, 1.0}};
  d.default_output = std::numeric_limits<double>::quiet_NaN();
  const auto network = Network::build(d).value();
  Dataset data;
  data.input_count = 1;
  for (const double x : {0.25, 1.5, 0.5}) data.add_row(std::span<const double>(&x, 1), 1.0);
  BatchEvaluation batch(network, data, true);
  batch.fuzzify(network);
  std::vector<double> outputs(3), gradient(3, 0.0);
  batch.evaluate(network, outputs);
  EXPECT_FALSE(batch.fired(1));
  EXPECT_TRUE(std::isnan(outputs[1]));
  EXPECT_DOUBLE_EQ(outputs[0], 1.5);
  batch.add_premise_gradient(network, data.targets, outputs, gradient);
  for (const double g : gradient) EXPECT_TRUE(std::isfinite(g));
}

// The least-squares solution from the pair sums against a QR of the design matrix built row by row
// from Network::regressors. The normal equations square the design's condition number (Mackey-Glass:
// its consequents agree with the QR's to about 1e-8 only), so the solutions are compared by their fitted
// outputs, and by their coefficients where the problem is well conditioned.
void expect_same_solution(const Network& network, const Dataset& data, double coefficient_tolerance) {
  const auto columns = static_cast<Eigen::Index>(network.consequent_parameter_count());
  Eigen::MatrixXd design(static_cast<Eigen::Index>(data.rows()), columns);
  auto ws = network.make_workspace();
  std::vector<double> row(network.consequent_parameter_count());
  for (std::size_t r = 0; r < data.rows(); ++r) {
    network.regressors(data.input_row(r), row, ws);
    for (Eigen::Index c = 0; c < columns; ++c) design(static_cast<Eigen::Index>(r), c) = row[static_cast<std::size_t>(c)];
  }
  const Eigen::Map<const Eigen::VectorXd> targets(data.targets.data(), static_cast<Eigen::Index>(data.rows()));
  const Eigen::VectorXd expected = design.colPivHouseholderQr().solve(targets);
  BatchEvaluation batch(network, data, false);
  batch.fuzzify(network);
  LeastSquares solver(batch, data.targets);
  const auto solution = solver.solve(batch);
  ASSERT_EQ(solution.size(), static_cast<std::size_t>(columns));
  const Eigen::Map<const Eigen::VectorXd> theta(solution.data(), columns);
  const Eigen::VectorXd fitted = design * theta, expected_fitted = design * expected;
  for (Eigen::Index r = 0; r < fitted.size(); ++r) EXPECT_NEAR(fitted(r), expected_fitted(r), 1e-10) << r;
  for (Eigen::Index c = 0; c < columns; ++c)
    EXPECT_NEAR(theta(c), expected(c), coefficient_tolerance * (1.0 + std::fabs(expected(c)))) << c;
}

TEST(LeastSquares, PairSumsSolveEqualsAQrOfTheDesignMatrix) {
  expect_same_solution(Network::build(mixed_network()).value(), mixed_data(200), 1e-9);
  const auto data = mackey_glass_example();
  expect_same_solution(Network::build(grid_partition(data.training, 2)).value(), data.training, 1e-6);
}

TEST(LeastSquares, DegenerateProblemsFallBackToTheQr) {
  // Fewer rows than the 7 consequent parameters: the Gram matrix is singular; the QR's basic solution.
  expect_same_solution(Network::build(mixed_network()).value(), mixed_data(4), 1e-9);
}

}  // namespace
}  // namespace fuzzygait::learn
