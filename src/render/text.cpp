#include "text.hpp"

#include <string>

namespace fuzzygait::render {
namespace {

void select_font(cairo_t* cr, double size_px, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

}  // namespace

double text_extent(cairo_t* cr, std::string_view text, double size_px) {
  select_font(cr, size_px, false);
  const std::string owned(text);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, owned.c_str(), &extents);
  return extents.x_advance;
}

void draw_text(cairo_t* cr, std::string_view text, Vec2 at, double size_px, Anchor anchor, bool bold) {
  if (text.empty()) return;
  select_font(cr, size_px, bold);
  const std::string owned(text);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, owned.c_str(), &extents);
  // Vertical placement uses the font size, not the ink, so that labels on one row share a baseline.
  double x = at.x - extents.x_advance / 2;
  double y = at.y + size_px * 0.35;
  switch (anchor) {
    case Anchor::kLeft: x = at.x; break;
    case Anchor::kRight: x = at.x - extents.x_advance; break;
    case Anchor::kTop: y = at.y + size_px * 0.8; break;
    case Anchor::kBottom: y = at.y - size_px * 0.2; break;
    case Anchor::kCenter: break;
  }
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, owned.c_str());
  cairo_new_path(cr);
}

void draw_text_vertical(cairo_t* cr, std::string_view text, Vec2 at, double size_px) {
  cairo_save(cr);
  cairo_translate(cr, at.x, at.y);
  cairo_rotate(cr, -kPi / 2);
  draw_text(cr, text, {0, 0}, size_px, Anchor::kCenter);
  cairo_restore(cr);
}

}  // namespace fuzzygait::render
