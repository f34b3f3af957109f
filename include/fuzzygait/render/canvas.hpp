#pragma once
// A drawing surface for plots, filmstrips and video frames: cairo underneath, PNG or SVG out.
// The image is kept in memory and written in one piece (io::write_file_atomically), so a failed run
// never leaves half a picture.
#include <cairo.h>

#include <filesystem>
#include <optional>
#include <string>

namespace fuzzygait::render {

enum class ImageFormat { kPng, kSvg };

// ".png" or ".svg" (any case); nullopt for anything else.
std::optional<ImageFormat> image_format_for(const std::filesystem::path& path);

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

class Canvas {
 public:
  Canvas(int width_px, int height_px, ImageFormat format);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* context() const { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }
  ImageFormat format() const { return format_; }

  // Fills the whole surface.
  void clear(Rgb color);
  // The finished file's bytes. For SVG this ends the drawing: call it once, last.
  std::string encode();
  // encode() then write atomically; empty on success, else the reason.
  std::string save(const std::filesystem::path& path);
  // PNG only: the pixels, cairo's native-endian ARGB32 rows of stride() bytes (BGRA on little endian).
  const unsigned char* pixels();
  int stride() const;

 private:
  int width_;
  int height_;
  ImageFormat format_;
  std::string svg_bytes_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// Encodes raw ARGB32 rows (cairo's layout) as PNG bytes: used by the viewer's screenshot.
std::string encode_png(const unsigned char* argb32, int width_px, int height_px, int stride_bytes);

}  // namespace fuzzygait::render
