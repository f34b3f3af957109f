#pragma once
// The Muybridge plate's layout (private to the render layer): the side-view and the 3D filmstrips share it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "fuzzygait/render/canvas.hpp"
#include "fuzzygait/render/filmstrip.hpp"

namespace fuzzygait::render {

// Calls draw(cr, frame, left, top) for frames spread evenly over `frame_count` (filmstrip_frames), one per
// cell of settings' size, numbers each cell and writes its time (times[frame]); PNG or SVG by the extension.
// Empty on success, else the reason.
std::string render_plate(std::span<const double> times, const FilmstripSettings& settings,
                         const std::filesystem::path& path,
                         const std::function<void(cairo_t*, std::size_t, double, double)>& draw);

}  // namespace fuzzygait::render
