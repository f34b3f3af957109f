#include "screenshot.hpp"

#include <GL/gl.h>

#include <cstring>
#include <vector>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/render/canvas.hpp"

namespace fuzzygait::viewer {

std::string save_framebuffer_png(int width_px, int height_px, const std::filesystem::path& path) {
  if (width_px <= 0 || height_px <= 0) return "the window has no pixels to save";
  const std::size_t row_bytes = static_cast<std::size_t>(width_px) * 4;
  std::vector<unsigned char> bottom_up(row_bytes * static_cast<std::size_t>(height_px));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_BACK);
  // BGRA bytes are cairo's ARGB32 words on a little-endian machine.
  glReadPixels(0, 0, width_px, height_px, GL_BGRA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (glGetError() != GL_NO_ERROR) return "glReadPixels failed";
  std::vector<unsigned char> top_down(bottom_up.size());
  for (int row = 0; row < height_px; ++row) {
    std::memcpy(top_down.data() + static_cast<std::size_t>(row) * row_bytes,
                bottom_up.data() + static_cast<std::size_t>(height_px - 1 - row) * row_bytes, row_bytes);
  }
  for (std::size_t i = 3; i < top_down.size(); i += 4) top_down[i] = 255;  // opaque, whatever GL left in alpha
  const std::string png = render::encode_png(top_down.data(), width_px, height_px, static_cast<int>(row_bytes));
  if (png.empty()) return path.string() + ": the image could not be encoded";
  return io::write_file_atomically(path, png);
}

}  // namespace fuzzygait::viewer
