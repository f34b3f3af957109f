#pragma once
// Plots as data: a Figure is a grid of Panels, each with reference bands, line series, an optional heat map
// (a control surface), axes with ticks and labels, and a legend. draw_figure() lays it out on a Canvas.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/render/canvas.hpp"

namespace fuzzygait::render {

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Rgb color;
  double line_width_px = 2.0;
  bool dashed = false;
};

// A filled area between two curves, e.g. a mean +- one standard deviation.
struct Band {
  std::string label;
  std::vector<double> x, lower, upper;
  Rgb color;
  double opacity = 0.25;
};

// Values on a regular grid over x and y, row-major, row 0 at y.lo, drawn with a colour bar.
struct Heatmap {
  Range x, y;
  int columns = 0;
  int rows = 0;
  std::vector<double> values;
  std::string value_label;
};

struct Panel {
  std::string title, x_label, y_label;
  std::optional<Range> x_range, y_range;  // nullopt: from the data, rounded out to ticks
  std::vector<Band> bands;
  std::vector<Series> series;
  std::optional<Heatmap> heatmap;
  bool legend = true;
};

struct Figure {
  std::string title;
  int columns = 1;
  int panel_width_px = 560;
  int panel_height_px = 380;
  std::vector<Panel> panels;

  int width_px() const;
  int height_px() const;
};

// "Nice" tick values (1, 2 or 5 times a power of ten) covering [lo, hi], about target_count of them.
std::vector<double> nice_ticks(double lo, double hi, int target_count);
// The axis ranges a panel is drawn with: the given ones, else the data's extent widened to the outer ticks.
Range panel_x_range(const Panel& panel);
Range panel_y_range(const Panel& panel);
// A perceptually ordered colour for t in [0, 1] (dark blue -> green -> yellow, after matplotlib's viridis).
Rgb colormap(double t);

void draw_figure(Canvas& canvas, const Figure& figure);
// Draws into a PNG or SVG by the path's extension; empty on success, else the reason.
std::string save_figure(const Figure& figure, const std::filesystem::path& path);

// The palette plots share, so that left, right and reference look the same everywhere.
namespace palette {
inline constexpr Rgb kLeft{0.12, 0.38, 0.75};
inline constexpr Rgb kRight{0.85, 0.33, 0.10};
inline constexpr Rgb kReferenceBand{0.45, 0.45, 0.45};
inline constexpr Rgb kReferenceLine{0.10, 0.10, 0.10};
}  // namespace palette

}  // namespace fuzzygait::render
