// fuzzylite's own binary as the oracle for what the shipped examples do not cover: every T-norm, S-norm,
// hedge (in antecedents and consequents), activation method and integral defuzzifier, rules reading
// outputs, disabled parts, heights, lock-range, default and lock-previous.
#include <random>
#include <sstream>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::testing {
namespace {

const std::vector<std::string> kTNorms{"Minimum", "AlgebraicProduct", "BoundedDifference", "DrasticProduct",
                                       "EinsteinProduct", "HamacherProduct", "NilpotentMinimum"};
const std::vector<std::string> kSNorms{"Maximum", "AlgebraicSum", "BoundedSum", "DrasticSum", "EinsteinSum",
                                       "HamacherSum", "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};
const std::vector<std::string> kDefuzzifiers{"Centroid 50", "Bisector 50", "MeanOfMaximum 50",
                                             "SmallestOfMaximum 50", "LargestOfMaximum 50"};
const std::vector<std::string> kHedges{"", "not ", "very ", "somewhat ", "seldom ", "extremely ", "very not ",
                                       "not very "};
const std::vector<std::string> kActivations{"General", "First 2 0.1", "Last 2 0.1", "Highest 2", "Lowest 2",
                                            "Proportional", "Threshold >= 0.3", "Threshold < 0.4", "First",
                                            "Last 1 0"};

struct Case {
  std::string conjunction, disjunction, implication, aggregation, defuzzifier, activation, h1, h2, consequent_hedge;
};

std::string case_fll(const Case& c) {
  std::ostringstream f;
  f << "Engine: oracle\n"
       "InputVariable: a\n  enabled: true\n  range: 0 1\n  lock-range: true\n"
       "  term: lo Triangle -0.5 0 0.6\n  term: mid Gaussian 0.5 0.2 0.9\n  term: hi Ramp 0.3 1\n"
       "InputVariable: b\n  enabled: true\n  range: 0 1\n  lock-range: false\n"
       "  term: lo ZShape 0 0.8\n  term: hi Bell 1 0.4 2\n  term: bin Binary 0.5 1\n"
       "OutputVariable: y\n  enabled: true\n  range: 0 1\n  lock-range: false\n"
    << "  aggregation: " << c.aggregation << "\n  defuzzifier: " << c.defuzzifier
    << "\n  default: 0.25\n  lock-previous: false\n"
       "  term: s Triangle 0 0.2 0.5\n  term: m Trapezoid 0.2 0.4 0.6 0.8 0.8\n  term: l Cosine 0.8 0.5\n"
       "  term: r Rectangle 0.6 0.9\n"
       "OutputVariable: z\n  enabled: true\n  range: -1 2\n  lock-range: true\n  aggregation: none\n"
       "  defuzzifier: WeightedSum TakagiSugeno\n  default: nan\n  lock-previous: true\n"
       "  term: c Constant 0.5\n  term: l Linear 1 -2 0.25\n  term: f Function a*b + 2*x\n"
       "RuleBlock: r\n  enabled: true\n"
    << "  conjunction: " << c.conjunction << "\n  disjunction: " << c.disjunction
    << "\n  implication: " << c.implication << "\n  activation: " << c.activation << "\n"
    << "  rule: if a is " << c.h1 << "lo and b is " << c.h2 << "lo then y is " << c.consequent_hedge
    << "s and z is c\n"
    << "  rule: if a is mid or b is hi then y is m and z is " << c.consequent_hedge << "l with 0.8\n"
    << "  rule: if (a is hi or b is lo) and b is " << c.h1 << "hi then y is l and z is f\n"
    << "  rule: if a is " << c.h2 << "hi and (b is bin or a is lo) then y is " << c.consequent_hedge << "r\n"
    << "  rule: if y is " << c.h1 << "m then z is f with 0.5\n";
  return f.str();
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (std::size_t i = 0; i < 60; ++i)
    out.push_back({kTNorms[i % 7], kSNorms[i % 9], kTNorms[(i * 3 + i / 7) % 7], kSNorms[(i * 5 + i / 9) % 9],
                   kDefuzzifiers[i % 5], kActivations[i % kActivations.size()], kHedges[i % 8],
                   kHedges[(i * 3 + 1) % 8], kHedges[(i * 5 + 2) % 8]});
  return out;
}

fuzzy::Dataset random_inputs(std::vector<std::string> names, std::size_t rows, double low, double high) {
  std::mt19937 random(20121);  // fixed: the same inputs every run
  std::uniform_real_distribution<double> uniform(low, high);
  fuzzy::Dataset data;
  data.names = std::move(names);
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> row;
    for (std::size_t c = 0; c < data.names.size(); ++c) row.push_back(std::round(uniform(random) * 1e6) / 1e6);
    data.rows.push_back(std::move(row));
  }
  return data;
}

void expect_matches_fuzzylite(const std::string& fll, const fuzzy::Dataset& inputs, const std::string& tag) {
  auto engine = fuzzy::read_fll(fll, tag);
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << fll;
  auto controller = fuzzy::Controller::build(*engine);
  ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
  auto ours = fuzzy::evaluate_dataset(*engine, *controller, inputs, tag);
  ASSERT_TRUE(ours.ok());
  expect_same_dataset(fuzzylite_outputs(fll, inputs, tag), *ours, 1e-9, tag + "\n" + fll);
}

class OracleCase : public ::testing::TestWithParam<std::size_t> {};

TEST_P(OracleCase, SameOutputsAsFuzzylite) {
  if (!fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary (Debian package fuzzylite) is not installed";
  const Case c = cases()[GetParam()];
  expect_matches_fuzzylite(case_fll(c), random_inputs({"a", "b"}, 150, -0.1, 1.1),
                           "oracle_" + std::to_string(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(NormsHedgesActivations, OracleCase, ::testing::Range<std::size_t>(0, 60));

TEST(Oracle, DisabledPartsSeveralBlocksHeightsAndTsukamoto) {
  if (!fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary is not installed";
  const std::string fll =
      "Engine: parts\n"
      "InputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0 0.8\n  term: hi Sigmoid 0.5 12\n"
      "  term: pi PiShape 0.1 0.3 0.5 0.9 0.9\n  term: sp Spike 0.4 0.5\n"
      "InputVariable: off\n  enabled: false\n  range: 0 1\n  term: any1 Ramp 0 1\n"
      "OutputVariable: ts\n  range: 0 1\n  defuzzifier: WeightedAverage Tsukamoto\n"
      "  term: up Ramp 0.1 0.9\n  term: down Sigmoid 0.5 -10\n  term: s SShape 0.2 0.8\n  term: z ZShape 0.2 0.8\n"
      "  term: cc Concave 0.3 0.6\n"
      "OutputVariable: m\n  range: -1 1\n  aggregation: AlgebraicSum\n  defuzzifier: Centroid 300\n  default: 0.5\n"
      "  lock-range: true\n"
      "  term: neg SigmoidDifference -0.8 10 20 -0.2\n  term: pos SigmoidProduct 0.2 20 -10 0.8 0.9\n"
      "  term: gp GaussianProduct -0.2 0.1 0.1 0.2\n  term: d Discrete -1 0 0 1 0.5 0.25 1 0\n"
      "OutputVariable: quiet\n  enabled: false\n  range: 0 1\n  defuzzifier: WeightedAverage\n  term: k Constant 1\n"
      "RuleBlock: first\n  conjunction: AlgebraicProduct\n  disjunction: Maximum\n  implication: Minimum\n"
      "  rule: if a is lo then ts is up and m is neg and quiet is k\n"
      "  rule: if a is hi then ts is down and m is pos\n"
      "  rule: if a is pi or off is any1 then ts is s and m is gp\n"
      "  rule: if a is sp and off is not any1 then ts is z and ts is cc and m is d\n"
      "RuleBlock: ignored\n  enabled: false\n  implication: Minimum\n  rule: if a is lo then m is pos\n"
      "RuleBlock: second\n  implication: AlgebraicProduct\n  activation: Highest 1\n"
      "  rule: if m is pos then ts is up with 0.3\n  rule: if m is somewhat neg then m is gp\n";
  expect_matches_fuzzylite(fll, random_inputs({"a", "off"}, 300, -0.2, 1.2), "parts");
}

TEST(Oracle, LockPreviousAndDefaultAcrossRows) {
  if (!fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary is not installed";
  const std::string fll =
      "Engine: memory\nInputVariable: a\n  range: 0 1\n  term: mid Triangle 0.4 0.5 0.6\n"
      "OutputVariable: kept\n  range: 0 1\n  lock-previous: true\n  defuzzifier: WeightedAverage\n"
      "  term: f Function a\n"
      "OutputVariable: fallback\n  range: 0 1\n  default: 0.125\n  aggregation: Maximum\n"
      "  defuzzifier: Centroid 100\n  term: t Triangle 0 0.5 1\n"
      "RuleBlock: r\n  implication: Minimum\n  rule: if a is mid then kept is f and fallback is t\n";
  expect_matches_fuzzylite(fll, random_inputs({"a"}, 400, 0.0, 1.0), "memory");
}

}  // namespace
}  // namespace fuzzygait::testing
