// SpeedCurve: the closed form of a one-input additive walk controller, against the controller itself.
#include "fuzzygait/gait/speed_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/controller_set.hpp"

namespace fuzzygait::gait {
namespace {

struct Fitted {
  fuzzy::Engine engine;
  fuzzy::Controller controller;
  std::optional<SpeedCurve> curve;
};

Fitted fit_text(const std::string& text, double lo = 0.0, double hi = 1.0) {
  auto engine = fuzzy::read_fll(text, "test.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  auto controller = fuzzy::Controller::build(engine.value(), {.exact = true});
  EXPECT_TRUE(controller.ok()) << to_string(controller.errors());
  auto curve = SpeedCurve::fit(engine.value(), controller.value(), lo, hi);
  return {engine.value(), controller.value(), curve};
}

Fitted fit_file(const std::string& set, ControllerId id) {
  const auto& info = controller_info(id);
  const std::string path = std::string(FUZZYGAIT_SOURCE_DIR) + "/data/controllers/" + set + "/" + info.file + ".fll";
  auto engine = fuzzy::read_fll_file(path);
  EXPECT_TRUE(engine.ok()) << path;
  auto controller = fuzzy::Controller::build(engine.value(), {.exact = true});
  EXPECT_TRUE(controller.ok()) << path;
  return {engine.value(), controller.value(),
          SpeedCurve::fit(engine.value(), controller.value(), info.metric_min, info.metric_max)};
}

double evaluate(const Fitted& f, double m) {
  auto ws = f.controller.make_workspace();
  std::array<double, 1> in{m}, out{0.0};
  f.controller.evaluate(in, out, ws);
  return out[0];
}

// Agreement at random metrics, at every vertex and at a few ulps and tolerance widths either side of it.
void expect_agrees(const Fitted& f, double lo, double hi, const std::string& what) {
  ASSERT_TRUE(f.curve.has_value()) << what << ": no curve";
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> metric(lo, hi);
  std::vector<double> checks;
  for (int i = 0; i < 20000; ++i) checks.push_back(metric(random));
  for (const auto& term : f.engine.inputs[0].terms) {
    for (double v : term.parameters) {
      for (double offset : {0.0, 1e-12, -1e-12, 2e-6, -2e-6, 5e-7, -5e-7, 1e-3, -1e-3}) checks.push_back(v + offset);
    }
  }
  int worst_at = -1;
  double worst = 0.0;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const double m = checks[i];
    if (!(m >= lo && m <= hi)) continue;
    const double reference = evaluate(f, m);
    const double error = std::abs((*f.curve)(m) - reference) / std::max(1.0, std::abs(reference));
    if (error > worst) worst = error, worst_at = static_cast<int>(i);
  }
  EXPECT_LE(worst, SpeedCurve::kTolerance) << what << " at metric " << (worst_at >= 0 ? checks[worst_at] : 0.0);
}

TEST(SpeedCurve, EveryShippedControllerHasOneThatAgreesWithIt) {
  for (const char* set : {"default", "light", "heavy"}) {
    for (std::size_t k = 0; k < kControllerCount; ++k) {
      const auto id = static_cast<ControllerId>(k);
      const auto& info = controller_info(id);
      expect_agrees(fit_file(set, id), info.metric_min, info.metric_max, std::string(set) + "/" + info.file);
    }
  }
}

TEST(SpeedCurve, ControllerSetsSpeakThroughTheirCurves) {
  for (const char* name : {"default", "light", "heavy"}) {
    auto set = ControllerSet::load_builtin(name);
    ASSERT_TRUE(set.ok()) << name;
    auto ws = set->make_workspace();
    for (std::size_t k = 0; k < kControllerCount; ++k) {
      const auto id = static_cast<ControllerId>(k);
      EXPECT_TRUE(set->has_speed_curve(id)) << name << "/" << controller_info(id).file;
      auto controller_ws = set->controller(id).make_workspace();
      for (int i = 0; i <= 1000; ++i) {
        const auto& info = controller_info(id);
        const double m = info.metric_min + (info.metric_max - info.metric_min) * i / 1000.0;
        std::array<double, 1> in{m}, out{0.0};
        set->controller(id).evaluate(in, out, controller_ws);
        ASSERT_NEAR(set->speed(id, m, ws), out[0], SpeedCurve::kTolerance * std::max(1.0, out[0])) << m;
      }
    }
  }
}

const char* kAdditive = R"(Engine: e
InputVariable: alpha
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: low TERM
  term: mid Triangle 0.200 0.500 0.800
  term: high Trapezoid 0.600 0.700 0.900 1.100
OutputVariable: velocity
  enabled: true
  range: 0.000 2.500
  lock-range: false
  aggregation: UnboundedSum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: false
  term: slow Triangle 0.100 0.400 0.800
  term: fast Trapezoid 0.900 1.200 1.800 2.400
RuleBlock: timing
  enabled: true
  conjunction: none
  disjunction: none
  implication: AlgebraicProduct
  activation: General
  rule: if alpha is HEDGElow then velocity is fast with 0.7
  rule: if alpha is mid then velocity is slow
  rule: if alpha is high then velocity is fast
)";

std::string engine_with(const std::string& low_term, const std::string& hedge = "") {
  std::string text = kAdditive;
  text.replace(text.find("TERM"), 4, low_term);
  text.replace(text.find("HEDGE"), 5, hedge);
  return text;
}

TEST(SpeedCurve, RatioPiecesWithWeightsRampsAndRectangles) {
  for (const std::string term : {"Ramp 0.400 0.000", "Rectangle 0.000 0.300", "Triangle -0.100 0.100 0.450"}) {
    const Fitted f = fit_text(engine_with(term));
    expect_agrees(f, 0.0, 1.0, term);
    if (f.curve) {
      EXPECT_GT(f.curve->piece_count(), 8u);
    }
  }
}

TEST(SpeedCurve, NoCurveForOtherForms) {
  EXPECT_FALSE(fit_text(engine_with("Gaussian 0.200 0.100")).curve.has_value());
  EXPECT_FALSE(fit_text(engine_with("Ramp 0.400 0.000", "very ")).curve.has_value());
  EXPECT_FALSE(fit_text(engine_with("Ramp 0.400 0.000"), 1.0, 0.0).curve.has_value());
  // Sampled centroid (no exact form): fuzzylite's resolution steps are no ratio of linear functions.
  auto engine = fuzzy::read_fll(engine_with("Ramp 0.400 0.000"), "t.fll");
  ASSERT_TRUE(engine.ok());
  auto sampled = fuzzy::Controller::build(engine.value(), {.exact = false});
  ASSERT_TRUE(sampled.ok());
  EXPECT_FALSE(SpeedCurve::fit(engine.value(), sampled.value(), 0.0, 1.0).has_value());
}

}  // namespace
}  // namespace fuzzygait::gait
