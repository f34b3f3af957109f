// `fuzzygait walk`: one character walking over a terrain, written as motion.csv, terrain.csv, body.json,
// motion.bvh, motion.glb, motion3d.csv, ground.obj and metrics.json (DESIGN.md, "Files a walk writes").
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli_errors.hpp"
#include "controller_sets.hpp"
#include "commands.hpp"
#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/gltf_writer.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/motion/metrics_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::cli {
namespace {

constexpr double kMaxWalkFrames = 2'000'000;  // an hour at 60 fps is 216,000

struct WalkOptions {
  std::string terrain = "flat";
  std::string scene;
  std::optional<double> height, thigh, shank, foot;
  std::optional<double> hip_width, shoulder_width, upper_arm, forearm;
  std::optional<double> speed, step, tempo, knee_lift, toe_clearance;
  int steps = 12;
  double fps = 60.0;
  std::string controllers = "default";
  std::string start_pose = "standing";
  std::optional<double> start_x;
  std::optional<double> time_step;
  std::string out = "out/walk";
};

void require_positive(const std::optional<double>& value, const char* option) {
  if (value && !(std::isfinite(*value) && *value > 0.0)) {
    throw UsageError(std::string(option) + ": expected a positive number, got " + std::to_string(*value));
  }
}

body::SegmentLengths legs_from(const WalkOptions& o) {
  const bool any_length = o.thigh || o.shank || o.foot;
  if (any_length && o.height) throw UsageError("give either --height or --thigh/--shank/--foot, not both");
  if (any_length) {
    if (!(o.thigh && o.shank && o.foot)) throw UsageError("--thigh, --shank and --foot go together: give all three");
    auto built = body::build_segments_from_lengths(*o.thigh, *o.shank, *o.foot);
    if (!built) throw UsageError(to_string(built.errors()));
    return built.value();
  }
  auto built = body::build_segments_from_height(o.height.value_or(1.75));
  if (!built) throw UsageError(to_string(built.errors()));
  return built.value();
}

// The legs, then the 3D body's widths and arms where given, each checked.
body::SegmentLengths body_from(const WalkOptions& o) {
  struct Width {
    const std::optional<double>& given;
    const char* option;
    double body::SegmentLengths::*member;
  };
  const Width widths[] = {{o.hip_width, "--hip-width", &body::SegmentLengths::hip_width_m},
                          {o.shoulder_width, "--shoulder-width", &body::SegmentLengths::shoulder_width_m},
                          {o.upper_arm, "--upper-arm", &body::SegmentLengths::upper_arm_m},
                          {o.forearm, "--forearm", &body::SegmentLengths::forearm_m}};
  for (const Width& w : widths) {
    if (w.given && !(std::isfinite(*w.given) && *w.given >= body::kMinWidthM && *w.given <= body::kMaxWidthM)) {
      throw UsageError(std::string(w.option) + ": expected 0.01 to 3 m, got " + std::to_string(*w.given));
    }
  }
  body::SegmentLengths body = legs_from(o);
  for (const Width& w : widths)
    if (w.given) body.*w.member = *w.given;
  return body;
}

world::SceneDescription scene_from(const WalkOptions& o, bool terrain_given) {
  if (!o.scene.empty()) {
    if (terrain_given) throw UsageError("give either --terrain or --scene, not both");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.scene, ec)) throw UsageError(o.scene + ": no such scene file");
    auto scene = world::read_scene_file(o.scene);
    if (!scene) throw InputError(scene.errors());
    return scene.value();
  }
  auto scene = world::parse_terrain_spec(o.terrain);
  if (!scene) throw UsageError(scene.errors().front().message);
  return scene.value();
}

gait::StartPose start_from(const std::string& spec) {
  if (spec == "standing") return {};
  const std::string prefix = "random:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string seed = spec.substr(prefix.size());
    if (!seed.empty() && seed.find_first_not_of("0123456789") == std::string::npos && seed.size() <= 19) {
      return {true, std::stoull(seed)};
    }
  }
  throw UsageError("--start-pose " + spec + ": expected standing or random:SEED (SEED a whole number)");
}

void write_or_fail(const std::string& problem) {
  if (!problem.empty()) throw UsageError(problem);
}

void run_walk(const WalkOptions& o, bool terrain_given, bool steps_given) {
  require_positive(o.height, "--height");
  require_positive(o.thigh, "--thigh");
  require_positive(o.shank, "--shank");
  require_positive(o.foot, "--foot");
  require_positive(o.speed, "--speed");
  require_positive(o.step, "--step");
  require_positive(o.tempo, "--tempo");
  if (o.speed && o.step && o.tempo) throw UsageError("--speed, --step, --tempo: give at most two (the third follows)");
  if (o.speed && (*o.speed < 0.1 || *o.speed > 3.0))
    throw UsageError("--speed: expected 0.1 to 3 m/s, got " + std::to_string(*o.speed));
  require_positive(o.knee_lift, "--knee-lift");
  require_positive(o.toe_clearance, "--toe-clearance");
  if (o.steps <= 0 || o.steps > 100000) throw UsageError("--steps: expected 1 to 100000, got " + std::to_string(o.steps));
  if (!(std::isfinite(o.fps) && o.fps >= 1.0 && o.fps <= 1000.0)) {
    throw UsageError("--fps: expected 1 to 1000 frames per second, got " + std::to_string(o.fps));
  }
  if (o.step && *o.step > 3.0) throw UsageError("--step: expected at most 3 m, got " + std::to_string(*o.step));
  if (o.tempo && (*o.tempo < 20.0 || *o.tempo > 250.0)) {
    throw UsageError("--tempo: expected 20 to 250 steps per minute, got " + std::to_string(*o.tempo));
  }
  // The C API's range: finer is only slower; coarser than a 30 Hz step misses the walk's events.
  if (o.time_step && !(std::isfinite(*o.time_step) && *o.time_step >= 1.0 / 10000.0 && *o.time_step <= 1.0 / 30.0)) {
    throw UsageError("--time-step: expected 1/10000 to 1/30 s (0.0001 to 0.0333), got " + std::to_string(*o.time_step));
  }
  auto start = start_from(o.start_pose);
  gait::WalkSettings settings;
  if (o.time_step) settings.time_step_s = *o.time_step;
  settings.body = body_from(o);
  settings.speed_m_per_s = o.speed.value_or(0.0);
  settings.step_length_m = o.step.value_or(0.0);
  settings.tempo_steps_per_min = o.tempo.value_or(0.0);
  settings.knee_lift = o.knee_lift.value_or(0.0);
  settings.toe_clearance_m = o.toe_clearance.value_or(0.0);
  if (settings.step_length_m > 1.5 * settings.body.leg_length_m()) {
    throw UsageError("--step: " + std::to_string(settings.step_length_m) + " m is more than 1.5 leg lengths (" +
                     std::to_string(1.5 * settings.body.leg_length_m()) + " m) for this body");
  }
  const auto scene = scene_from(o, terrain_given);
  auto terrain = world::Terrain::build(scene);
  if (!terrain) throw InputError(terrain.errors());
  if (o.start_x) {  // checked against this terrain's length: where the walk may begin
    const std::string wrong = gait::check_start_x(*o.start_x, terrain.value());
    if (!wrong.empty()) throw UsageError("--start-x: " + wrong);
    start.x_m = *o.start_x;
  }
  const auto controllers = controllers_from(o.controllers);
  auto gait = gait::Gait::build(settings, terrain.value(), controllers);
  if (!gait) throw UsageError(to_string(gait.errors()));
  if (o.speed) {  // the step length or tempo that followed from the speed, in the ranges given ones must keep
    const double step = gait->step_length_m(), tempo = 60.0 / gait->step_period_s();
    if (step > 1.5 * settings.body.leg_length_m() || step > 3.0 || tempo < 20.0 || tempo > 250.0)
      throw UsageError("--speed " + std::to_string(*o.speed) + " m/s needs a step of " + std::to_string(step) +
                       " m at " + std::to_string(tempo) +
                       " steps/min for this body: beyond 1.5 leg lengths or 20-250 steps/min");
  }

  // Along a path the walk goes to its end, unless --steps says how far.
  const world::Path* path = terrain->path();
  int steps = o.steps;
  if (path && !steps_given)
    steps = gait::steps_to_path_end(gait.value(), *path, o.start_x.value_or(0.0));
  // A walk is kept in memory and written out whole: refuse one that would not fit.
  const double frames = std::max(1.0, static_cast<double>(steps)) * gait->step_period_s() * o.fps * 1.1 + 10.0;
  if (frames > kMaxWalkFrames) {
    if (path && !steps_given)
      throw UsageError("the scene's path of " + std::to_string(path->length_m()) + " m at --fps " + std::to_string(o.fps) +
                       " would make more than " + std::to_string(static_cast<long long>(kMaxWalkFrames)) +
                       " frames: shorten the path, or lower --fps or --steps");
    throw UsageError("--steps " + std::to_string(o.steps) + " at --fps " + std::to_string(o.fps) + " would make about " +
                     std::to_string(static_cast<long long>(frames)) + " frames (at most " +
                     std::to_string(static_cast<long long>(kMaxWalkFrames)) + "): lower --steps or --fps");
  }
  const bool show_progress = ::isatty(STDERR_FILENO) != 0;
  gait::WalkRun run{steps, o.fps, start};
  auto walk = gait::simulate_walk(gait.value(), run, [&](int done, int total) {
    if (show_progress) std::fprintf(stderr, "\rwalking: step %d of %d", done, total);
  });
  if (show_progress) std::fprintf(stderr, "\n");

  if (path) gait::end_at_path_end(*path, walk.clip);
  const std::filesystem::path out = o.out;
  const auto vertices = terrain->vertices_between(walk.min_x - 0.5, walk.max_x + 0.5);
  write_or_fail(motion::write_motion_csv(out / "motion.csv", walk.clip));
  write_or_fail(motion::write_terrain_csv(out / "terrain.csv", vertices));
  write_or_fail(motion::write_body_json(out / "body.json", walk.clip.body));
  // The 3D body: the sagittal walk with the set's frontal and transverse motion (frontal.fll) at its speed.
  const auto body3d = gait::build_body3d(walk.clip, controllers.frontal(), gait::body3d_settings_for(gait.value()));
  write_or_fail(motion::write_bvh(out / "motion.bvh", body3d));
  write_or_fail(motion::write_gltf(out / "motion.glb", walk.clip, {.skeleton = &body3d}));
  write_or_fail(motion::write_motion3d_csv(out / "motion3d.csv", walk.clip, body3d));
  if (path) {
    const auto under = motion::level_ground_under(motion::motion3d_of(walk.clip, body3d), vertices.front().y);
    write_or_fail(motion::write_ground_obj(out / "ground.obj", under, "level ground under the path"));
  } else {
    // Wide enough for the widest stance of any body, and a metre each side for a small one.
    write_or_fail(motion::write_ground_obj(out / "ground.obj", vertices, std::max(1.0, walk.clip.body.leg_length_m()),
                                           terrain->cross_slope_deg()));
  }
  const motion::TerrainPolyline polyline(vertices);
  write_or_fail(motion::write_metrics_json(out / "metrics.json", motion::make_walk_report(walk.clip, &polyline)));
  if (o.speed)
    std::cout << "at " << *o.speed << " m/s: step " << gait->step_length_m() << " m, "
              << 60.0 / gait->step_period_s() << " steps/min (v / sqrt(g L) = " << gait->dimensionless_speed()
              << ")\n";
  std::cout << "walked " << walk.steps_taken << " steps in " << walk.clip.frames.size() << " frames; wrote "
            << out.string()
            << "/{motion.csv,terrain.csv,body.json,motion.bvh,motion.glb,motion3d.csv,ground.obj,metrics.json}\n";
  if (walk.stalled) std::cerr << "fuzzygait: warning: a swing foot never found the ground and was put down\n";
  if (walk.steps_taken < steps) {
    throw InputError(Diagnostics{{"", 0, 0, "the walk stopped after " + std::to_string(walk.steps_taken) + " of " +
                                               std::to_string(steps) + " steps"}});
  }
}

}  // namespace

void add_walk_commands(CLI::App& app) {
  auto options = std::make_shared<WalkOptions>();
  auto* walk = app.add_subcommand("walk", "walk a character over a terrain and write the motion files");
  auto* terrain = walk->add_option("--terrain", options->terrain, "flat | slope:DEG | stairs:RISE:RUN:COUNT");
  walk->add_option("--scene", options->scene, "a scene JSON file (instead of --terrain)");
  walk->add_option("--height", options->height, "body height, metres (default 1.75)");
  walk->add_option("--thigh", options->thigh, "thigh length (hip to knee), metres");
  walk->add_option("--shank", options->shank, "shank length (knee to ankle), metres");
  walk->add_option("--foot", options->foot, "foot length (heel to toe tip), metres");
  walk->add_option("--hip-width", options->hip_width,
                   "between the hip joint centres, metres (default: 0.17 leg lengths)");
  walk->add_option("--shoulder-width", options->shoulder_width,
                   "between the shoulder joints, metres (default: 0.26 of the stature, leg length / 0.53)");
  walk->add_option("--upper-arm", options->upper_arm, "shoulder to elbow, metres (default: 0.186 of the stature)");
  walk->add_option("--forearm", options->forearm, "elbow to wrist, metres (default: 0.146 of the stature)");
  walk->add_option("--speed", options->speed,
                   "walking speed, m/s: the set picks the step length and cadence people choose at it (with --step "
                   "or --tempo, the other follows)");
  walk->add_option("--step", options->step, "step length, metres (default: the style's, 0.70 leg lengths)");
  walk->add_option("--tempo", options->tempo, "cadence, steps per minute (default: the style's, 110)");
  walk->add_option("--knee-lift", options->knee_lift, "scales the swing knee's peak flexion (default 1)");
  walk->add_option("--toe-clearance", options->toe_clearance, "lowest foot point in mid swing, metres");
  auto* steps = walk->add_option("--steps", options->steps, "steps to walk (default 12; along a scene's path, to its end)");
  walk->add_option("--fps", options->fps, "output frames per second (default 60)");
  walk->add_option("--controllers", options->controllers, "controller set: a folder, or default | light | heavy");
  walk->add_option("--start-pose", options->start_pose, "standing | random:SEED");
  walk->add_option("--start-x", options->start_x, "where along the terrain the feet start, metres (default 0)");
  walk->add_option("--time-step", options->time_step, "internal fixed step, seconds (default 1/480; 1/10000 to 1/30)");
  walk->add_option("--out", options->out, "output folder (default out/walk)");
  walk->callback([options, terrain, steps] { run_walk(*options, terrain->count() > 0, steps->count() > 0); });
}

}  // namespace fuzzygait::cli
