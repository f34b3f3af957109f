#include "walk_scene.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzygait/render/stick_figure.hpp"
#include "fuzzygait/render/plot.hpp"

namespace fuzzygait::render {
namespace {

void move_to(cairo_t* cr, const SceneView& view, Vec2 p) {
  const Vec2 q = view.to_pixels(p);
  cairo_move_to(cr, q.x, q.y);
}

void line_to(cairo_t* cr, const SceneView& view, Vec2 p) {
  const Vec2 q = view.to_pixels(p);
  cairo_line_to(cr, q.x, q.y);
}

void draw_grid(cairo_t* cr, const SceneView& view) {
  const double step = view.pixels_per_metre > 120 ? 0.1 : 0.5;
  cairo_set_line_width(cr, 1.0);
  const double bottom = view.world_bottom();
  const double top = bottom + view.height_px / view.pixels_per_metre;
  for (double x = std::floor(view.world_left() / step) * step; x <= view.world_right(); x += step) {
    const bool major = std::abs(std::remainder(x, step * 5)) < step * 0.01;
    cairo_set_source_rgb(cr, major ? 0.78 : 0.88, major ? 0.78 : 0.88, major ? 0.76 : 0.86);
    move_to(cr, view, {x, bottom});
    line_to(cr, view, {x, top});
    cairo_stroke(cr);
  }
  for (double y = std::floor(bottom / step) * step; y <= top; y += step) {
    const bool major = std::abs(std::remainder(y, step * 5)) < step * 0.01;
    cairo_set_source_rgb(cr, major ? 0.78 : 0.88, major ? 0.78 : 0.88, major ? 0.76 : 0.86);
    move_to(cr, view, {view.world_left(), y});
    line_to(cr, view, {view.world_right(), y});
    cairo_stroke(cr);
  }
}

void draw_terrain(cairo_t* cr, const SceneView& view, std::span<const Vec2> terrain) {
  if (terrain.empty()) return;
  const double bottom = view.world_bottom() - 1.0;
  // Level ground continues beyond the polyline's ends, as the terrain reader defines it.
  const Vec2 first{std::min(view.world_left() - 1.0, terrain.front().x), terrain.front().y};
  const Vec2 last{std::max(view.world_right() + 1.0, terrain.back().x), terrain.back().y};
  move_to(cr, view, {first.x, bottom});
  line_to(cr, view, first);
  for (const Vec2& v : terrain) line_to(cr, view, v);
  line_to(cr, view, last);
  line_to(cr, view, {last.x, bottom});
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 0.80, 0.72, 0.58);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.35, 0.28, 0.18);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
}

// Where each foot came down up to now: a tick at the heel strike, a record of the contacts.
void draw_footprints(cairo_t* cr, const SceneView& view, const motion::Clip& clip, std::size_t frame_index) {
  for (int side : {motion::kLeft, motion::kRight}) {
    const Rgb c = side == motion::kLeft ? palette::kLeft : palette::kRight;
    cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.55);
    for (std::size_t i = 1; i <= frame_index && i < clip.frames.size(); ++i) {
      const auto& now = clip.frames[i].legs[side];
      if (!now.contact || clip.frames[i - 1].legs[side].contact) continue;
      const Vec2 heel = view.to_pixels(now.heel);
      const Vec2 toe = view.to_pixels(now.toe);
      cairo_rectangle(cr, heel.x, heel.y + 3, toe.x - heel.x, 4);
      cairo_fill(cr);
    }
  }
}

void draw_leg(cairo_t* cr, const SceneView& view, const StickLeg& leg, Rgb color, double width_px) {
  cairo_set_source_rgb(cr, color.r, color.g, color.b);
  cairo_set_line_width(cr, width_px);
  move_to(cr, view, leg.hip);
  line_to(cr, view, leg.knee);
  line_to(cr, view, leg.ankle);
  cairo_stroke(cr);
  move_to(cr, view, leg.ankle);
  line_to(cr, view, leg.heel);
  line_to(cr, view, leg.ball);
  line_to(cr, view, leg.toe);
  line_to(cr, view, leg.ankle);
  cairo_close_path(cr);
  if (leg.contact) {
    cairo_fill_preserve(cr);
  }
  cairo_set_line_width(cr, width_px * 0.6);
  cairo_stroke(cr);
  for (Vec2 joint : {leg.hip, leg.knee, leg.ankle}) {
    const Vec2 q = view.to_pixels(joint);
    cairo_arc(cr, q.x, q.y, width_px * 0.7, 0, 2 * kPi);
    cairo_fill(cr);
  }
}

void draw_upper_body(cairo_t* cr, const SceneView& view, const StickFigure& figure, const StickArm& arm,
                     double width_px) {
  cairo_set_source_rgb(cr, 0.22, 0.22, 0.25);
  cairo_set_line_width(cr, width_px * 1.3);
  move_to(cr, view, figure.pelvis);
  line_to(cr, view, figure.neck);
  cairo_stroke(cr);
  cairo_set_line_width(cr, width_px * 0.8);
  move_to(cr, view, arm.shoulder);
  line_to(cr, view, arm.elbow);
  line_to(cr, view, arm.hand);
  cairo_stroke(cr);
  const Vec2 head = view.to_pixels(figure.head_centre);
  cairo_arc(cr, head.x, head.y, figure.head_radius_m * view.pixels_per_metre, 0, 2 * kPi);
  cairo_fill(cr);
}

void draw_far_arm(cairo_t* cr, const SceneView& view, const StickArm& arm, double width_px) {
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.6);
  cairo_set_line_width(cr, width_px * 0.8);
  move_to(cr, view, arm.shoulder);
  line_to(cr, view, arm.elbow);
  line_to(cr, view, arm.hand);
  cairo_stroke(cr);
}

}  // namespace

SceneView follow_view(const motion::Clip& clip, std::size_t frame_index, double left_px, double top_px,
                      double width_px, double height_px, double leg_share) {
  SceneView view;
  view.left_px = left_px;
  view.top_px = top_px;
  view.width_px = width_px;
  view.height_px = height_px;
  const double leg = clip.body.leg_length_m();
  view.pixels_per_metre = height_px * leg_share / leg;
  const Vec2 root = clip.frames.empty() ? Vec2{0, leg} : clip.frames[frame_index].root;
  // The hip a little above the middle, so that the head (about one leg length above) and the ground below fit.
  view.centre_m = {root.x, root.y - 0.1 * leg};
  return view;
}

void draw_walk_scene(cairo_t* cr, const SceneView& view, const motion::Clip& clip, std::size_t frame_index,
                     std::span<const Vec2> terrain) {
  cairo_save(cr);
  cairo_rectangle(cr, view.left_px, view.top_px, view.width_px, view.height_px);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 0.97, 0.96, 0.93);
  cairo_paint(cr);
  draw_grid(cr, view);
  draw_terrain(cr, view, terrain);
  if (frame_index < clip.frames.size()) {
    draw_footprints(cr, view, clip, frame_index);
    const StickFigure figure = stick_figure(clip.frames[frame_index], clip.body);
    const double width_px = std::clamp(view.pixels_per_metre * 0.025, 1.5, 9.0);
    // Left is the far side (the walk goes to the right of the picture): drawn first, paler.
    draw_far_arm(cr, view, figure.arms[motion::kLeft], width_px);
    draw_leg(cr, view, figure.legs[motion::kLeft], palette::kLeft, width_px);
    draw_upper_body(cr, view, figure, figure.arms[motion::kRight], width_px);
    draw_leg(cr, view, figure.legs[motion::kRight], palette::kRight, width_px);
  }
  cairo_restore(cr);
}

}  // namespace fuzzygait::render
