#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <filesystem>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/render/controller_plots.hpp"
#include "render/png_probe.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::render {
namespace {

// A joint controller of the paper's kind: where the limb is along its path -> how fast it moves.
constexpr const char* kEaseInOut = R"(Engine: ease_in_out
InputVariable: alpha
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: start Triangle -0.500 0.000 0.500
  term: center Triangle 0.000 0.500 1.000
  term: end Triangle 0.500 1.000 1.500
OutputVariable: velocity
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: UnboundedSum
  defuzzifier: Centroid 200
  default: 0.000
  lock-previous: false
  term: stay Triangle -0.250 0.000 0.250
  term: slow Triangle 0.000 0.300 0.600
  term: fast Triangle 0.500 0.900 1.300
RuleBlock: timing
  enabled: true
  conjunction: none
  disjunction: none
  implication: AlgebraicProduct
  activation: General
  rule: if alpha is start then velocity is slow
  rule: if alpha is center then velocity is fast
  rule: if alpha is end then velocity is stay
)";

// Two inputs (the paper's delta and alpha metrics): a surface, not a curve.
constexpr const char* kTwoInputs = R"(Engine: two_metrics
InputVariable: delta
  range: -1.000 1.000
  term: behind Ramp 0.000 -1.000
  term: ahead Ramp 0.000 1.000
InputVariable: alpha
  range: 0.000 1.000
  term: near Ramp 1.000 0.000
  term: far Ramp 0.000 1.000
OutputVariable: velocity
  range: 0.000 2.000
  aggregation: UnboundedSum
  defuzzifier: Centroid 200
  default: 0.000
  term: slow Triangle 0.000 0.250 0.500
  term: fast Triangle 1.000 1.500 2.000
RuleBlock: timing
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: AlgebraicProduct
  activation: General
  rule: if delta is behind and alpha is far then velocity is fast
  rule: if delta is ahead or alpha is near then velocity is slow
)";

struct Built {
  fuzzy::Engine engine;
  fuzzy::Controller controller;
};

Built build(const char* text) {
  auto engine = fuzzy::read_fll(text, "test.fll");
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  auto controller = fuzzy::Controller::build(*engine);
  EXPECT_TRUE(controller.ok()) << to_string(controller.errors());
  if (!engine.ok() || !controller.ok()) throw std::runtime_error("the test controller does not build");
  return {*engine, *controller};
}

TEST(VariableRange, FiniteRangeAsWrittenElseTheTermsExtent) {
  fuzzy::Variable variable;
  variable.minimum = -2;
  variable.maximum = 3;
  EXPECT_DOUBLE_EQ(variable_range(variable).lo, -2);
  variable.minimum = -INFINITY;
  variable.maximum = INFINITY;
  variable.terms.push_back({"a", fuzzy::TermType::Triangle, {-7, 0, 4}, 1.0, "", 0});
  EXPECT_DOUBLE_EQ(variable_range(variable).lo, -7);
  EXPECT_DOUBLE_EQ(variable_range(variable).hi, 4);
}

TEST(SampleTerms, MembershipOfEachTermOverTheRange) {
  const auto built = build(kEaseInOut);
  const auto curves = sample_terms(built.engine.inputs[0], 11);
  ASSERT_EQ(curves.size(), 3u);
  EXPECT_EQ(curves[1].name, "center");
  EXPECT_DOUBLE_EQ(curves[1].membership[5], 1.0);   // at 0.5
  EXPECT_DOUBLE_EQ(curves[0].membership[0], 1.0);   // start at 0
  EXPECT_NEAR(curves[2].membership[8], 0.6, 1e-12);  // end at 0.8
}

TEST(ControlCurve, EaseInOutIsSlowFastStay) {
  const auto built = build(kEaseInOut);
  const auto y = sample_control_curve(built.controller, built.engine, 0, 0, middle_inputs(built.engine), 101);
  ASSERT_EQ(y.size(), 101u);
  // Fastest in the middle of the path, slower at the start, slowest at the end: ease in and ease out.
  EXPECT_GT(y[50], y[0]);
  EXPECT_GT(y[0], y[100]);
  EXPECT_EQ(std::max_element(y.begin(), y.end()) - y.begin(), 50);
}

TEST(ControlSurface, TwoInputControllerGivesAFullGrid) {
  const auto built = build(kTwoInputs);
  const Heatmap map = sample_control_surface(built.controller, built.engine, 0, 1, 0, middle_inputs(built.engine), 20, 10);
  ASSERT_EQ(map.values.size(), 200u);
  // Row 0 is alpha near (slow everywhere); the last row (9), far: fast while delta is behind (column 0).
  EXPECT_LT(map.values[0], 0.5);
  EXPECT_GT(map.values[180], 1.0);
  EXPECT_LT(map.values[199], map.values[180]);
  const Figure figure = controller_figure(built.engine, built.controller, "two metrics");
  EXPECT_EQ(figure.panels.size(), 2u + 1u + 1u);
  EXPECT_TRUE(figure.panels.back().heatmap.has_value());
}

TEST(ControllerFigure, TakagiSugenoConsequentsGetNoMembershipPanel) {
  const auto built = build(R"(Engine: ts
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: y
  range: 0 10
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: small Constant 1
  term: big Linear 5 2
RuleBlock: r
  conjunction: none
  implication: none
  activation: General
  rule: if x is low then y is small
  rule: if x is high then y is big
)");
  const Figure figure = controller_figure(built.engine, built.controller, "ts");
  ASSERT_EQ(figure.panels.size(), 2u);  // input terms, control curve
  EXPECT_EQ(figure.panels[1].y_label, "y");
  const auto& y = figure.panels[1].series[0].y;
  EXPECT_NEAR(y.front(), 1.0, 1e-9);      // low only: the constant
  EXPECT_NEAR(y.back(), 5.0 + 2.0, 1e-9);  // high only: 5 x + 2 at x = 1
}

TEST(ControllerFigure, TermsThenControlCurve) {
  const auto built = build(kEaseInOut);
  const Figure figure = controller_figure(built.engine, built.controller, "ease");
  ASSERT_EQ(figure.panels.size(), 3u);
  EXPECT_EQ(figure.panels[0].series.size(), 3u);
  EXPECT_EQ(figure.panels[0].series[2].label, "end");
  EXPECT_EQ(figure.panels[2].x_label, "alpha");
  EXPECT_EQ(figure.panels[2].y_label, "velocity");
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_test_controller.png";
  ASSERT_EQ(save_figure(figure, path), "");
  const testing::PngImage image(testing::read_text(path));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 3 * figure.panel_width_px);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fuzzygait::render
