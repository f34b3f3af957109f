// The example scenes in tests/world/scenes/ (also usable by other layers' tests through source_dir()).
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "support/paths.hpp"

namespace fuzzygait::world {
namespace {

Terrain load(const char* name) {
  const auto scene = read_scene_file(testing::source_dir() / "tests" / "world" / "scenes" / name);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : to_string(scene.errors()));
  const auto terrain = Terrain::build(scene.ok() ? *scene : SceneDescription{});
  EXPECT_TRUE(terrain.ok());
  return terrain.ok() ? *terrain : Terrain();
}

TEST(ExampleScenes, CrossSlopeSceneTiltsItsStairsAndRamp) {
  const Terrain t = load("cross_slope.json");
  EXPECT_EQ(t.cross_slope_deg(), 8.0);
  EXPECT_NEAR(t.height_at(2.0 + 4 * 0.28 - 0.01), 4 * 0.17, 1e-12);
}

TEST(ExampleScenes, PathSceneTurnsTwoCornersOverLevelGround) {
  const Terrain t = load("path_corners.json");
  ASSERT_NE(t.path(), nullptr);
  EXPECT_EQ(t.path()->waypoints().size(), 4u);
  EXPECT_EQ(t.path()->smallest_radius_m(), 1.0);
  // Legs of 5, 4 and 4 m, each corner a quarter turn: its arc replaces 2 r of straight by r pi / 2.
  EXPECT_NEAR(t.path()->length_m(), 13.0 - 2 * (1.5 + 1.0) + 0.5 * M_PI * (1.5 + 1.0), 1e-12);
  EXPECT_EQ(t.height_at(20.0), 0.0);
}

TEST(ExampleScenes, MixedSceneClimbsAndDescends) {
  const Terrain t = load("mixed.json");
  const double slope_top = 4.0 * std::tan(degrees_to_radians(6.0));
  const double landing = slope_top + 6 * 0.16;
  EXPECT_NEAR(t.height_at(7.0), slope_top, 1e-12);
  EXPECT_NEAR(t.height_at(8.5 + 6 * 0.29 + 1.0), landing, 1e-12);
  EXPECT_NEAR(t.height_at(1e3), landing - 6 * 0.17 - 3.0 * std::tan(degrees_to_radians(10.0)), 1e-12);
  EXPECT_NEAR(t.scene_end_x(), 3 + 4 + 1.5 + 6 * 0.29 + 2 + 6 * 0.28 + 3 + 2, 1e-12);
  int treads = 0;
  for (const auto& f : t.features()) treads += f.type == FeatureType::kTread;
  EXPECT_EQ(treads, 12);
}

TEST(ExampleScenes, StairsUpThenDownReturnToTheGround) {
  const Terrain t = load("stairs_up_then_down.json");
  EXPECT_NEAR(t.height_at(2.0 + 8 * 0.28 + 0.6), 8 * 0.18, 1e-12);
  EXPECT_NEAR(t.height_at(100.0), 0.0, 1e-12);
}

TEST(ExampleScenes, HillsAreSlopesOnly) {
  const Terrain t = load("hills.json");
  for (const auto& f : t.features()) EXPECT_NE(f.type, FeatureType::kTread);
  EXPECT_NEAR(t.surface_angle_at(3.0), degrees_to_radians(15.0), 1e-15);
  EXPECT_NEAR(t.surface_angle_at(6.0), degrees_to_radians(-15.0), 1e-15);
  EXPECT_NEAR(t.height_at(8.0), 0.0, 1e-12);  // up 3 m at 15 degrees, down 3 m at 15 degrees
}

}  // namespace
}  // namespace fuzzygait::world
