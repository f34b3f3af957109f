// The viewer's model, headless: tuning a membership function changes the walk, and the saved FLL reads
// back to the same controller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/world/scene.hpp"
#include "viewer_model.hpp"

namespace fuzzygait::viewer {
namespace {

namespace fs = std::filesystem;

ViewerModel default_model(WalkChoice walk = {}) {
  auto controllers = read_controller_descriptions("default");
  if (!controllers) throw std::runtime_error(to_string(controllers.errors()));
  walk.steps = 6;
  auto model = ViewerModel::create(std::move(controllers).value(), walk);
  if (!model) throw std::runtime_error(to_string(model.errors()));
  return std::move(model).value();
}

double max_knee_difference(const motion::Clip& a, const motion::Clip& b) {
  double worst = 0.0;
  const std::size_t n = std::min(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int side : {motion::kLeft, motion::kRight})
      worst = std::max(worst, std::abs(a.frames[i].legs[side].knee_deg - b.frames[i].legs[side].knee_deg));
  return worst;
}

TEST(ViewerModel, WalksWithTheDefaultControllers) {
  const auto model = default_model();
  ASSERT_GT(model.clip().frames.size(), 60u);
  EXPECT_EQ(model.footstep_targets().size(), model.clip().frames.size());
  EXPECT_GT(model.clip().frames.back().root.x, model.clip().frames.front().root.x + 1.0);
  EXPECT_GE(model.terrain_vertices().size(), 2u);
}

double max_angle_difference(const motion::Clip& a, const motion::Clip& b) {
  double worst = 0.0;
  const std::size_t n = std::min(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int side : {motion::kLeft, motion::kRight}) {
      const auto &p = a.frames[i].legs[side], &q = b.frames[i].legs[side];
      worst = std::max({worst, std::abs(p.hip_deg - q.hip_deg), std::abs(p.knee_deg - q.knee_deg),
                        std::abs(p.ankle_deg - q.ankle_deg)});
    }
  return worst;
}

// The viewer shows the frames the command line writes: the walk sampled by gait::simulate_walk with the same
// body, settings and terrain, frame for frame and bit for bit.
TEST(ViewerModel, ShowsTheFramesTheCommandLineWrites) {
  const auto model = default_model();
  // The set as `fuzzygait walk` loads it: its style controller (style.fll) included.
  auto set = gait::ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  world::SceneDescription scene;  // the viewer's flat ground
  scene.segments = {world::flat_segment(2.0), world::flat_segment(1000.0)};
  auto terrain = world::Terrain::build(scene);
  ASSERT_TRUE(terrain.ok());
  gait::WalkSettings settings;
  settings.body = body::build_segments_from_height(WalkChoice{}.height_m).value();
  auto gait = gait::Gait::build(settings, *terrain, *set);
  ASSERT_TRUE(gait.ok());
  gait::WalkRun run;
  run.steps = 6;
  const auto expected = gait::simulate_walk(*gait, run).clip;
  const auto& shown = model.clip();
  ASSERT_GT(shown.frames.size(), 60u);
  ASSERT_LE(shown.frames.size(), expected.frames.size());
  for (std::size_t i = 0; i < shown.frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    ASSERT_EQ(shown.frames[i].time_s, expected.frames[i].time_s);
    ASSERT_EQ(shown.frames[i].root.x, expected.frames[i].root.x);
    for (int side : {motion::kLeft, motion::kRight}) {
      const auto &p = shown.frames[i].legs[side], &q = expected.frames[i].legs[side];
      ASSERT_EQ(p.hip_deg, q.hip_deg);
      ASSERT_EQ(p.knee_deg, q.knee_deg);
      ASSERT_EQ(p.ankle_deg, q.ankle_deg);
    }
  }
  // The 3D view's body is the one motion3d.csv holds (gait::build_body3d is causal, so the longer clip's
  // first frames are the shown clip's), and its ground the one ground.obj holds.
  const auto body3d = gait::build_body3d(expected, set->frontal(), gait::body3d_settings_for(*gait));
  const auto expected3d = motion::motion3d_of(expected, body3d);
  const auto& shown3d = model.motion3d();
  ASSERT_EQ(shown3d.points.size(), shown.frames.size());
  for (std::size_t i = 0; i < shown3d.points.size(); ++i) {
    SCOPED_TRACE("3D frame " + std::to_string(i));
    ASSERT_EQ(shown3d.time_s[i], expected3d.time_s[i]);
    ASSERT_EQ(shown3d.contacts[i], expected3d.contacts[i]);
    for (std::size_t k = 0; k < motion::kBodyPoints3d; ++k) {
      ASSERT_EQ(shown3d.points[i][k].x, expected3d.points[i][k].x);
      ASSERT_EQ(shown3d.points[i][k].y, expected3d.points[i][k].y);
      ASSERT_EQ(shown3d.points[i][k].z, expected3d.points[i][k].z);
    }
  }
  const auto ground = motion::ground_mesh(model.terrain_vertices(), 1.0);
  ASSERT_EQ(model.ground().vertices.size(), ground.vertices.size());
  EXPECT_EQ(model.ground().triangles, ground.triangles);
  EXPECT_LT(model.ground().vertices.front().x, shown3d.points.front()[0].x);
  EXPECT_GT(model.ground().vertices.back().x, shown3d.points.back()[0].x);
}

// A scene with a path (--scene): the walk goes to the path's end, over level ground under it, and the 3D
// view has the path to draw.
TEST(ViewerModel, ASceneWithAPathIsWalkedToItsEnd) {
  WalkChoice walk;
  walk.terrain.kind = TerrainKind::kScene;
  world::SceneDescription scene;
  scene.segments = {world::flat_segment(1.0)};
  scene.path = {{0, 0, 0}, {4, 0, 1}, {4, 3, 0}};
  walk.terrain.scene = scene;
  walk.terrain.scene_name = "corner.json";
  const auto model = default_model(walk);
  const auto& points = model.motion3d().points;
  ASSERT_GT(points.size(), 100u);
  // The path is 4 + 3 - 2 + pi / 2 m long: the clip ends as the pelvis reaches (4, 3).
  EXPECT_NEAR(points.back()[0].x, 4.0, 0.1);
  EXPECT_NEAR(points.back()[0].z, 3.0, 0.1);
  EXPECT_EQ(model.clip().frames.size(), points.size());
  EXPECT_EQ(model.footstep_targets().size(), points.size());
  ASSERT_EQ(model.ground().triangles.size(), 2u);  // level ground under it
  for (const auto& v : model.ground().vertices) EXPECT_EQ(v.y, 0.0);
  ASSERT_FALSE(model.path_line().empty());
  EXPECT_NEAR(model.path_line().back().x, 4.0, 1e-9);
  EXPECT_NEAR(model.path_line().back().z, 3.0, 1e-9);
  EXPECT_TRUE(default_model().path_line().empty());
}

TEST(ViewerModel, TuningAMembershipFunctionChangesTheWalk) {
  auto model = default_model();
  const motion::Clip before = model.clip();
  // knee_reach (terminal swing: the knee extends to contact): its input term "center" begins later along
  // the move, as dragging its left point would do; the knee's timing into contact changes.
  const auto id = gait::ControllerId::kKneeReach;
  const auto& terms = model.controllers().engines[static_cast<std::size_t>(id)].inputs[0].terms;
  std::size_t end = terms.size();
  for (std::size_t t = 0; t < terms.size(); ++t)
    if (terms[t].name == "center") end = t;
  ASSERT_LT(end, terms.size());
  const double was = terms[end].parameters[0];
  ASSERT_TRUE(model.set_term_parameter(id, false, end, 0, was + 0.2));
  EXPECT_DOUBLE_EQ(model.controllers().engines[static_cast<std::size_t>(id)].inputs[0].terms[end].parameters[0],
                   was + 0.2);
  ASSERT_TRUE(model.rebuild().empty()) << to_string(model.problems());
  const double changed = max_angle_difference(before, model.clip());
  std::printf("largest joint-angle change after the edit: %.2f deg\n", changed);
  EXPECT_GT(changed, 2.0);
  // Undoing the edit gives the first walk back exactly.
  ASSERT_TRUE(model.set_term_parameter(id, false, end, 0, was));
  ASSERT_TRUE(model.rebuild().empty());
  EXPECT_EQ(max_angle_difference(before, model.clip()), 0.0);
}

TEST(ViewerModel, SavedControllersReadBackToTheSameControllers) {
  auto model = default_model();
  ASSERT_TRUE(model.set_term_parameter(gait::ControllerId::kHipSwing, false, 0, 0, -0.8765432101234));
  ASSERT_TRUE(model.rebuild().empty()) << to_string(model.problems());
  const auto folder = fs::temp_directory_path() / "fuzzygait_test_viewer_saved";
  fs::remove_all(folder);
  ASSERT_EQ(model.save_controllers(folder), "");
  auto again = read_controller_descriptions(folder.string());
  ASSERT_TRUE(again.ok()) << to_string(again.errors());
  for (std::size_t k = 0; k < gait::kControllerCount; ++k)
    EXPECT_EQ(fuzzy::write_fll(again->engines[k]), fuzzy::write_fll(model.controllers().engines[k])) << k;
  EXPECT_EQ(again->engines[0].inputs[0].terms[0].parameters[0], -0.8765432101234);
  // And the saved folder walks the same walk.
  auto reloaded = ViewerModel::create(std::move(again).value(), model.walk_choice());
  ASSERT_TRUE(reloaded.ok()) << to_string(reloaded.errors());
  EXPECT_EQ(max_knee_difference(model.clip(), reloaded->clip()), 0.0);
  fs::remove_all(folder);
}

TEST(ViewerModel, ABrokenEditKeepsTheLastGoodWalk) {
  auto model = default_model();
  const auto frames = model.clip().frames.size();
  auto& output = model.controllers().engines[0].outputs[0];
  output.terms.clear();  // no output terms: the set cannot give a speed
  EXPECT_FALSE(model.rebuild().empty());
  EXPECT_EQ(model.clip().frames.size(), frames);
}

TEST(ViewerModel, TerrainAndBodyChoicesReachTheWalk) {
  WalkChoice walk;
  walk.terrain.kind = TerrainKind::kStairs;
  walk.terrain.rise_m = 0.16;
  walk.height_m = 1.5;
  auto model = default_model(walk);
  double highest = -1;
  for (Vec2 v : model.terrain_vertices()) highest = std::max(highest, v.y);
  EXPECT_GT(highest, 0.15);
  EXPECT_NEAR(model.clip().body.leg_length_m(), 1.5 * 0.53, 0.05);
}

// A speed asked for in the viewer reaches the walk: faster, longer steps (the set's style chooses them).
TEST(ViewerModel, TheSpeedChoiceReachesTheWalk) {
  WalkChoice slow, fast;
  slow.speed_m_per_s = 0.7;
  fast.speed_m_per_s = 1.6;
  const auto a = default_model(slow), b = default_model(fast);
  const auto progress = [](const motion::Clip& c) { return c.frames.back().root.x - c.frames.front().root.x; };
  const auto duration = [](const motion::Clip& c) { return c.frames.back().time_s - c.frames.front().time_s; };
  EXPECT_GT(progress(b.clip()) / duration(b.clip()), 1.6 * progress(a.clip()) / duration(a.clip()));
  EXPECT_GT(progress(b.clip()), progress(a.clip()));  // the same six steps, each longer
}

TEST(ViewerModel, PlaybackLoopsStepsAndSeeks) {
  auto model = default_model();
  const double duration = model.clip().frames.back().time_s;
  model.advance(duration + 0.5);
  EXPECT_NEAR(model.time_s(), 0.5, 1e-9);
  model.step_frames(3);
  EXPECT_FALSE(model.playing);
  EXPECT_EQ(model.current_frame(), 33u);
  model.seek_frame(100000);
  EXPECT_EQ(model.current_frame(), model.clip().frames.size() - 1);
  model.step_frames(-100000);
  EXPECT_EQ(model.current_frame(), 0u);
}

TEST(ViewerModel, UnknownControllerSetIsReported) {
  const auto result = read_controller_descriptions("/nonexistent/controllers");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(to_string(result.errors()).find("not a built-in controller set"), std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::viewer
