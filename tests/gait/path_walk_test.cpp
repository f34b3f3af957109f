// Walks along a scene's path, judged from the files `fuzzygait walk --scene` writes (motion3d.csv and
// ground.obj, read as an outside reader would: tests/support/files3d.hpp): planted feet neither slide nor
// turn while the body turns above them, nothing goes into the ground, the swing clears it and the other leg,
// the pelvis stays on the path facing along it with the trunk leading each turn, and the walk ends at its
// last waypoint. Over 90 deg
// corners at three speeds, a U-turn, an S-curve, a circle of 2 m radius in both directions, and three bodies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "support/files3d.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait {
namespace {

namespace fs = std::filesystem;
namespace ft = fuzzygait::testing;

struct PathCase {
  const char* name;
  const char* path;   // the scene's "path" array
  double height_m;
  double speed;       // m/s; 0: the set's free walk
};

const PathCase kCases[] = {
    {"corner90_slow", R"([{"x": 0, "z": 0}, {"x": 5, "z": 0, "radius": 1}, {"x": 5, "z": 5}])", 1.75, 0.8},
    {"corner90_free", R"([{"x": 0, "z": 0}, {"x": 5, "z": 0, "radius": 1}, {"x": 5, "z": 5}])", 1.75, 0},
    {"corner90_fast", R"([{"x": 0, "z": 0}, {"x": 5, "z": 0, "radius": 1}, {"x": 5, "z": 5}])", 1.75, 1.8},
    {"corner90_left_child", R"([{"x": 0, "z": 0}, {"x": 4, "z": 0, "radius": 1}, {"x": 4, "z": -4}])", 1.2, 0},
    {"corner90_tall", R"([{"x": 0, "z": 0}, {"x": 5, "z": 0, "radius": 1}, {"x": 5, "z": 5}])", 1.95, 0},
    {"uturn", R"([{"x": 0, "z": 0}, {"x": 4, "z": 0, "radius": 1}, {"x": 4, "z": 2, "radius": 1}, {"x": 0, "z": 2}])",
     1.75, 0},
    {"s_curve", R"([{"x": 0, "z": 0}, {"x": 3, "z": 0, "radius": 1.5}, {"x": 5, "z": 2, "radius": 1.5}, {"x": 8, "z": 2}])",
     1.75, 0},
    {"default_radii", R"([{"x": 0, "z": 0}, {"x": 3, "z": 1}, {"x": 6, "z": -1}, {"x": 9, "z": 0}])", 1.75, 0},
    // A square of side 4 with every corner rounded by 2 m is a circle of 2 m radius about (0, 2).
    {"circle_right", R"([{"x": 0, "z": 0}, {"x": 2, "z": 0, "radius": 2}, {"x": 2, "z": 4, "radius": 2},
                         {"x": -2, "z": 4, "radius": 2}, {"x": -2, "z": 0, "radius": 2}, {"x": 0, "z": 0}])", 1.75, 0},
    {"circle_left", R"([{"x": 0, "z": 0}, {"x": 2, "z": 0, "radius": 2}, {"x": 2, "z": -4, "radius": 2},
                        {"x": -2, "z": -4, "radius": 2}, {"x": -2, "z": 0, "radius": 2}, {"x": 0, "z": 0}])", 1.2, 0},
    {"circle_right_tall", R"([{"x": 0, "z": 0}, {"x": 2, "z": 0, "radius": 2}, {"x": 2, "z": 4, "radius": 2},
                         {"x": -2, "z": 4, "radius": 2}, {"x": -2, "z": 0, "radius": 2}, {"x": 0, "z": 0}])", 1.95, 0},
};

class PathWalk : public ::testing::TestWithParam<PathCase> {};

// The way the pelvis faces at a frame, from its hip joint centres (the right hip to the right of the left).
double pelvis_heading(const ft::Frame3d& f) {
  const ft::P3 right = f.points[ft::point_index("R_hip")] - f.points[ft::point_index("L_hip")];
  return std::atan2(-right.x, right.z);
}

// The arc length of the path's point nearest (x, z), to a centimetre.
double nearest_arc_length(const world::Path& path, double x, double z) {
  double best = 0, best_distance = 1e9;
  for (double s = 0; s <= path.length_m(); s += 0.01) {
    const world::PathPoint p = path.at(s);
    const double d = std::hypot(p.x_m - x, p.z_m - z);
    if (d < best_distance) {
      best_distance = d;
      best = s;
    }
  }
  return best;
}

TEST_P(PathWalk, FollowsThePathWithoutSlidingAndEndsAtItsEnd) {
  const PathCase& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("fuzzygait_path_" + std::string(c.name) + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scene = R"({"segments": [{"type": "flat", "length": 1}], "path": )" + std::string(c.path) + "}";
  std::ofstream(dir / "scene.json") << scene;
  const auto description = world::read_scene_json(scene, "scene.json");
  ASSERT_TRUE(description.ok()) << to_string(description.errors());
  const auto terrain = world::Terrain::build(*description);
  ASSERT_TRUE(terrain.ok()) << to_string(terrain.errors());
  const world::Path& path = *terrain->path();

  std::string arguments = "walk --scene " + (dir / "scene.json").string() + " --height " + std::to_string(c.height_m);
  if (c.speed > 0) arguments += " --speed " + std::to_string(c.speed);
  const auto result = ft::run_cli(arguments + " --out " + (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const ft::Motion3d m = ft::read_motion3d((dir / "out" / "motion3d.csv").string());
  const ft::Ground g = ft::read_ground_obj((dir / "out" / "ground.obj").string());
  fs::remove_all(dir);
  ASSERT_EQ(m.problem, "");
  ASSERT_EQ(g.problem, "");
  ASSERT_GT(m.frames.size(), 100u);

  const ft::Checks3d k = ft::check_files_3d(m, g);
  double worst_off_path = 0;
  for (const auto& f : m.frames) {
    const ft::P3 pelvis = f.points[ft::point_index("pelvis")];
    worst_off_path = std::max(worst_off_path, path.distance_to(pelvis.x, pelvis.z));
  }
  const ft::P3 end = m.frames.back().points[ft::point_index("pelvis")];
  const auto& last = path.waypoints().back();
  const double end_miss = std::hypot(end.x - last.x_m, end.z - last.z_m);
  // On the corners' arcs the shoulders face farther into the turn than the pelvis: the trunk leads.
  double lead_sum = 0;
  int lead_frames = 0;
  for (std::size_t i = 60; i < m.frames.size(); ++i) {
    const auto& f = m.frames[i];
    const ft::P3 pelvis = f.points[ft::point_index("pelvis")];
    const double s = nearest_arc_length(path, pelvis.x, pelvis.z);
    const auto pieces = path.pieces();
    const auto piece = std::find_if(pieces.rbegin(), pieces.rend(), [s](const auto& p) { return p.s_begin <= s; });
    if (piece == pieces.rend() || piece->curvature == 0.0) continue;
    const ft::P3 across = f.points[ft::point_index("R_shoulder")] - f.points[ft::point_index("L_shoulder")];
    const double lead = std::remainder(std::atan2(-across.x, across.z) - pelvis_heading(f), 2 * M_PI);
    lead_sum += (piece->curvature > 0 ? lead : -lead) * 180 / M_PI;
    ++lead_frames;
  }
  const double trunk_lead_deg = lead_frames ? lead_sum / lead_frames : 0.0;

  // The pelvis faces along the path where it is (its own turn in the stride, a few degrees, aside), from
  // the second step on (the first eases in from standing).
  double heading_error = 0;
  for (std::size_t i = 60; i < m.frames.size(); ++i) {
    const ft::P3 pelvis = m.frames[i].points[ft::point_index("pelvis")];
    const world::PathPoint along = path.at(nearest_arc_length(path, pelvis.x, pelvis.z));
    const double error =
        std::remainder(pelvis_heading(m.frames[i]) - std::atan2(along.sin_heading, along.cos_heading), 2 * M_PI);
    heading_error = std::max(heading_error, std::abs(error) * 180 / M_PI);
  }
  std::printf("path %s: %.1f m, slide %.2f mm, turn %.3f deg, depth %.2f mm, float %.2f mm, clearance %.1f mm, "
              "to other leg %.1f mm, pelvis off the path %.1f cm, end %.1f cm away, pelvis heading off the path's %.1f deg, trunk lead %.1f deg, %d swings\n",
              c.name, path.length_m(), k.max_planted_slide_m * 1e3, k.max_planted_turn_deg, k.max_depth_m * 1e3,
              k.max_support_float_m * 1e3, k.min_swing_clearance_m * 1e3, k.min_swing_to_other_leg_m * 1e3,
              worst_off_path * 100, end_miss * 100, heading_error, trunk_lead_deg, k.swings);
  EXPECT_EQ(k.uncovered, 0);
  EXPECT_LE(k.max_planted_slide_m, 0.005);
  EXPECT_LE(k.max_planted_turn_deg, 0.5);
  EXPECT_LE(k.max_depth_m, 0.005);
  EXPECT_LE(k.max_support_float_m, 0.010);
  EXPECT_GE(k.min_swing_clearance_m, 0.005);
  EXPECT_GE(k.min_swing_to_other_leg_m, 0.02);
  EXPECT_GE(k.swings, 4);
  EXPECT_LE(worst_off_path, 0.10);
  EXPECT_LE(end_miss, 0.10);
  EXPECT_LE(heading_error, 10.0);
  EXPECT_GT(lead_frames, 30);
  EXPECT_GT(trunk_lead_deg, 2.0);
  EXPECT_LT(trunk_lead_deg, 20.0);  // a little: people turn the head more than the trunk
}

std::string case_name(const ::testing::TestParamInfo<PathCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Paths, PathWalk, ::testing::ValuesIn(kCases), case_name);

}  // namespace
}  // namespace fuzzygait
