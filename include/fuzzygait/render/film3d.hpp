#pragma once
// The 3D filmstrip and video: the same plate and MP4 as filmstrip.hpp's, seen through a camera that orbits
// and follows the character (view3d.hpp) over the ground it stood on.
#include <filesystem>
#include <string>

#include "fuzzygait/render/filmstrip.hpp"
#include "fuzzygait/render/view3d.hpp"

namespace fuzzygait::render {

// PNG or SVG by the extension; empty on success, else the reason.
std::string render_filmstrip_3d(const motion::Motion3d& motion, const motion::GroundMesh& ground,
                                const CameraSpec& camera, const FilmstripSettings& settings,
                                const std::filesystem::path& path);

// The video frame count of the motion at `fps`: its duration times fps, plus the first frame.
std::size_t video_frame_count(const motion::Motion3d& motion, double fps);

// H.264 MP4, as render_video writes it.
std::string render_video_3d(const motion::Motion3d& motion, const motion::GroundMesh& ground,
                            const CameraSpec& camera, const VideoSettings& settings,
                            const std::filesystem::path& path, const Progress& progress = {});

// Draws one frame into the rectangle (clipped to it): paper, ground, figure.
void draw_view3d(cairo_t* cr, const motion::Motion3d& motion, std::size_t frame, const motion::GroundMesh& ground,
                 const CameraSpec& camera, double left_px, double top_px, double width_px, double height_px);

}  // namespace fuzzygait::render
