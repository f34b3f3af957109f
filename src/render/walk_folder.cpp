#include "fuzzygait/render/walk_folder.hpp"

#include <algorithm>

#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/render/view3d.hpp"

namespace fuzzygait::render {
namespace fs = std::filesystem;

body::SegmentLengths measured_body(const motion::Frame& frame) {
  const auto& leg = frame.legs[motion::kLeft];
  body::SegmentLengths body;
  body.thigh_m = distance(leg.hip, leg.knee);
  body.shank_m = distance(leg.knee, leg.ankle);
  // The sole points are not all separable from one frame; scale the default foot with the leg.
  const double scale = (body.thigh_m + body.shank_m) / (body::SegmentLengths{}.thigh_m + body::SegmentLengths{}.shank_m);
  const body::SegmentLengths defaults;
  body.ankle_height_m = defaults.ankle_height_m * scale;
  body.heel_back_m = defaults.heel_back_m * scale;
  body.ball_forward_m = defaults.ball_forward_m * scale;
  body.toe_m = distance(leg.ball, leg.toe);
  return body;
}

namespace {

std::vector<Vec2> level_ground_under(const motion::Clip& clip) {
  double lowest = 0.0;
  bool any = false;
  double x0 = 0.0, x1 = 1.0;
  for (const auto& frame : clip.frames)
    for (const auto& leg : frame.legs)
      for (Vec2 p : {leg.heel, leg.ball, leg.toe}) {
        lowest = any ? std::min(lowest, p.y) : p.y;
        x0 = any ? std::min(x0, p.x) : p.x;
        x1 = any ? std::max(x1, p.x) : p.x;
        any = true;
      }
  return {{x0 - 1.0, lowest}, {x1 + 1.0, lowest}};
}

}  // namespace

Result<WalkFolder> read_walk_folder(const fs::path& folder) {
  Diagnostics problems;
  WalkFolder walk;
  auto clip = motion::read_motion_csv(folder / "motion.csv");
  if (!clip.ok()) {
    problems.insert(problems.end(), clip.errors().begin(), clip.errors().end());
  } else {
    walk.clip = std::move(clip).value();
  }
  if (fs::exists(folder / "body.json")) {
    auto body = motion::read_body_json(folder / "body.json");
    if (body.ok()) {
      walk.clip.body = *body;
    } else {
      problems.insert(problems.end(), body.errors().begin(), body.errors().end());
    }
  } else if (!walk.clip.frames.empty()) {
    walk.clip.body = measured_body(walk.clip.frames.front());
  }
  if (fs::exists(folder / "terrain.csv")) {
    auto terrain = motion::read_terrain_csv(folder / "terrain.csv");
    if (terrain.ok()) {
      walk.terrain = terrain->vertices();
    } else {
      problems.insert(problems.end(), terrain.errors().begin(), terrain.errors().end());
    }
  } else {
    walk.terrain = level_ground_under(walk.clip);
  }
  if (problems.empty() && walk.clip.frames.empty())
    problems.push_back({(folder / "motion.csv").string(), 0, 0, "no frames; expected at least one row after the header"});
  if (!problems.empty()) return problems;
  return walk;
}

Result<WalkFolder3d> read_walk_folder_3d(const fs::path& folder) {
  Diagnostics problems;
  WalkFolder3d walk;
  if (!fs::exists(folder / "motion3d.csv")) {
    problems.push_back({(folder / "motion3d.csv").string(), 0, 0,
                        "no such file; expected the 3D points `fuzzygait walk --out` writes beside motion.csv"});
    return problems;
  }
  auto motion = motion::read_motion3d_csv(folder / "motion3d.csv");
  if (motion.ok()) {
    walk.motion = std::move(motion).value();
  } else {
    problems.insert(problems.end(), motion.errors().begin(), motion.errors().end());
  }
  if (fs::exists(folder / "ground.obj")) {
    auto ground = motion::read_ground_obj(folder / "ground.obj");
    if (ground.ok()) {
      walk.ground = std::move(ground).value();
      walk.ground_from_file = true;
    } else {
      problems.insert(problems.end(), ground.errors().begin(), ground.errors().end());
    }
  }
  if (!problems.empty()) return problems;
  if (!walk.ground_from_file) walk.ground = flat_ground_under(walk.motion);
  return walk;
}

StrideCurves stride_curves(const motion::Clip& clip) {
  StrideCurves curves;
  const auto events = motion::events_from_contacts(clip);
  for (int side : {motion::kLeft, motion::kRight}) {
    const auto strides = motion::strides_of(events.legs[side], side);
    if (strides.empty()) continue;
    auto mean = motion::mean_joint_curves(clip, side, strides);
    (side == motion::kLeft ? curves.left : curves.right) = mean;
    (side == motion::kLeft ? curves.left_strides : curves.right_strides) = strides.size();
  }
  return curves;
}

}  // namespace fuzzygait::render
