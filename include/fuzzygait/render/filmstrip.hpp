#pragma once
// A walk as a Muybridge plate: poses at even intervals, each in its own cell on a metric grid over the
// terrain, numbered and timed. And the same scene as a video, one picture per video frame, through ffmpeg.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::render {

struct FilmstripSettings {
  int columns = 6;
  int rows = 2;
  int cell_width_px = 260;
  int cell_height_px = 340;
};

// `poses` frame indices spread evenly from the first frame to the last, in order (fewer if the clip is short).
std::vector<std::size_t> filmstrip_frames(std::size_t frame_count, std::size_t poses);

// PNG or SVG by the extension; empty on success, else the reason. `terrain`: polyline in increasing x.
std::string render_filmstrip(const motion::Clip& clip, std::span<const Vec2> terrain,
                             const FilmstripSettings& settings, const std::filesystem::path& path);

struct VideoSettings {
  int width_px = 960;
  int height_px = 540;
  double fps = 30.0;
  std::string ffmpeg = "ffmpeg";  // the program; looked up on PATH
};

// Called after each video frame with the frames done and the total.
using Progress = std::function<void(std::size_t done, std::size_t total)>;

// The clip's frame shown at video time t: the nearest one (clips are sampled finer than video).
std::size_t clip_frame_at(const motion::Clip& clip, double time_s);
std::size_t video_frame_count(const motion::Clip& clip, double fps);

// H.264 MP4 at settings.fps, the camera following the hip; written to a temporary file and renamed, so an
// interrupted run leaves nothing. Empty on success, else the reason (ffmpeg missing, encoder failure).
std::string render_video(const motion::Clip& clip, std::span<const Vec2> terrain, const VideoSettings& settings,
                         const std::filesystem::path& path, const Progress& progress = {});

}  // namespace fuzzygait::render
