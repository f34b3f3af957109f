#pragma once
// Piping pictures to ffmpeg (private to the render layer): the side-view and the 3D videos share it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "fuzzygait/render/canvas.hpp"
#include "fuzzygait/render/filmstrip.hpp"

namespace fuzzygait::render {

// Draws `total` pictures of settings' size, `draw(canvas, i)` for i = 0 .. total-1, and encodes them as
// H.264 MP4 at settings.fps into a temporary file renamed to `path` at the end, so an interrupted run leaves
// nothing. Empty on success, else the reason.
std::string encode_video(const VideoSettings& settings, const std::filesystem::path& path, std::size_t total,
                         const std::function<void(Canvas&, std::size_t)>& draw, const Progress& progress);

}  // namespace fuzzygait::render
