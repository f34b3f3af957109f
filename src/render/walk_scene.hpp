#pragma once
// Drawing one frame of a walk with cairo (private to the render layer): paper, a metric grid, the terrain,
// the footprints left so far and the stick figure. The filmstrip and the video are made of these.
#include <cairo.h>

#include <cstddef>
#include <span>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::render {

// A window onto the sagittal plane: `centre_m` appears at the middle of the pixel rectangle.
struct SceneView {
  Vec2 centre_m;
  double pixels_per_metre = 200.0;
  double left_px = 0, top_px = 0, width_px = 100, height_px = 100;

  Vec2 to_pixels(Vec2 p) const {
    return {left_px + width_px / 2 + (p.x - centre_m.x) * pixels_per_metre,
            top_px + height_px / 2 - (p.y - centre_m.y) * pixels_per_metre};
  }
  double world_left() const { return centre_m.x - width_px / 2 / pixels_per_metre; }
  double world_right() const { return centre_m.x + width_px / 2 / pixels_per_metre; }
  double world_bottom() const { return centre_m.y - height_px / 2 / pixels_per_metre; }
};

// Draws inside the view's rectangle only (it clips). `terrain` is the polyline in increasing x.
void draw_walk_scene(cairo_t* cr, const SceneView& view, const motion::Clip& clip, std::size_t frame_index,
                     std::span<const Vec2> terrain);

// A view that keeps the character of `frame` in the picture: centred on the hip, a little below it so the
// ground shows, with the leg length taking `leg_share` of the height.
SceneView follow_view(const motion::Clip& clip, std::size_t frame_index, double left_px, double top_px,
                      double width_px, double height_px, double leg_share);

}  // namespace fuzzygait::render
