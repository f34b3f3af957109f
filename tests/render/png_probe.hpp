#pragma once
// Reads a PNG back (with cairo) so tests can check its size and look at pixels in regions of interest.
#include <cairo.h>

#include <cstdint>
#include <set>
#include <string>

namespace fuzzygait::testing {

class PngImage {
 public:
  explicit PngImage(const std::string& bytes) : bytes_(bytes) {
    surface_ = cairo_image_surface_create_from_png_stream(&PngImage::read, this);
  }
  ~PngImage() { cairo_surface_destroy(surface_); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }
  // 0xAARRGGBB
  std::uint32_t pixel(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    return reinterpret_cast<const std::uint32_t*>(row)[x];
  }
  // How many different colours the rectangle holds: 1 means uniform.
  std::size_t distinct_colours(int x0, int y0, int x1, int y1) const {
    std::set<std::uint32_t> colours;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) colours.insert(pixel(x, y));
    return colours.size();
  }

 private:
  static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
    auto* self = static_cast<PngImage*>(closure);
    if (self->offset_ + length > self->bytes_.size()) return CAIRO_STATUS_READ_ERROR;
    self->bytes_.copy(reinterpret_cast<char*>(data), length, self->offset_);
    self->offset_ += length;
    return CAIRO_STATUS_SUCCESS;
  }
  std::string bytes_;
  std::size_t offset_ = 0;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace fuzzygait::testing
