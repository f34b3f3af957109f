// The gradients of the learnable term shapes against central finite differences, and their values
// against the fuzzy layer's.
#include <gtest/gtest.h>

#include <vector>

#include "fuzzygait/learn/membership.hpp"

namespace fuzzygait::learn {
namespace {

struct Case {
  TermType type;
  std::vector<double> parameters;
  double height;
};

void expect_gradient_matches_differences(const Case& c, double x) {
  const std::size_t n = learnable_parameter_count(c.type);
  std::vector<double> gradient(n);
  const double mu = membership(c.type, c.parameters.data(), n, c.height, x, gradient.data());
  EXPECT_NEAR(mu, fuzzy::shape_membership(c.type, c.parameters, c.height, x), 1e-14) << "x = " << x;
  for (std::size_t i = 0; i < n; ++i) {
    auto p = c.parameters;
    const double h = 1e-6 * std::max(1.0, std::abs(p[i]));
    p[i] += h;
    const double up = membership(c.type, p.data(), n, c.height, x, nullptr);
    p[i] -= 2 * h;
    const double down = membership(c.type, p.data(), n, c.height, x, nullptr);
    EXPECT_NEAR(gradient[i], (up - down) / (2 * h), 1e-6) << fuzzy::to_string(c.type) << " parameter " << i << " at x = " << x;
  }
}

TEST(Membership, GradientsMatchFiniteDifferences) {
  const std::vector<Case> cases = {
      {TermType::Bell, {0.3, 0.7, 2.0}, 1.0},
      {TermType::Bell, {-1.0, 2.5, 0.8}, 0.6},
      {TermType::Gaussian, {0.2, 0.4}, 1.0},
      {TermType::Gaussian, {1.0, 1.5}, 0.5},
      {TermType::Triangle, {-1.0, 0.25, 1.5}, 1.0},
      {TermType::Trapezoid, {-1.0, -0.2, 0.6, 1.7}, 0.9},
  };
  // Points off the vertices, where the piecewise linear shapes are differentiable.
  for (const auto& c : cases)
    for (double x : {-1.9, -0.73, -0.11, 0.05, 0.41, 0.97, 1.33, 2.6}) expect_gradient_matches_differences(c, x);
}

TEST(Membership, BellAtItsCentreHasZeroGradientAndFullMembership) {
  const double p[] = {0.5, 1.0, 2.0};
  double g[3] = {9, 9, 9};
  EXPECT_EQ(membership(TermType::Bell, p, 3, 1.0, 0.5, g), 1.0);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[1], 0.0);
  EXPECT_EQ(g[2], 0.0);
}

TEST(Membership, FlatPartsOfPiecewiseLinearShapesHaveZeroGradient) {
  const double trapezoid[] = {0.0, 1.0, 2.0, 3.0};
  double g[4];
  EXPECT_EQ(membership(TermType::Trapezoid, trapezoid, 4, 1.0, 1.5, g), 1.0);
  for (double v : g) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(membership(TermType::Trapezoid, trapezoid, 4, 1.0, 3.5, g), 0.0);
  for (double v : g) EXPECT_EQ(v, 0.0);
}

TEST(Membership, FixedTermsKeepTheFuzzyLayersValueAndHaveNoGradient) {
  const double ramp[] = {0.55, 1.0};
  double g[2] = {9, 9};
  EXPECT_DOUBLE_EQ(membership(TermType::Ramp, ramp, 2, 1.0, 0.8, g), fuzzy::shape_membership(TermType::Ramp, ramp, 1.0, 0.8));
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[1], 0.0);
  EXPECT_TRUE(is_fixed_shape(TermType::Ramp));
  EXPECT_FALSE(is_fixed_shape(TermType::Linear));
}

TEST(Membership, LearnableTypes) {
  EXPECT_TRUE(is_learnable(TermType::Bell));
  EXPECT_TRUE(is_learnable(TermType::Trapezoid));
  EXPECT_FALSE(is_learnable(TermType::Function));
  EXPECT_FALSE(is_learnable(TermType::Discrete));
  EXPECT_EQ(learnable_parameter_count(TermType::Gaussian), 2u);
}

}  // namespace
}  // namespace fuzzygait::learn
