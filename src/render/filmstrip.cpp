#include "fuzzygait/render/filmstrip.hpp"

#include <cstdio>

#include "fuzzygait/render/canvas.hpp"
#include "plate.hpp"
#include "text.hpp"
#include "walk_scene.hpp"

namespace fuzzygait::render {

std::vector<std::size_t> filmstrip_frames(std::size_t frame_count, std::size_t poses) {
  std::vector<std::size_t> frames;
  if (frame_count == 0 || poses == 0) return frames;
  if (poses == 1 || frame_count == 1) return {0};
  const std::size_t count = std::min(poses, frame_count);
  for (std::size_t i = 0; i < count; ++i) frames.push_back(i * (frame_count - 1) / (count - 1));
  return frames;
}

std::string render_plate(std::span<const double> times, const FilmstripSettings& settings,
                         const std::filesystem::path& path,
                         const std::function<void(cairo_t*, std::size_t, double, double)>& draw) {
  const auto format = image_format_for(path);
  if (!format) return path.string() + ": expected a .png or .svg file name";
  if (times.empty()) return "the walk has no frames to draw";
  const int columns = std::max(1, settings.columns);
  const int rows = std::max(1, settings.rows);
  const auto frames = filmstrip_frames(times.size(), static_cast<std::size_t>(columns * rows));
  constexpr int kGap = 4;
  Canvas canvas(columns * (settings.cell_width_px + kGap) + kGap, rows * (settings.cell_height_px + kGap) + kGap,
                *format);
  canvas.clear({0.12, 0.12, 0.12});
  cairo_t* cr = canvas.context();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double left = kGap + static_cast<double>(static_cast<int>(i) % columns * (settings.cell_width_px + kGap));
    const double top = kGap + static_cast<double>(static_cast<int>(i) / columns * (settings.cell_height_px + kGap));
    draw(cr, frames[i], left, top);
    char label[64];
    std::snprintf(label, sizeof label, "%zu   %.2f s", i + 1, times[frames[i]]);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    draw_text(cr, label, {left + 8, top + 14}, 12, Anchor::kLeft, true);
  }
  return canvas.save(path);
}

std::string render_filmstrip(const motion::Clip& clip, std::span<const Vec2> terrain,
                             const FilmstripSettings& settings, const std::filesystem::path& path) {
  std::vector<double> times;
  times.reserve(clip.frames.size());
  for (const auto& frame : clip.frames) times.push_back(frame.time_s);
  return render_plate(times, settings, path, [&](cairo_t* cr, std::size_t frame, double left, double top) {
    const SceneView view = follow_view(clip, frame, left, top, settings.cell_width_px, settings.cell_height_px, 0.38);
    draw_walk_scene(cr, view, clip, frame, terrain);
  });
}

}  // namespace fuzzygait::render
