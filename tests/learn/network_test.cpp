// The network: build-time checks, evaluation, regressors, exact gradients against finite differences,
// and the constraints that keep a trained controller readable.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {
namespace {

// Two inputs with every learnable shape, consequents of both kinds shared by several rules, rule
// weights, and a rule that ignores an input.
NetworkDescription mixed_network() {
  NetworkDescription d;
  d.inputs.push_back({-2.0, 2.0,
                      {{TermType::Bell, {-1.0, 0.9, 1.7}, 1.0},
                       {TermType::Gaussian, {0.2, 0.8}, 0.9},
                       {TermType::Triangle, {0.3, 1.2, 2.4}, 1.0}}});
  d.inputs.push_back({0.0, 5.0, {{TermType::Trapezoid, {-1.0, 0.5, 1.5, 3.5}, 1.0}, {TermType::Bell, {3.5, 1.5, 2.2}, 0.8}}});
  d.consequents = {{ConsequentKind::Linear, {0.5, -1.0, 2.0}, 1.0},
                   {ConsequentKind::Constant, {3.0}, 1.0},
                   {ConsequentKind::Linear, {-0.7, 0.3, 0.1}, 1.0}};
  d.rules = {{{0, 0}, 0, 1.0}, {{1, 0}, 1, 0.8}, {{2, 1}, 2, 1.0}, {{0, 1}, 1, 1.0}, {{kAnyTerm, 1}, 0, 0.5},
             {{1, 1}, 2, 1.0}};
  return d;
}

double output(const Network& n, std::span<const double> x) {
  auto ws = n.make_workspace();
  return n.evaluate(x, ws);
}

TEST(Network, BuildsAndCountsParameters) {
  const auto n = Network::build(mixed_network());
  ASSERT_TRUE(n.ok()) << to_string(n.errors());
  EXPECT_EQ(n->input_count(), 2u);
  EXPECT_EQ(n->term_count(), 5u);
  EXPECT_EQ(n->rule_count(), 6u);
  EXPECT_EQ(n->premise_parameter_count(), 3u + 2u + 3u + 4u + 3u);
  EXPECT_EQ(n->consequent_parameter_count(), 3u + 1u + 3u);
}

TEST(Network, EvaluatesTheWeightedAverageOfItsRules) {
  // One input, two Gaussian terms, constant consequents: y = (mu1 * 1 + mu2 * 5) / (mu1 + mu2).
  NetworkDescription d;
  d.inputs.push_back({0.0, 1.0, {{TermType::Gaussian, {0.0, 0.5}, 1.0}, {TermType::Gaussian, {1.0, 0.5}, 1.0}}});
  d.consequents = {{ConsequentKind::Constant, {1.0}, 1.0}, {ConsequentKind::Constant, {5.0}, 1.0}};
  d.rules = {{{0}, 0, 1.0}, {{1}, 1, 1.0}};
  const auto n = Network::build(d).value();
  const double x[] = {0.3};
  const double mu1 = std::exp(-0.09 / 0.5), mu2 = std::exp(-0.49 / 0.5);
  EXPECT_NEAR(output(n, x), (mu1 + 5 * mu2) / (mu1 + mu2), 1e-15);
}

TEST(Network, AdditiveMamdaniWeighsRulesByTheirTermsArea) {
  NetworkDescription d;
  d.inputs.push_back({0.0, 1.0, {{TermType::Triangle, {-1.0, 0.0, 1.0}, 1.0}, {TermType::Triangle, {0.0, 1.0, 2.0}, 1.0}}});
  d.consequents = {{ConsequentKind::Constant, {0.2}, 0.5}, {ConsequentKind::Constant, {0.9}, 2.0}};
  d.rules = {{{0}, 0, 1.0}, {{1}, 1, 1.0}};
  const auto n = Network::build(d).value();
  const double x[] = {0.25};
  EXPECT_NEAR(output(n, x), (0.75 * 0.5 * 0.2 + 0.25 * 2.0 * 0.9) / (0.75 * 0.5 + 0.25 * 2.0), 1e-15);
}

TEST(Network, IgnoresRulesBelowFuzzylitesActivationThreshold) {
  NetworkDescription d;
  d.inputs.push_back({0.0, 10.0, {{TermType::Gaussian, {0.0, 1.0}, 1.0}, {TermType::Gaussian, {10.0, 1.0}, 1.0}}});
  d.consequents = {{ConsequentKind::Constant, {1.0}, 1.0}, {ConsequentKind::Constant, {1000.0}, 1.0}};
  d.rules = {{{0}, 0, 1.0}, {{1}, 1, 1.0}};
  const double x[] = {4.0};  // mu2 = exp(-18) = 1.5e-8 < 1e-6: fuzzylite does not fire rule 2
  EXPECT_EQ(output(Network::build(d).value(), x), 1.0);
  d.activation_threshold = 0.0;
  EXPECT_GT(output(Network::build(d).value(), x), 1.0);
}

TEST(Network, NoRuleFiringGivesTheDefault) {
  NetworkDescription d;
  d.inputs.push_back({0.0, 1.0, {{TermType::Triangle, {0.0, 0.5, 1.0}, 1.0}}});
  d.consequents = {{ConsequentKind::Constant, {1.0}, 1.0}};
  d.rules = {{{0}, 0, 1.0}};
  d.default_output = -7.0;
  const auto n = Network::build(d).value();
  const double x[] = {3.0};
  EXPECT_EQ(output(n, x), -7.0);
  std::vector<double> row(1, 5.0);
  auto ws = n.make_workspace();
  EXPECT_FALSE(n.regressors(x, row, ws));
  EXPECT_EQ(row[0], 0.0);
}

TEST(Network, RegressorsReproduceTheOutput) {
  const auto n = Network::build(mixed_network()).value();
  auto ws = n.make_workspace();
  std::vector<double> row(n.consequent_parameter_count());
  for (double a : {-1.7, -0.4, 0.35, 1.1, 1.9})
    for (double b : {0.2, 1.3, 2.7, 4.4}) {
      const double x[] = {a, b};
      ASSERT_TRUE(n.regressors(x, row, ws));
      double y = 0;
      for (std::size_t i = 0; i < row.size(); ++i) y += row[i] * n.consequent_parameters()[i];
      EXPECT_NEAR(y, n.evaluate(x, ws), 1e-13);
    }
}

TEST(Network, GradientMatchesFiniteDifferencesForEveryParameter) {
  auto n = Network::build(mixed_network()).value();
  auto ws = n.make_workspace();
  const std::vector<double> base(n.parameters().begin(), n.parameters().end());
  for (double a : {-1.7, -0.4, 0.35, 1.1, 1.9})
    for (double b : {0.2, 1.3, 2.7, 4.4}) {
      const double x[] = {a, b};
      std::vector<double> gradient(base.size(), 0.0);
      const double y = n.add_gradient(x, 1.0, gradient, ws);
      EXPECT_NEAR(y, n.evaluate(x, ws), 1e-14);
      for (std::size_t p = 0; p < base.size(); ++p) {
        const double h = 1e-6;
        auto moved = base;
        moved[p] = base[p] + h;
        n.set_parameters(moved);
        const double up = n.evaluate(x, ws);
        moved[p] = base[p] - h;
        n.set_parameters(moved);
        const double down = n.evaluate(x, ws);
        n.set_parameters(base);
        EXPECT_NEAR(gradient[p], (up - down) / (2 * h), 1e-6 * std::max(1.0, std::abs(gradient[p])))
            << "parameter " << p << " at (" << a << ", " << b << ")";
      }
    }
}

TEST(Network, GradientIsScaledAndAccumulated) {
  const auto n = Network::build(mixed_network()).value();
  auto ws = n.make_workspace();
  const double x[] = {0.35, 1.3};
  std::vector<double> once(n.parameters().size(), 0.0), twice(n.parameters().size(), 0.0);
  n.add_gradient(x, 1.5, once, ws);
  n.add_gradient(x, 1.0, twice, ws);
  n.add_gradient(x, 2.0, twice, ws);
  for (std::size_t p = 0; p < once.size(); ++p) EXPECT_NEAR(twice[p], 2.0 * once[p], 1e-12);
}

TEST(Network, DescribeRoundTrips) {
  const auto d = mixed_network();
  const auto n = Network::build(d).value();
  const auto back = n.describe();
  ASSERT_EQ(back.inputs.size(), d.inputs.size());
  for (std::size_t j = 0; j < d.inputs.size(); ++j)
    for (std::size_t t = 0; t < d.inputs[j].terms.size(); ++t) {
      EXPECT_EQ(back.inputs[j].terms[t].parameters, d.inputs[j].terms[t].parameters);
      EXPECT_EQ(back.inputs[j].terms[t].height, d.inputs[j].terms[t].height);
    }
  for (std::size_t k = 0; k < d.consequents.size(); ++k) EXPECT_EQ(back.consequents[k].coefficients, d.consequents[k].coefficients);
  for (std::size_t i = 0; i < d.rules.size(); ++i) {
    EXPECT_EQ(back.rules[i].antecedent, d.rules[i].antecedent);
    EXPECT_EQ(back.rules[i].consequent, d.rules[i].consequent);
    EXPECT_EQ(back.rules[i].weight, d.rules[i].weight);
  }
}

TEST(Network, ConstraintsKeepTermsOrderedInsideTheRangeWithPositiveWidths) {
  auto n = Network::build(mixed_network()).value();
  std::vector<double> p(n.parameters().begin(), n.parameters().end());
  p[0] = 1.5;    // the Bell centre jumps past the Gaussian (0.2): it is the leftmost, so the Gaussian follows
  p[1] = -0.3;   // negative Bell width
  p[2] = -1.0;   // negative slope
  p[4] = 0.0;    // zero standard deviation
  p[5] = 3.0;    // triangle vertices out of order: a > b
  p[12] = 9.0;   // second input's Bell centre beyond the range maximum 5
  n.set_parameters(p);
  const auto d = n.describe();
  const auto& x = d.inputs[0].terms;
  EXPECT_GT(x[0].parameters[1], 0.0);
  EXPECT_GT(x[0].parameters[2], 0.0);
  EXPECT_GT(x[1].parameters[1], 0.0);
  EXPECT_TRUE(std::is_sorted(x[2].parameters.begin(), x[2].parameters.end()));
  EXPECT_LE(x[0].parameters[0], x[1].parameters[0]);
  EXPECT_LE(x[1].parameters[0], term_position(TermType::Triangle, x[2].parameters.data()));
  for (const auto& input : d.inputs)
    for (const auto& t : input.terms) {
      const double position = term_position(t.type, t.parameters.data());
      EXPECT_GE(position, input.minimum);
      EXPECT_LE(position, input.maximum);
    }
  EXPECT_EQ(d.inputs[1].terms[1].parameters[0], 5.0);
}

// Free bounds (MATLAB's anfis) let a position past the range; order, widths and slopes are still kept.
TEST(Network, FreeTermBoundsLetPositionsPastTheRangeButKeepOrderAndWidths) {
  auto n = Network::build(mixed_network()).value();
  EXPECT_EQ(n.term_bounds(), TermBounds::Range);
  n.set_term_bounds(TermBounds::Free);
  std::vector<double> p(n.parameters().begin(), n.parameters().end());
  p[1] = -0.3;  // negative Bell width
  p[12] = 9.0;  // second input's Bell centre beyond the range maximum 5
  n.set_parameters(p);
  auto d = n.describe();
  EXPECT_EQ(d.inputs[1].terms[1].parameters[0], 9.0);
  EXPECT_GT(d.inputs[0].terms[0].parameters[1], 0.0);
  p[0] = 1.5;  // the Bell centre jumps past the Gaussian: the Gaussian still follows
  n.set_parameters(p);
  d = n.describe();
  EXPECT_LE(d.inputs[0].terms[0].parameters[0], d.inputs[0].terms[1].parameters[0]);
  n.set_term_bounds(TermBounds::Range);
  n.set_parameters(p);
  EXPECT_EQ(n.describe().inputs[1].terms[1].parameters[0], 5.0);
}

TEST(Network, FixedTermsStayAndLockRangeClampsTheInput) {
  NetworkDescription d;
  d.inputs.push_back({0.0, 1.0,
                      {{TermType::Ramp, {0.6, 1.0}, 1.0}, {TermType::Triangle, {0.1, 0.5, 0.9}, 1.0},
                       {TermType::Ramp, {0.4, 0.0}, 1.0}},
                      true});
  d.consequents = {{ConsequentKind::Constant, {1.0}, 1.0}, {ConsequentKind::Constant, {2.0}, 1.0},
                   {ConsequentKind::Constant, {0.5}, 1.0}};
  d.rules = {{{0}, 0, 1.0}, {{1}, 1, 1.0}, {{2}, 2, 1.0}};
  auto n = Network::build(d).value();
  auto ws = n.make_workspace();
  const double outside[] = {1.7}, edge[] = {1.0};
  EXPECT_EQ(n.evaluate(outside, ws), n.evaluate(edge, ws));
  std::vector<double> gradient(n.parameters().size(), 0.0);
  const double x[] = {0.7};
  n.add_gradient(x, 1.0, gradient, ws);
  EXPECT_EQ(gradient[0], 0.0);  // the ramps are fixed
  EXPECT_EQ(gradient[1], 0.0);
  EXPECT_NE(gradient[3], 0.0);  // the triangle learns
  auto moved = std::vector<double>(n.parameters().begin(), n.parameters().end());
  moved[2] = 4.0, moved[3] = 5.0, moved[4] = 6.0;  // the triangle far right: it stops at the range
  n.set_parameters(moved);
  const auto back = n.describe();
  EXPECT_EQ(back.inputs[0].terms[0].parameters, (std::vector<double>{0.6, 1.0}));
  EXPECT_EQ(back.inputs[0].terms[2].parameters, (std::vector<double>{0.4, 0.0}));
  EXPECT_LE(term_position(TermType::Triangle, back.inputs[0].terms[1].parameters.data()), 1.0);
}

TEST(Network, RejectsDescriptionsItCannotModelWithEveryProblem) {
  auto d = mixed_network();
  d.inputs[0].terms[0].parameters = {0.0, 1.0};           // Bell needs 3
  d.inputs[0].terms[1].type = TermType::Function;         // depends on more than the input
  d.inputs[1].terms[1].parameters = {9.0, 1.0, 2.0};      // centre outside [0, 5]
  d.consequents[0].coefficients = {1.0};                  // Linear needs 3
  d.rules[0].antecedent = {7, 0};                          // no term 8
  d.rules[1].consequent = 12;
  const auto n = Network::build(d);
  ASSERT_FALSE(n.ok());
  const std::string text = to_string(n.errors());
  EXPECT_EQ(n.errors().size(), 6u) << text;
  EXPECT_NE(text.find("Bell takes 3 parameters, found 2"), std::string::npos) << text;
  EXPECT_NE(text.find("Function terms depend on more than the input"), std::string::npos) << text;
  EXPECT_NE(text.find("outside the range"), std::string::npos) << text;
  EXPECT_NE(text.find("consequent 1 needs 3 coefficients"), std::string::npos) << text;
  EXPECT_NE(text.find("rule 1: input 1 has no term 8"), std::string::npos) << text;
  EXPECT_NE(text.find("rule 2: no consequent 13"), std::string::npos) << text;
}

}  // namespace
}  // namespace fuzzygait::learn
