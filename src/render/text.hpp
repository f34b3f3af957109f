#pragma once
// Text placement for plots and filmstrips (private to the render layer): cairo's toy text API with
// one sans-serif face, anchored the way labels need.
#include <cairo.h>

#include <string_view>

#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::render {

// Which point of the text's box sits at the given position.
enum class Anchor { kLeft, kRight, kTop, kBottom, kCenter };

void draw_text(cairo_t* cr, std::string_view text, Vec2 at, double size_px, Anchor anchor, bool bold = false);
// Rotated a quarter turn counter-clockwise, centred on `at` (a y-axis label).
void draw_text_vertical(cairo_t* cr, std::string_view text, Vec2 at, double size_px);
double text_extent(cairo_t* cr, std::string_view text, double size_px);

}  // namespace fuzzygait::render
