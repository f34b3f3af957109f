#include "fuzzygait/render/film3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plate.hpp"
#include "text.hpp"
#include "video_encode.hpp"

namespace fuzzygait::render {
namespace {

// The motion's frame shown at time t after its first: the nearest by time (the clip is sampled finer).
std::size_t frame_at(const motion::Motion3d& motion, double t) {
  const auto& times = motion.time_s;
  const double wanted = times.front() + t;
  const auto after = std::lower_bound(times.begin(), times.end(), wanted);
  if (after == times.end()) return times.size() - 1;
  const auto index = static_cast<std::size_t>(after - times.begin());
  if (index > 0 && wanted - times[index - 1] < *after - wanted) return index - 1;
  return index;
}

}  // namespace

void draw_view3d(cairo_t* cr, const motion::Motion3d& motion, std::size_t frame, const motion::GroundMesh& ground,
                 const CameraSpec& spec, double left_px, double top_px, double width_px, double height_px) {
  cairo_save(cr);
  cairo_rectangle(cr, left_px, top_px, width_px, height_px);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 0.97, 0.96, 0.93);
  cairo_paint(cr);
  CameraSpec framed = spec;
  framed.distance_m = framing_distance(spec, motion);
  const Follow followed = follow(motion, frame);
  const Camera3d camera(framed, followed.target, left_px, top_px, width_px, height_px, followed.heading_rad);
  const auto shapes = view3d_shapes(motion, frame, ground, camera);
  draw_shapes(cr, shapes);
  cairo_restore(cr);
}

std::string render_filmstrip_3d(const motion::Motion3d& motion, const motion::GroundMesh& ground,
                                const CameraSpec& camera, const FilmstripSettings& settings,
                                const std::filesystem::path& path) {
  return render_plate(motion.time_s, settings, path, [&](cairo_t* cr, std::size_t frame, double left, double top) {
    draw_view3d(cr, motion, frame, ground, camera, left, top, settings.cell_width_px, settings.cell_height_px);
  });
}

std::size_t video_frame_count(const motion::Motion3d& motion, double fps) {
  if (motion.time_s.empty() || !(fps > 0)) return 0;
  const double duration = motion.time_s.back() - motion.time_s.front();
  return static_cast<std::size_t>(std::floor(duration * fps + 1e-9)) + 1;
}

std::string render_video_3d(const motion::Motion3d& motion, const motion::GroundMesh& ground,
                            const CameraSpec& camera, const VideoSettings& settings,
                            const std::filesystem::path& path, const Progress& progress) {
  if (motion.points.empty()) return "the walk has no frames to draw";
  const auto draw = [&](Canvas& canvas, std::size_t i) {
    const std::size_t frame = frame_at(motion, static_cast<double>(i) / settings.fps);
    draw_view3d(canvas.context(), motion, frame, ground, camera, 0, 0, canvas.width(), canvas.height());
    char label[64];
    std::snprintf(label, sizeof label, "t = %.2f s   frame %zu", motion.time_s[frame], frame);
    cairo_set_source_rgb(canvas.context(), 0.15, 0.15, 0.15);
    draw_text(canvas.context(), label, {16, 22}, 16, Anchor::kLeft, true);
  };
  return encode_video(settings, path, video_frame_count(motion, settings.fps), draw, progress);
}

}  // namespace fuzzygait::render
