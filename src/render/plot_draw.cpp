// Draws a Figure with cairo: each panel's frame, grid, ticks, labels, bands, series, heat map and legend.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "fuzzygait/render/plot.hpp"
#include "text.hpp"

namespace fuzzygait::render {
namespace {

// Where a panel's data area lies on the canvas, and the map from data to pixels.
struct PlotArea {
  double left, top, width, height;
  Range x, y;
  double px(double vx) const { return left + (vx - x.lo) / (x.hi - x.lo) * width; }
  double py(double vy) const { return top + height - (vy - y.lo) / (y.hi - y.lo) * height; }
};

std::string tick_label(double value, double step) {
  char text[32];
  const int decimals = step >= 1.0 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void draw_axes(cairo_t* cr, const PlotArea& area, const Panel& panel) {
  const auto x_ticks = nice_ticks(area.x.lo, area.x.hi, 6);
  const auto y_ticks = nice_ticks(area.y.lo, area.y.hi, 6);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
  for (double t : x_ticks) {
    cairo_move_to(cr, area.px(t), area.top);
    cairo_line_to(cr, area.px(t), area.top + area.height);
  }
  for (double t : y_ticks) {
    cairo_move_to(cr, area.left, area.py(t));
    cairo_line_to(cr, area.left + area.width, area.py(t));
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_rectangle(cr, area.left, area.top, area.width, area.height);
  cairo_stroke(cr);
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  for (double t : x_ticks) {
    cairo_move_to(cr, area.px(t), area.top + area.height);
    cairo_line_to(cr, area.px(t), area.top + area.height + 4);
    draw_text(cr, tick_label(t, x_step), {area.px(t), area.top + area.height + 7}, 11, Anchor::kTop);
  }
  for (double t : y_ticks) {
    cairo_move_to(cr, area.left - 4, area.py(t));
    cairo_line_to(cr, area.left, area.py(t));
    draw_text(cr, tick_label(t, y_step), {area.left - 7, area.py(t)}, 11, Anchor::kRight);
  }
  cairo_stroke(cr);
  draw_text(cr, panel.x_label, {area.left + area.width / 2, area.top + area.height + 24}, 12, Anchor::kTop);
  draw_text_vertical(cr, panel.y_label, {area.left - 46, area.top + area.height / 2}, 12);
  draw_text(cr, panel.title, {area.left + area.width / 2, area.top - 8}, 13, Anchor::kBottom, true);
}

void draw_band(cairo_t* cr, const PlotArea& area, const Band& band) {
  const std::size_t n = std::min({band.x.size(), band.lower.size(), band.upper.size()});
  if (n < 2) return;
  cairo_move_to(cr, area.px(band.x[0]), area.py(band.upper[0]));
  for (std::size_t i = 1; i < n; ++i) cairo_line_to(cr, area.px(band.x[i]), area.py(band.upper[i]));
  for (std::size_t i = n; i-- > 0;) cairo_line_to(cr, area.px(band.x[i]), area.py(band.lower[i]));
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, band.color.r, band.color.g, band.color.b, band.opacity);
  cairo_fill(cr);
}

void set_line_style(cairo_t* cr, const Series& series) {
  cairo_set_source_rgb(cr, series.color.r, series.color.g, series.color.b);
  cairo_set_line_width(cr, series.line_width_px);
  const double dashes[] = {6.0, 4.0};
  cairo_set_dash(cr, dashes, series.dashed ? 2 : 0, 0.0);
}

void draw_series(cairo_t* cr, const PlotArea& area, const Series& series) {
  const std::size_t n = std::min(series.x.size(), series.y.size());
  set_line_style(cr, series);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  bool pen_down = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(series.y[i]) || !std::isfinite(series.x[i])) {
      pen_down = false;
      continue;
    }
    if (pen_down) {
      cairo_line_to(cr, area.px(series.x[i]), area.py(series.y[i]));
    } else {
      cairo_move_to(cr, area.px(series.x[i]), area.py(series.y[i]));
    }
    pen_down = true;
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

Range value_range(const Heatmap& map) {
  Range range{map.values.empty() ? 0.0 : map.values[0], map.values.empty() ? 1.0 : map.values[0]};
  for (double v : map.values) {
    range.lo = std::min(range.lo, v);
    range.hi = std::max(range.hi, v);
  }
  if (range.hi - range.lo < 1e-12) range.hi = range.lo + 1.0;
  return range;
}

void draw_heatmap(cairo_t* cr, const PlotArea& area, const Heatmap& map) {
  if (map.columns <= 0 || map.rows <= 0 || map.values.size() != std::size_t(map.columns) * map.rows) return;
  const Range values = value_range(map);
  const double cell_w = area.width / map.columns;
  const double cell_h = area.height / map.rows;
  for (int row = 0; row < map.rows; ++row) {
    for (int col = 0; col < map.columns; ++col) {
      const double v = map.values[std::size_t(row) * map.columns + col];
      const Rgb c = colormap((v - values.lo) / (values.hi - values.lo));
      cairo_set_source_rgb(cr, c.r, c.g, c.b);
      // Half a pixel of overlap hides the seams between cells.
      cairo_rectangle(cr, area.left + col * cell_w, area.top + area.height - (row + 1) * cell_h, cell_w + 0.5,
                      cell_h + 0.5);
      cairo_fill(cr);
    }
  }
  // Colour bar to the right of the plot area.
  const double bar_left = area.left + area.width + 14;
  for (int i = 0; i < 64; ++i) {
    const Rgb c = colormap((i + 0.5) / 64.0);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, bar_left, area.top + area.height * (1.0 - (i + 1) / 64.0), 12, area.height / 64.0 + 0.5);
    cairo_fill(cr);
  }
  const PlotArea bar{bar_left, area.top, 12, area.height, {0, 1}, values};
  const auto ticks = nice_ticks(values.lo, values.hi, 5);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  for (double t : ticks) draw_text(cr, tick_label(t, step), {bar_left + 16, bar.py(t)}, 10, Anchor::kLeft);
  draw_text_vertical(cr, map.value_label, {bar_left + 58, area.top + area.height / 2}, 11);
}

void draw_legend(cairo_t* cr, const PlotArea& area, const Panel& panel) {
  std::vector<std::pair<std::string, const void*>> entries;
  for (const auto& band : panel.bands)
    if (!band.label.empty()) entries.emplace_back(band.label, &band);
  for (const auto& series : panel.series)
    if (!series.label.empty()) entries.emplace_back(series.label, &series);
  if (entries.empty() || !panel.legend) return;
  double text_width = 0;
  for (const auto& entry : entries) text_width = std::max(text_width, text_extent(cr, entry.first, 11));
  const double row_h = 16;
  const double box_w = text_width + 42;
  const double box_h = row_h * static_cast<double>(entries.size()) + 8;
  const double left = area.left + area.width - box_w - 6;
  const double top = area.top + 6;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, left, top, box_w, box_h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);
  double y = top + 4 + row_h / 2;
  std::size_t index = 0;
  for (const auto& band : panel.bands) {
    if (band.label.empty()) continue;
    cairo_set_source_rgba(cr, band.color.r, band.color.g, band.color.b, std::max(0.35, band.opacity));
    cairo_rectangle(cr, left + 6, y - 5, 24, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    draw_text(cr, entries[index++].first, {left + 36, y}, 11, Anchor::kLeft);
    y += row_h;
  }
  for (const auto& series : panel.series) {
    if (series.label.empty()) continue;
    set_line_style(cr, series);
    cairo_move_to(cr, left + 6, y);
    cairo_line_to(cr, left + 30, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    draw_text(cr, entries[index++].first, {left + 36, y}, 11, Anchor::kLeft);
    y += row_h;
  }
}

void draw_panel(cairo_t* cr, const Panel& panel, double left, double top, double width, double height) {
  const double right_margin = panel.heatmap ? 92 : 16;
  PlotArea area{left + 66, top + 30, width - 66 - right_margin, height - 30 - 50,
                panel_x_range(panel), panel_y_range(panel)};
  if (area.x.hi <= area.x.lo) area.x.hi = area.x.lo + 1;
  if (area.y.hi <= area.y.lo) area.y.hi = area.y.lo + 1;
  if (panel.heatmap) draw_heatmap(cr, area, *panel.heatmap);
  cairo_save(cr);
  cairo_rectangle(cr, area.left, area.top, area.width, area.height);
  cairo_clip(cr);
  if (!panel.heatmap) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  for (const auto& band : panel.bands) draw_band(cr, area, band);
  for (const auto& series : panel.series) draw_series(cr, area, series);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  draw_axes(cr, area, panel);
  draw_legend(cr, area, panel);
}

}  // namespace

void draw_figure(Canvas& canvas, const Figure& figure) {
  cairo_t* cr = canvas.context();
  canvas.clear({1, 1, 1});
  const double title_px = figure.title.empty() ? 0 : 44;
  if (!figure.title.empty()) {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, figure.title, {canvas.width() / 2.0, 14}, 16, Anchor::kTop, true);
  }
  const int columns = std::max(1, figure.columns);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const double left = static_cast<double>(static_cast<int>(i) % columns) * figure.panel_width_px;
    const double top = title_px + static_cast<double>(static_cast<int>(i) / columns) * figure.panel_height_px;
    draw_panel(cr, figure.panels[i], left, top, figure.panel_width_px, figure.panel_height_px);
  }
}

std::string save_figure(const Figure& figure, const std::filesystem::path& path) {
  const auto format = image_format_for(path);
  if (!format) return path.string() + ": expected a .png or .svg file name";
  Canvas canvas(figure.width_px(), figure.height_px(), *format);
  draw_figure(canvas, figure);
  return canvas.save(path);
}

}  // namespace fuzzygait::render
