// Axis ranges, ticks and the colour map: the arithmetic of plots, kept apart from the drawing so it is testable.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "fuzzygait/render/plot.hpp"

namespace fuzzygait::render {
namespace {

double nice_step(double span, int target_count) {
  const double raw = span / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  if (fraction <= 1.0) return magnitude;
  if (fraction <= 2.0) return 2.0 * magnitude;
  if (fraction <= 5.0) return 5.0 * magnitude;
  return 10.0 * magnitude;
}

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const std::vector<double>& values) {
    for (double v : values) add(v);
  }
};

Range rounded_out(Extent extent) {
  if (!(extent.lo <= extent.hi)) return {0.0, 1.0};
  if (extent.hi - extent.lo < 1e-12) {
    const double pad = std::max(1.0, std::abs(extent.lo) * 0.1);
    return {extent.lo - pad, extent.hi + pad};
  }
  const double step = nice_step(extent.hi - extent.lo, 6);
  return {std::floor(extent.lo / step + 1e-9) * step, std::ceil(extent.hi / step - 1e-9) * step};
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = nice_step(hi - lo, target_count);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    const double tick = first + i * step;
    if (tick > hi + step * 1e-9 || i > 1000) break;
    ticks.push_back(std::abs(tick) < step * 1e-9 ? 0.0 : tick);
  }
  return ticks;
}

Range panel_x_range(const Panel& panel) {
  if (panel.x_range) return *panel.x_range;
  if (panel.heatmap) return panel.heatmap->x;
  Extent extent;
  for (const auto& series : panel.series) extent.add(series.x);
  for (const auto& band : panel.bands) extent.add(band.x);
  if (!(extent.lo <= extent.hi)) return {0.0, 1.0};
  if (extent.hi - extent.lo < 1e-12) return rounded_out(extent);
  return {extent.lo, extent.hi};  // x is usually a domain (0..100 %, a variable's range): keep it exact
}

Range panel_y_range(const Panel& panel) {
  if (panel.y_range) return *panel.y_range;
  if (panel.heatmap) return panel.heatmap->y;
  Extent extent;
  for (const auto& series : panel.series) extent.add(series.y);
  for (const auto& band : panel.bands) {
    extent.add(band.lower);
    extent.add(band.upper);
  }
  return rounded_out(extent);
}

Rgb colormap(double t) {
  // Five stops sampled from viridis; linear in between.
  static constexpr std::array<Rgb, 5> kStops{{{0.267, 0.005, 0.329},
                                              {0.230, 0.322, 0.546},
                                              {0.128, 0.567, 0.551},
                                              {0.369, 0.789, 0.383},
                                              {0.993, 0.906, 0.144}}};
  const double clamped = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double position = clamped * (kStops.size() - 1);
  const auto index = std::min<std::size_t>(static_cast<std::size_t>(position), kStops.size() - 2);
  const double f = position - static_cast<double>(index);
  const Rgb a = kStops[index];
  const Rgb b = kStops[index + 1];
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

int Figure::width_px() const { return std::max(1, columns) * panel_width_px; }

int Figure::height_px() const {
  const int cols = std::max(1, columns);
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  const int title_px = title.empty() ? 0 : 44;
  return title_px + std::max(1, rows) * panel_height_px;
}

}  // namespace fuzzygait::render
