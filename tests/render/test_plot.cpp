#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fuzzygait/render/gait_plots.hpp"
#include "fuzzygait/render/plot.hpp"
#include "fuzzygait/render/reference_curves.hpp"
#include "render/png_probe.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::render {
namespace {

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  EXPECT_EQ(nice_ticks(0, 100, 5), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(nice_ticks(-23, 71, 6), (std::vector<double>{-20, 0, 20, 40, 60}));
  EXPECT_EQ(nice_ticks(0.0, 1.0, 4), (std::vector<double>{0, 0.5, 1}));
  const auto fifths = nice_ticks(0.0, 1.0, 5);
  ASSERT_EQ(fifths.size(), 6u);
  EXPECT_NEAR(fifths[3], 0.6, 1e-12);
}

TEST(NiceTicks, DegenerateRangesGiveNoTicks) {
  EXPECT_TRUE(nice_ticks(1, 1, 5).empty());
  EXPECT_TRUE(nice_ticks(2, 1, 5).empty());
  EXPECT_TRUE(nice_ticks(0, INFINITY, 5).empty());
}

TEST(PanelRange, YRoundedOutToTicksXKeptExact) {
  Panel panel;
  panel.series.push_back({"a", {3, 97}, {-7.5, 62.0}, {}, 1, false});
  const Range x = panel_x_range(panel);
  EXPECT_DOUBLE_EQ(x.lo, 3);
  EXPECT_DOUBLE_EQ(x.hi, 97);
  const Range y = panel_y_range(panel);
  EXPECT_LE(y.lo, -7.5);
  EXPECT_GE(y.hi, 62.0);
  EXPECT_DOUBLE_EQ(std::remainder(y.lo, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(std::remainder(y.hi, 10.0), 0.0);
}

TEST(PanelRange, BandsCountAndNanIsIgnored) {
  Panel panel;
  panel.bands.push_back({"band", {0, 1}, {-50, -40}, {10, 20}, {}, 0.2});
  panel.series.push_back({"nan", {0, 1}, {NAN, 5}, {}, 1, false});
  const Range y = panel_y_range(panel);
  EXPECT_LE(y.lo, -50);
  EXPECT_GE(y.hi, 20);
}

TEST(Colormap, RunsDarkToBright) {
  const Rgb low = colormap(0), high = colormap(1);
  EXPECT_LT(low.r + low.g + low.b, high.r + high.g + high.b);
  const Rgb clamped = colormap(7);
  EXPECT_DOUBLE_EQ(clamped.g, high.g);
}

TEST(ImageFormat, FromExtension) {
  EXPECT_EQ(image_format_for("a/b.PNG"), ImageFormat::kPng);
  EXPECT_EQ(image_format_for("b.svg"), ImageFormat::kSvg);
  EXPECT_FALSE(image_format_for("b.jpg"));
  EXPECT_FALSE(image_format_for("png"));
}

motion::JointCurves flat_curves(double value) {
  motion::JointCurves curves;
  curves.hip.fill(value);
  curves.knee.fill(value);
  curves.ankle.fill(value);
  return curves;
}

TEST(GaitCurvesFigure, ThreeJointsWithBothReferencesAndLegs) {
  GaitCurvesInput input;
  input.left = flat_curves(1.0);
  input.right = flat_curves(2.0);
  const Figure figure = gait_curves_figure(input);
  ASSERT_EQ(figure.panels.size(), 3u);
  for (const auto& panel : figure.panels) {
    ASSERT_EQ(panel.bands.size(), 1u);
    EXPECT_EQ(panel.bands[0].x.size(), kSchwartz2008FreeSpeed.size());
    ASSERT_EQ(panel.series.size(), 3u);
    EXPECT_EQ(panel.series[1].y.front(), 1.0);
    EXPECT_EQ(panel.series[2].y.back(), 2.0);
    EXPECT_FALSE(panel.x_label.empty());
    EXPECT_FALSE(panel.y_label.empty());
  }
  // The Schwartz hip band is hip flexion minus pelvic tilt (35.8 - 12.2 at 0 %), +- its sd 5.4.
  EXPECT_NEAR(figure.panels[0].bands[0].lower[0], 35.8 - 12.2 - 5.4, 1e-9);
  EXPECT_NEAR(figure.panels[1].bands[0].upper[0], 5.6 + 5.7, 1e-9);
  // Winter's knee peak (66.5 deg near 70 %) is what the reference line shows.
  const auto& winter_knee = figure.panels[1].series[0].y;
  EXPECT_NEAR(*std::max_element(winter_knee.begin(), winter_knee.end()), 66.5, 0.5);
}

TEST(GaitCurvesFigure, ALegWithoutStridesIsLeftOut) {
  GaitCurvesInput input;
  input.right = flat_curves(3.0);
  EXPECT_EQ(gait_curves_figure(input).panels[0].series.size(), 2u);
}

TEST(SaveFigure, PngHasTheFigureSizeAndInk) {
  GaitCurvesInput input;
  input.left = flat_curves(10.0);
  const Figure figure = gait_curves_figure(input);
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_test_plot.png";
  ASSERT_EQ(save_figure(figure, path), "");
  const testing::PngImage image(testing::read_text(path));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), figure.width_px());
  EXPECT_EQ(image.height(), figure.height_px());
  // Inside the first panel's data area: band, lines, grid.
  EXPECT_GT(image.distinct_colours(100, 120, 480, 380), 20u);
  std::filesystem::remove(path);
}

TEST(SaveFigure, SvgIsAnSvgDocumentWithText) {
  Figure figure;
  figure.panels.push_back({"Title", "x axis", "y axis", {}, {}, {}, {{"line", {0, 1}, {0, 1}, {}, 1, false}}, {}, true});
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_test_plot.svg";
  ASSERT_EQ(save_figure(figure, path), "");
  const std::string text = testing::read_text(path);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(SaveFigure, RejectsAnUnknownExtensionAndAnUnwritablePath) {
  Figure figure;
  EXPECT_NE(save_figure(figure, "out.jpg").find("expected a .png or .svg"), std::string::npos);
  EXPECT_NE(save_figure(figure, "/proc/nonexistent/x.png"), "");
}

TEST(Heatmap, DrawnWithAColourBar) {
  Figure figure;
  Panel panel;
  panel.heatmap = Heatmap{{0, 1}, {0, 1}, 2, 2, {0, 1, 2, 3}, "value"};
  figure.panels.push_back(panel);
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_test_heat.png";
  ASSERT_EQ(save_figure(figure, path), "");
  const testing::PngImage image(testing::read_text(path));
  ASSERT_TRUE(image.ok());
  // The lower-left cell (value 0) and the upper-right (value 3) have the two ends of the colour map.
  EXPECT_NE(image.pixel(100, 300), image.pixel(400, 60));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fuzzygait::render
