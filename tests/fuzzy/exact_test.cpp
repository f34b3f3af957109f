// Closed forms: the additive Mamdani centroid sum w_i A_i c_i / sum w_i A_i with exact areas and centroids.
#include <numbers>

#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy {
namespace {

// A first walk-style controller: one metric in, an angular velocity out (deg/s).
constexpr std::string_view kAdditive =
    "Engine: hip_swing\n"
    "InputVariable: alpha\n  range: -1 1\n"
    "  term: start Trapezoid -1.5 -1 -0.6 -0.2\n  term: center Triangle -0.6 0 0.6\n"
    "  term: end Gaussian 1 0.35\n  term: over Bell 1.2 0.2 2\n"
    "OutputVariable: velocity\n  range: -40 400\n  aggregation: UnboundedSum\n  defuzzifier: Centroid 100\n"
    "  term: stay Triangle -40 0 40\n  term: slow Trapezoid 20 60 100 160\n  term: fast Gaussian 260 50\n"
    "  term: burst Rectangle 300 420 0.5\n"
    "RuleBlock: timing\n  conjunction: AlgebraicProduct\n  implication: AlgebraicProduct\n"
    "  rule: if alpha is start then velocity is slow\n"
    "  rule: if alpha is center then velocity is fast\n"
    "  rule: if alpha is very end then velocity is stay\n"
    "  rule: if alpha is over then velocity is burst with 0.5\n";

Engine additive_engine(int resolution) {
  auto engine = read_fll(kAdditive, "hip_swing.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  engine->outputs[0].defuzzifier.resolution = resolution;
  return *engine;
}

// The closed form written out by hand for these four terms over [-40, 400].
double hand_computed(double alpha) {
  const double w_slow = shapes::trapezoid(alpha, -1.5, -1, -0.6, -0.2);
  const double w_fast = shapes::triangle(alpha, -0.6, 0, 0.6);
  const double e = std::exp(-(alpha - 1) * (alpha - 1) / (2 * 0.35 * 0.35));
  const double w_stay = e * e;
  const double w_burst = 1.0 / (1 + std::pow(std::abs((alpha - 1.2) / 0.2), 4));
  // stay: triangle clipped at -40 (its left foot): full area 40, centroid 0.
  const double a_stay = 40.0, c_stay = 0.0;
  // slow: trapezoid 20 60 100 160: area (140 + 40) / 2 = 90, centroid by parts.
  const double a_slow = 90.0;
  const double c_slow = (20.0 * (20 + 2 * 60) / 3.0 + 40.0 * 80.0 + 30.0 * (100 + 100 + 160) / 3.0) / 90.0;
  // fast: Gaussian(260, 50) truncated to [-40, 400].
  const double s = 50.0, m = 260.0, lo = -40.0, hi = 400.0;
  const double a_fast = s * std::sqrt(std::numbers::pi / 2) *
                        (std::erf((hi - m) / (s * std::sqrt(2.0))) - std::erf((lo - m) / (s * std::sqrt(2.0))));
  const double moment_fast = m * a_fast + s * s * (std::exp(-(lo - m) * (lo - m) / (2 * s * s)) -
                                                   std::exp(-(hi - m) * (hi - m) / (2 * s * s)));
  // burst: rectangle 300..420 of height 0.5, cut at 400.
  const double a_burst = 0.5 * 100.0, c_burst = 350.0;
  double num = 0, den = 0;
  const auto add = [&](double w, double area, double centroid) {
    if (!ops::is_gt(w, 0.0)) return;  // fuzzylite's firing threshold
    num += w * area * centroid;
    den += w * area;
  };
  add(w_slow, a_slow, c_slow);
  add(w_fast, a_fast, moment_fast / a_fast);
  add(w_stay, a_stay, c_stay);
  add(w_burst * 0.5, a_burst, c_burst);
  return num / den;
}

TEST(ExactAdditive, MatchesTheClosedFormByHand) {
  auto controller = Controller::build(additive_engine(100), BuildOptions{true});
  ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
  EXPECT_TRUE(controller->exact());
  auto ws = controller->make_workspace();
  for (double alpha = -1.0; alpha <= 1.0; alpha += 0.01) {
    double velocity = kNaN;
    controller->evaluate(std::span<const double>(&alpha, 1), std::span<double>(&velocity, 1), ws);
    EXPECT_NEAR(velocity, hand_computed(alpha), 1e-9 * std::abs(hand_computed(alpha)) + 1e-9) << alpha;
  }
}

TEST(ExactAdditive, IsTheLimitOfSamplingAsTheResolutionGrows) {
  auto exact = Controller::build(additive_engine(100), BuildOptions{true});
  auto coarse = Controller::build(additive_engine(100));
  auto fine = Controller::build(additive_engine(200000));
  ASSERT_TRUE(exact.ok() && coarse.ok() && fine.ok());
  EXPECT_EQ(coarse->output_method(0), OutputMethod::SampledAdditive);
  auto ws_exact = exact->make_workspace(), ws_coarse = coarse->make_workspace(), ws_fine = fine->make_workspace();
  double worst_coarse = 0, worst_fine = 0;
  for (double alpha = -1.0; alpha <= 1.0; alpha += 0.037) {
    double e = kNaN, c = kNaN, f = kNaN;
    exact->evaluate(std::span<const double>(&alpha, 1), std::span<double>(&e, 1), ws_exact);
    coarse->evaluate(std::span<const double>(&alpha, 1), std::span<double>(&c, 1), ws_coarse);
    fine->evaluate(std::span<const double>(&alpha, 1), std::span<double>(&f, 1), ws_fine);
    worst_coarse = std::max(worst_coarse, std::abs(c - e));
    worst_fine = std::max(worst_fine, std::abs(f - e));
  }
  EXPECT_GT(worst_coarse, 1e-3) << "resolution 100 is visibly sampled";
  // The midpoint rule converges as 1/N^2 on smooth terms and 1/N across the rectangle's jumps.
  EXPECT_LT(worst_fine, worst_coarse / 500) << worst_coarse;
  EXPECT_LT(worst_fine, 1e-3);
}

TEST(ExactAdditive, SampledAdditiveMatchesFuzzylite) {
  if (!testing::fuzzylite_available()) GTEST_SKIP() << "the fuzzylite binary is not installed";
  const Engine engine = additive_engine(100);
  auto controller = Controller::build(engine);
  ASSERT_TRUE(controller.ok());
  const auto grid = grid_dataset(engine, 501);
  auto ours = evaluate_dataset(engine, *controller, grid, "grid");
  ASSERT_TRUE(ours.ok());
  testing::expect_same_dataset(testing::fuzzylite_outputs(write_fll(engine), grid, "additive"), *ours, 1e-9,
                               "additive");
}

TEST(ExactAdditive, NotOfferedWhereNoClosedFormExists) {
  auto engine = additive_engine(100);
  engine.outputs[0].aggregation = SNorm::Maximum;
  auto controller = Controller::build(engine, BuildOptions{true});
  ASSERT_TRUE(controller.ok());
  EXPECT_EQ(controller->output_method(0), OutputMethod::Sampled);
  EXPECT_FALSE(controller->exact());
}

}  // namespace
}  // namespace fuzzygait::fuzzy
