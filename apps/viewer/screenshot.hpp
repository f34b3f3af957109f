#pragma once
// The framebuffer as a PNG file (the viewer's --screenshot): read back with glReadPixels, flipped to
// top-down rows, encoded by the render layer, written atomically.
#include <filesystem>
#include <string>

namespace fuzzygait::viewer {

// Empty on success, else the reason.
std::string save_framebuffer_png(int width_px, int height_px, const std::filesystem::path& path);

}  // namespace fuzzygait::viewer
