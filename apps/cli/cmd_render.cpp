// `fuzzygait render DIR --out FILE.png|FILE.svg|FILE.mp4`: a filmstrip (Muybridge plate) or a video.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/render/canvas.hpp"
#include "fuzzygait/render/film3d.hpp"
#include "fuzzygait/render/filmstrip.hpp"
#include "fuzzygait/render/walk_folder.hpp"
#include "progress.hpp"

namespace fuzzygait::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string folder, out;
  std::string camera;  // empty: the side view from motion.csv
  int poses = 12;
  int columns = 6;
  double fps = 30.0;
  int width_px = 960;
  int height_px = 540;
};

bool is_mp4(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".mp4";
}

// The folder must hold `file` (motion.csv for the side view, motion3d.csv through a camera).
void check(const RenderOptions& o, const char* file) {
  if (!fs::is_directory(o.folder)) throw UsageError(o.folder + ": no such folder (expected a walk's --out folder)");
  if (!fs::exists(fs::path(o.folder) / file))
    throw UsageError(o.folder + ": no " + file + " (expected the folder `fuzzygait walk --out` wrote)");
  if (!is_mp4(o.out) && !render::image_format_for(o.out))
    throw UsageError("--out " + o.out + ": expected FILE.png or FILE.svg (a filmstrip) or FILE.mp4 (a video)");
}

void render_settings(const RenderOptions& o, render::FilmstripSettings& film, render::VideoSettings& video) {
  film.columns = std::min(o.poses, o.columns);
  film.rows = (o.poses + film.columns - 1) / film.columns;
  video.fps = o.fps;
  video.width_px = o.width_px;
  video.height_px = o.height_px;
}

// Through a camera: motion3d.csv and ground.obj.
void render_walk_3d(const RenderOptions& o) {
  std::string error;
  const auto camera = render::parse_camera_spec(o.camera, error);
  if (!camera) throw UsageError("--camera " + error);
  check(o, "motion3d.csv");
  auto walk = render::read_walk_folder_3d(o.folder);
  if (!walk.ok()) throw InputError(walk.errors());
  render::FilmstripSettings film;
  render::VideoSettings video;
  render_settings(o, film, video);
  if (is_mp4(o.out)) {
    ProgressLine progress("render " + o.out);
    error = render::render_video_3d(walk->motion, walk->ground, *camera, video, o.out,
                                    [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  } else {
    error = render::render_filmstrip_3d(walk->motion, walk->ground, *camera, film, o.out);
  }
  if (!error.empty()) throw UsageError(error);
  std::cout << "wrote " << o.out << "\n";
}

void render_walk(const RenderOptions& o) {
  if (!o.camera.empty()) return render_walk_3d(o);
  check(o, "motion.csv");
  auto walk = render::read_walk_folder(o.folder);
  if (!walk.ok()) throw InputError(walk.errors());
  render::FilmstripSettings film;
  render::VideoSettings video;
  render_settings(o, film, video);
  std::string error;
  if (is_mp4(o.out)) {
    ProgressLine progress("render " + o.out);
    error = render::render_video(walk->clip, walk->terrain, video, o.out,
                                 [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  } else {
    error = render::render_filmstrip(walk->clip, walk->terrain, film, o.out);
  }
  if (!error.empty()) throw UsageError(error);
  std::cout << "wrote " << o.out << "\n";
}

}  // namespace

void add_render_commands(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  auto* render = app.add_subcommand(
      "render", "A walk as a filmstrip of poses over the terrain (PNG, SVG) or as a video (MP4, through ffmpeg)");
  render->add_option("DIR", options->folder, "The walk's output folder (motion.csv, terrain.csv, body.json)")
      ->required();
  render->add_option("--out", options->out, "FILE.png or FILE.svg (filmstrip) or FILE.mp4 (video)")->required();
  render->add_option("--camera", options->camera,
                     "Draw the 3D walk (motion3d.csv, ground.obj) from a camera that follows the character: front, "
                     "back, left, right, side, top, three-quarter, or AZ,EL[,DIST] (degrees from the front toward "
                     "the right, degrees above the ground, metres)");
  render->add_option("--poses", options->poses, "Filmstrip: how many poses, evenly spaced over the walk")
      ->check(CLI::Range(1, 200));
  render->add_option("--columns", options->columns, "Filmstrip: poses per row")->check(CLI::Range(1, 50));
  render->add_option("--fps", options->fps, "Video: frames per second")->check(CLI::Range(1.0, 240.0));
  render->add_option("--width", options->width_px, "Video: width in pixels (even)")->check(CLI::Range(16, 3840));
  render->add_option("--height", options->height_px, "Video: height in pixels (even)")->check(CLI::Range(16, 2160));
  render->callback([options] { render_walk(*options); });
}

}  // namespace fuzzygait::cli
