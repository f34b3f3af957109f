// The walk as motion3d.csv and ground.obj give it, judged from those two files alone the way an outside
// reader would (tests/support/files3d.hpp): planted feet neither slide nor turn, no point of the body is in
// the ground, supporting soles are on it, the swinging foot clears it and keeps off the other leg. Over six
// bodies on level ground, slopes, stairs up and down, a mixed scene and ground tilted 5 and 10 degrees across
// (alone, under stairs and under a slope); and the 3D points agree with
// motion.csv's sagittal ones.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "support/files3d.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

namespace ft = fuzzygait::testing;

struct Files3d {
  WalkResult walk;
  ft::Motion3d motion;
  ft::Ground ground;
};

// A walk of the default set written as `fuzzygait walk` writes it: the 3D body with the set's frontal motion
// (frontal = false: the sagittal body, every new degree at zero).
Files3d walk_to_files(const body::SegmentLengths& body, const world::SceneDescription& scene, int steps = 12,
                      bool frontal = true) {
  Files3d out;
  auto terrain = world::Terrain::build(scene);
  EXPECT_TRUE(terrain.ok()) << to_string(terrain.errors());
  WalkSettings settings;
  settings.body = body;
  auto gait = Gait::build(settings, terrain.value(), builtin_set("default"));
  EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
  out.walk = simulate_walk(gait.value(), {steps, 60.0, {}});
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fuzzygait_3d_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const auto profile = terrain->vertices_between(out.walk.min_x - 0.5, out.walk.max_x + 0.5);
  const auto& set = builtin_set("default");
  const auto body3d = build_body3d(out.walk.clip, frontal ? set.frontal() : nullptr, body3d_settings_for(gait.value()));
  EXPECT_EQ(motion::write_motion3d_csv(dir / "motion3d.csv", out.walk.clip, body3d), "");
  EXPECT_EQ(motion::write_ground_obj(dir / "ground.obj", profile, 1.0, terrain->cross_slope_deg()), "");
  out.motion = ft::read_motion3d((dir / "motion3d.csv").string());
  out.ground = ft::read_ground_obj((dir / "ground.obj").string());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(out.motion.problem, "");
  EXPECT_EQ(out.ground.problem, "");
  return out;
}

struct Case3d {
  const char* body;
  const char* terrain;
};

body::SegmentLengths body_named(const std::string& name) {
  auto odd = [](double thigh, double shank, double foot) {
    return body::build_segments_from_lengths(thigh, shank, foot).value();
  };
  if (name == "child_1_20") return body::from_height(1.20);
  if (name == "adult_1_50") return body::from_height(1.50);
  if (name == "tall_1_95") return body::from_height(1.95);
  if (name == "long_thighs") return odd(0.50, 0.36, 0.26);
  if (name == "long_shanks") return odd(0.36, 0.50, 0.26);
  return body::from_height(1.75);
}

// "cross:D" level ground tilted D degrees across, "cross:D:SPEC" the terrain spec tilted so; "mixed" the mixed
// scene; else a terrain spec.
world::SceneDescription scene_named(const std::string& name) {
  if (name.rfind("cross:", 0) == 0) {
    const auto second = name.find(':', 6);
    world::SceneDescription scene = spec(second == std::string::npos ? "flat" : name.substr(second + 1));
    scene.cross_slope_deg = std::stod(name.substr(6, second - 6));
    return scene;
  }
  if (name == "mixed" || name == "cross_slope") {
    auto mixed = world::read_scene_file(fuzzygait::testing::source_dir() / ("tests/world/scenes/" + name + ".json"));
    EXPECT_TRUE(mixed.ok());
    return mixed.ok() ? mixed.value() : world::SceneDescription{};
  }
  return spec(name);
}

std::vector<Case3d> cases() {
  std::vector<Case3d> all;
  for (const char* b : {"child_1_20", "adult_1_50", "adult_1_75", "tall_1_95", "long_thighs", "long_shanks"})
    for (const char* t : {"flat", "slope:8", "slope:-8", "slope:15", "stairs:0.17:0.28:5", "stairs:-0.17:0.28:5",
                          "mixed", "cross:5", "cross:10", "cross:-10", "cross:10:stairs:0.17:0.28:5",
                          "cross:-5:slope:8", "cross_slope"})
      all.push_back({b, t});
  return all;
}

class Walk3dFiles : public ::testing::TestWithParam<Case3d> {};

TEST_P(Walk3dFiles, PhysicsHoldsFromTheFilesAlone) {
  const auto& p = GetParam();
  const Files3d f = walk_to_files(body_named(p.body), scene_named(p.terrain), 14);
  ASSERT_GT(f.motion.frames.size(), 100u);
  const ft::Checks3d k = ft::check_files_3d(f.motion, f.ground);
  std::printf("3d %s %s: slide %.2f mm, turn %.3f deg, depth %.2f mm, float %.2f mm, clearance %.1f mm, "
              "to other leg %.1f mm, %d swings\n",
              p.body, p.terrain, k.max_planted_slide_m * 1e3, k.max_planted_turn_deg, k.max_depth_m * 1e3,
              k.max_support_float_m * 1e3, k.min_swing_clearance_m * 1e3, k.min_swing_to_other_leg_m * 1e3, k.swings);
  EXPECT_EQ(k.uncovered, 0);  // the ground covers every point of the body
  EXPECT_LE(k.max_planted_slide_m, 0.005);
  EXPECT_LE(k.max_planted_turn_deg, 0.5);
  EXPECT_LE(k.max_depth_m, 0.005);
  EXPECT_LE(k.max_support_float_m, 0.010);
  EXPECT_GE(k.min_swing_clearance_m, 0.005);
  EXPECT_GE(k.min_swing_to_other_leg_m, 0.02);
  EXPECT_GE(k.swings, 12);  // 14 steps: every swing but the first from standing and the last cut off
}

std::string case_name(const ::testing::TestParamInfo<Case3d>& info) {
  std::string name = std::string(info.param.body) + "_" + info.param.terrain;
  for (char& ch : name) {
    if (ch == ':' || ch == '.') ch = '_';
    if (ch == '-') ch = 'm';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(BodiesTerrains, Walk3dFiles, ::testing::ValuesIn(cases()), case_name);

// With every new degree of freedom at zero the 3D points are motion.csv's: each leg's points in its own
// sagittal plane, half the hip width to the side of the pelvis (the left at -z), the pelvis on the midline.
TEST(Walk3dFiles, LegPointsAreTheSagittalOnesBesideThePelvis) {
  const body::SegmentLengths body = body::from_height(1.75);
  const Files3d f = walk_to_files(body, spec("stairs:0.17:0.28:5"), 12, false);
  const auto& clip = f.walk.clip;
  ASSERT_EQ(f.motion.frames.size(), clip.frames.size());
  const double half_hip = 0.5 * 0.17 * body.leg_length_m();
  const char* names[6] = {"hip", "knee", "ankle", "heel", "ball", "toe"};
  for (std::size_t i = 0; i < clip.frames.size(); ++i) {
    const auto& frame = clip.frames[i];
    const auto& row = f.motion.frames[i];
    EXPECT_NEAR(row.points[0].x, frame.root.x, 2e-6);
    EXPECT_NEAR(row.points[0].y, frame.root.y, 2e-6);
    EXPECT_NEAR(row.points[0].z, 0.0, 1e-12);
    for (int side = 0; side < 2; ++side) {
      const auto& leg = frame.legs[side];
      const Vec2 sagittal[6] = {leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe};
      for (int p = 0; p < 6; ++p) {
        const auto q = row.points[ft::point_index(std::string(side == 0 ? "L_" : "R_") + names[p])];
        EXPECT_NEAR(q.x, sagittal[p].x, 2e-6) << names[p] << " frame " << i;
        EXPECT_NEAR(q.y, sagittal[p].y, 2e-6) << names[p] << " frame " << i;
        EXPECT_NEAR(q.z, side == 0 ? -half_hip : half_hip, 2e-6) << names[p] << " frame " << i;
      }
      EXPECT_EQ(row.contact[side], leg.contact);
    }
  }
}

// The frontal motion changes the legs' angles only as the 3D geometry needs: each knee within 5 degrees of the
// sagittal walk's (motion.csv) on every frame.
TEST(Walk3dFiles, KneesStayNearTheSagittalWalks) {
  const Files3d f = walk_to_files(body::from_height(1.75), spec("flat"), 14);
  double worst = 0.0;
  for (std::size_t i = 0; i < f.motion.frames.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const std::string s = side == 0 ? "L_" : "R_";
      const auto& row = f.motion.frames[i];
      const auto thigh = row.points[ft::point_index(s + "knee")] - row.points[ft::point_index(s + "hip")];
      const auto shank = row.points[ft::point_index(s + "ankle")] - row.points[ft::point_index(s + "knee")];
      const double knee =
          std::acos(std::clamp(ft::dot(thigh, shank) / (ft::norm(thigh) * ft::norm(shank)), -1.0, 1.0)) * 180.0 / M_PI;
      worst = std::max(worst, std::abs(knee - f.walk.clip.frames[i].legs[side].knee_deg));
    }
  }
  std::printf("3d knees: at most %.2f deg from the sagittal walk's\n", worst);
  EXPECT_LE(worst, 5.0);
}

// Across a cross slope the pelvis stays level (its obliquity is the walk's own, not the ground's) and lower
// by about the downhill foot's drop, the legs taking up the difference; the feet stand on their lines.
TEST(Walk3dFiles, PelvisStaysLevelAcrossACrossSlope) {
  const auto body = body::from_height(1.75);
  const Files3d flat = walk_to_files(body, spec("flat"), 14);
  world::SceneDescription tilted = spec("flat");
  tilted.cross_slope_deg = 10.0;
  const Files3d cross = walk_to_files(body, tilted, 14);
  ASSERT_EQ(flat.motion.frames.size(), cross.motion.frames.size());
  double worst_obliquity = 0.0, mean_drop = 0.0;
  const std::size_t from = flat.motion.frames.size() / 3;
  for (std::size_t i = from; i < flat.motion.frames.size(); ++i) {
    const double a = ft::frontal_angles(flat.motion.frames[i]).obliquity_left;
    const double b = ft::frontal_angles(cross.motion.frames[i]).obliquity_left;
    worst_obliquity = std::max(worst_obliquity, std::abs(a - b));
    mean_drop += flat.motion.frames[i].points[0].y - cross.motion.frames[i].points[0].y;
  }
  mean_drop /= static_cast<double>(flat.motion.frames.size() - from);
  const double downhill = 0.5 * 0.13 * body.leg_length_m() * std::tan(degrees_to_radians(10.0));
  std::printf("3d cross slope 10 deg: obliquity within %.3f deg of level ground's, pelvis %.1f mm lower (the "
              "downhill foot's line %.1f mm)\n",
              worst_obliquity, 1e3 * mean_drop, 1e3 * downhill);
  EXPECT_LE(worst_obliquity, 0.5);
  EXPECT_GT(mean_drop, 0.5 * downhill);
  EXPECT_LT(mean_drop, 2.0 * downhill);
}

// The upper body stands over the pelvis and the arms swing opposite the legs: a wrist is ahead of the
// shoulder while the same side's foot is behind the hip.
TEST(Walk3dFiles, UpperBodyOverThePelvisAndArmsSwingOppositeTheLegs) {
  const Files3d f = walk_to_files(body::from_height(1.75), spec("flat"));
  double product = 0.0, wrist2 = 0.0, ankle2 = 0.0;
  for (const auto& row : f.motion.frames) {
    const auto at = [&row](const char* name) { return row.points[ft::point_index(name)]; };
    EXPECT_LT(at("pelvis").y, at("chest").y);
    EXPECT_LT(at("chest").y, at("neck").y);
    EXPECT_LT(at("neck").y, at("head").y);
    EXPECT_LT(at("L_shoulder").z, 0.0);
    EXPECT_GT(at("R_shoulder").z, 0.0);
    const double wrist = at("L_wrist").x - at("L_shoulder").x, ankle = at("L_ankle").x - at("L_hip").x;
    product += wrist * ankle;
    wrist2 += wrist * wrist;
    ankle2 += ankle * ankle;
  }
  EXPECT_LT(product / std::sqrt(wrist2 * ankle2), -0.5);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
