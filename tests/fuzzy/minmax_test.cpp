// The exact min/max centroid (OutputMethod::ExactMinMax): offered only where the aggregated set is piecewise
// linear, and equal to fuzzylite sampling at a resolution of 10^6 and to a brute-force integral.
#include <random>
#include <sstream>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/batch.hpp"
#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::fuzzy {
namespace {

bool has_minmax_output(const Controller& controller) {
  for (std::size_t o = 0; o < controller.output_count(); ++o)
    if (controller.output_method(o) == OutputMethod::ExactMinMax) return true;
  return false;
}

TEST(ExactMinMax, ShippedEnginesAgreeWithFuzzyliteAtAMillionSamples) {
  if (!testing::fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary is not installed";
  int engines = 0;
  for (const auto& path : testing::example_files(".fll")) {
    Engine engine = testing::read_engine_or_fail(path);
    auto exact = Controller::build(engine, BuildOptions{true});
    ASSERT_TRUE(exact.ok()) << path;
    if (!has_minmax_output(*exact)) continue;
    for (auto& output : engine.outputs)
      if (output.defuzzifier.is_integral()) output.defuzzifier.resolution = 1000000;
    const int points = engine.inputs.size() == 1 ? 21 : engine.inputs.size() == 2 ? 5 : 3;
    const Dataset grid = grid_dataset(engine, points);
    auto ours = evaluate_dataset(engine, *exact, grid, "grid");
    ASSERT_TRUE(ours.ok()) << path;
    const Dataset theirs = testing::fuzzylite_outputs(write_fll(engine), grid, testing::example_name(path));
    // Outputs computed otherwise (sampled at 10^6 here as there) are compared too.
    testing::expect_same_dataset(theirs, *ours, 1e-4, path.string());
    ++engines;
  }
  EXPECT_GE(engines, 3);  // SimpleDimmer and its copies at least
}

// A random min/max output over piecewise linear terms (heights, shoulders beyond the range), fed by
// Minimum and AlgebraicProduct implications.
std::string random_engine(std::mt19937& random) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  std::ostringstream fll;
  fll.precision(17);
  fll << "Engine: minmax\nInputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n  term: mid Triangle 0 0.5 1\n"
      << "  term: hi Ramp 0 1\nInputVariable: b\n  range: 0 1\n  term: lo Trapezoid -1 0 0.3 0.7\n"
      << "  term: hi Triangle 0.2 1 1.8\nOutputVariable: z\n  range: -1 2\n  aggregation: Maximum\n"
      << "  defuzzifier: Centroid 100\n";
  const int terms = 2 + pick(4);
  for (int t = 0; t < terms; ++t) {
    const double c = uniform(-1.3, 2.3), w = uniform(0.1, 1.2);
    fll << "  term: t" << t;
    switch (pick(4)) {
      case 0: fll << " Triangle " << c - w << " " << c << " " << c + uniform(0.05, 1); break;
      case 1: fll << " Trapezoid " << c - w << " " << c - 0.2 * w << " " << c + 0.3 * w << " " << c + w; break;
      case 2: fll << " Rectangle " << c - 0.5 * w << " " << c + 0.5 * w; break;
      default: fll << " Ramp " << c << " " << (pick(2) ? c + w : c - w); break;
    }
    if (pick(3) == 0) fll << " " << uniform(0.3, 1.0);  // height
    fll << "\n";
  }
  for (const char* implication : {"Minimum", "AlgebraicProduct"}) {
    fll << "RuleBlock: " << implication << "\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: "
        << implication << "\n";
    for (int r = pick(4) + (implication[0] == 'M' ? 1 : 0); r > 0; --r) {
      const char* a_terms[] = {"lo", "mid", "hi"};
      fll << "  rule: if a is " << a_terms[pick(3)] << (pick(2) ? " and b is " : " or b is ") << (pick(2) ? "lo" : "hi")
          << " then z is t" << pick(terms);
      if (pick(3) == 0) fll << " with " << uniform(0.2, 1.0);
      fll << "\n";
    }
  }
  return fll.str();
}

TEST(ExactMinMax, EqualsABruteForceIntegralOnRandomEngines) {
  std::mt19937 random(17);
  int compared = 0;
  for (int n = 0; n < 25; ++n) {
    const std::string text = random_engine(random);
    auto engine = read_fll(text, "minmax.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors()) << text;
    auto exact = Controller::build(*engine, BuildOptions{true});
    ASSERT_TRUE(exact.ok()) << text;
    ASSERT_EQ(exact->output_method(0), OutputMethod::ExactMinMax) << text;
    EXPECT_TRUE(exact->exact());
    Engine fine = *engine;
    fine.outputs[0].defuzzifier.resolution = 300000;  // midpoint sums: within ~1e-5 of the integral
    auto brute = Controller::build(fine, BuildOptions{false});
    ASSERT_TRUE(brute.ok());
    ASSERT_EQ(brute->output_method(0), OutputMethod::Sampled);
    auto exact_ws = exact->make_workspace();
    auto brute_ws = brute->make_workspace();
    for (int row = 0; row < 24; ++row) {
      const double inputs[] = {std::uniform_real_distribution<double>(0, 1)(random),
                               std::uniform_real_distribution<double>(0, 1)(random)};
      double a = kNaN, b = kNaN;
      exact->evaluate(inputs, std::span<double>(&a, 1), exact_ws);
      brute->evaluate(inputs, std::span<double>(&b, 1), brute_ws);
      if (std::isnan(b)) {
        EXPECT_TRUE(std::isnan(a)) << text;
        continue;
      }
      EXPECT_NEAR(a, b, 1e-4) << text << "inputs " << inputs[0] << " " << inputs[1];
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(ExactMinMax, NotForCurvedTermsOrOtherNorms) {
  const std::string base =
      "Engine: e\nInputVariable: a\n  range: 0 1\n  term: lo Ramp 1 0\n  term: hi Ramp 0 1\n"
      "OutputVariable: z\n  range: 0 1\n  aggregation: AGGREGATION\n  defuzzifier: Centroid 100\n"
      "  term: lo TERM\n  term: hi Triangle 0.5 0.75 1\n"
      "RuleBlock: b\n  conjunction: Minimum\n  implication: IMPLICATION\n"
      "  rule: if a is lo then z is lo\n  rule: if a is hi then z is hi\n";
  const auto method = [&](const std::string& aggregation, const std::string& term, const std::string& implication) {
    std::string text = base;
    text.replace(text.find("AGGREGATION"), 11, aggregation);
    text.replace(text.find("TERM"), 4, term);
    text.replace(text.find("IMPLICATION"), 11, implication);
    auto engine = read_fll(text, "e.fll");
    EXPECT_TRUE(engine.ok()) << text;
    auto controller = Controller::build(*engine, BuildOptions{true});
    EXPECT_TRUE(controller.ok()) << text;
    return controller.ok() ? controller->output_method(0) : OutputMethod::Weighted;
  };
  EXPECT_EQ(method("Maximum", "Triangle 0 0.25 0.5", "Minimum"), OutputMethod::ExactMinMax);
  EXPECT_EQ(method("Maximum", "Rectangle 0 0.5", "AlgebraicProduct"), OutputMethod::ExactMinMax);
  EXPECT_EQ(method("Maximum", "Gaussian 0.25 0.1", "Minimum"), OutputMethod::Sampled);
  EXPECT_EQ(method("AlgebraicSum", "Triangle 0 0.25 0.5", "Minimum"), OutputMethod::Sampled);
  EXPECT_EQ(method("Maximum", "Triangle 0 0.25 0.5", "EinsteinProduct"), OutputMethod::Sampled);
  EXPECT_EQ(method("Maximum", "Triangle -inf 0.25 0.5", "Minimum"), OutputMethod::Sampled);
}

}  // namespace
}  // namespace fuzzygait::fuzzy
