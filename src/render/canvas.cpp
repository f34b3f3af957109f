#include "fuzzygait/render/canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <cctype>

#include "fuzzygait/io/atomic_file.hpp"

namespace fuzzygait::render {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string png_bytes(cairo_surface_t* surface) {
  std::string bytes;
  cairo_surface_flush(surface);
  cairo_surface_write_to_png_stream(surface, append_to_string, &bytes);
  return bytes;
}

}  // namespace

std::optional<ImageFormat> image_format_for(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") return ImageFormat::kPng;
  if (extension == ".svg") return ImageFormat::kSvg;
  return std::nullopt;
}

Canvas::Canvas(int width_px, int height_px, ImageFormat format)
    : width_(width_px), height_(height_px), format_(format) {
  if (format == ImageFormat::kPng) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
  } else {
    surface_ = cairo_svg_surface_create_for_stream(append_to_string, &svg_bytes_, width_px, height_px);
  }
  cr_ = cairo_create(surface_);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::clear(Rgb color) {
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, color.r, color.g, color.b);
  cairo_paint(cr_);
  cairo_restore(cr_);
}

std::string Canvas::encode() {
  if (format_ == ImageFormat::kPng) return png_bytes(surface_);
  cairo_surface_finish(surface_);
  return svg_bytes_;
}

std::string Canvas::save(const std::filesystem::path& path) {
  const std::string bytes = encode();
  if (bytes.empty()) return path.string() + ": the image could not be encoded";
  return io::write_file_atomically(path, bytes);
}

const unsigned char* Canvas::pixels() {
  cairo_surface_flush(surface_);
  return format_ == ImageFormat::kPng ? cairo_image_surface_get_data(surface_) : nullptr;
}

int Canvas::stride() const {
  return format_ == ImageFormat::kPng ? cairo_image_surface_get_stride(surface_) : 0;
}

std::string encode_png(const unsigned char* argb32, int width_px, int height_px, int stride_bytes) {
  // cairo only reads the rows, but its API takes a mutable pointer.
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      const_cast<unsigned char*>(argb32), CAIRO_FORMAT_ARGB32, width_px, height_px, stride_bytes);
  std::string bytes = png_bytes(surface);
  cairo_surface_destroy(surface);
  return bytes;
}

}  // namespace fuzzygait::render
