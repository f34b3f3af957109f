#include "fuzzygait/world/terrain_spec.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

std::string error_of(std::string_view spec) {
  const auto scene = parse_terrain_spec(spec);
  EXPECT_FALSE(scene.ok()) << spec;
  if (scene.ok()) return {};
  EXPECT_EQ(scene.errors().size(), 1u);
  return scene.errors()[0].message;
}

TEST(TerrainSpec, FlatIsLevelGround) {
  const auto scene = parse_terrain_spec("flat");
  ASSERT_TRUE(scene.ok());
  EXPECT_TRUE(scene->segments.empty());
}

TEST(TerrainSpec, SlopeIsTwoMetresFlatThenALongSlope) {
  for (const auto& [spec, degrees] : {std::pair{"slope:8", 8.0}, {"slope:-5.5", -5.5}, {"slope:+12", 12.0}}) {
    const auto scene = parse_terrain_spec(spec);
    ASSERT_TRUE(scene.ok()) << spec;
    ASSERT_EQ(scene->segments.size(), 2u);
    EXPECT_EQ(scene->segments[0].type, SegmentType::kFlat);
    EXPECT_EQ(scene->segments[0].length_m, 2.0);
    EXPECT_EQ(scene->segments[1].type, SegmentType::kSlope);
    EXPECT_EQ(scene->segments[1].slope_deg, degrees);
    EXPECT_EQ(scene->segments[1].length_m, 1000.0);
  }
}

TEST(TerrainSpec, StairsAreTwoMetresFlatThenTheFlight) {
  const auto scene = parse_terrain_spec("stairs:-0.17:0.28:12");
  ASSERT_TRUE(scene.ok());
  ASSERT_EQ(scene->segments.size(), 2u);
  EXPECT_EQ(scene->segments[1].type, SegmentType::kStairs);
  EXPECT_EQ(scene->segments[1].rise_m, -0.17);
  EXPECT_EQ(scene->segments[1].run_m, 0.28);
  EXPECT_EQ(scene->segments[1].count, 12);
  const auto terrain = Terrain::build(*scene);
  ASSERT_TRUE(terrain.ok());
  EXPECT_NEAR(terrain->height_at(10.0), -0.17 * 12, 1e-12);
}

TEST(TerrainSpec, MalformedSpecsSayWhatWasExpected) {
  EXPECT_EQ(error_of(""), "terrain \"\": empty; expected flat, slope:DEG or stairs:RISE:RUN:COUNT");
  EXPECT_EQ(error_of("hill"),
            "terrain \"hill\": unknown terrain \"hill\"; expected flat, slope:DEG or "
            "stairs:RISE:RUN:COUNT");
  EXPECT_EQ(error_of("flat:2"),
            "terrain \"flat:2\": flat takes no values; expected flat, slope:DEG or "
            "stairs:RISE:RUN:COUNT");
  EXPECT_EQ(error_of("slope"),
            "terrain \"slope\": expected slope:DEG, e.g. slope:8 (uphill) or slope:-5 (downhill)");
  EXPECT_EQ(error_of("slope:abc"), "terrain \"slope:abc\": DEG must be a number of degrees, got \"abc\"");
  EXPECT_EQ(error_of("slope:"), "terrain \"slope:\": DEG must be a number of degrees, got \"\"");
  EXPECT_EQ(error_of("slope:8:2"),
            "terrain \"slope:8:2\": expected slope:DEG, e.g. slope:8 (uphill) or "
            "slope:-5 (downhill)");
  EXPECT_EQ(error_of("slope:60"),
            "terrain \"slope:60\": degrees: expected an inclination between -60 and 60 "
            "degrees (exclusive; + up, - down), got 60");
  EXPECT_EQ(error_of("slope:nan"), "terrain \"slope:nan\": DEG must be a number of degrees, got \"nan\"");
  EXPECT_EQ(error_of("slope:inf"), "terrain \"slope:inf\": DEG must be a number of degrees, got \"inf\"");
  EXPECT_EQ(error_of("slope:8x"), "terrain \"slope:8x\": DEG must be a number of degrees, got \"8x\"");
  EXPECT_EQ(error_of("stairs:0.17:0.28"),
            "terrain \"stairs:0.17:0.28\": expected stairs:RISE:RUN:COUNT (metres, "
            "metres, steps), e.g. stairs:0.17:0.28:10, got 2 value(s)");
  EXPECT_EQ(error_of("stairs:0.17:0:5"),
            "terrain \"stairs:0.17:0:5\": run: expected a tread depth > 0 m and at "
            "most 20 m, got 0");
  EXPECT_EQ(error_of("stairs:a:0.28:b"),
            "terrain \"stairs:a:0.28:b\": RISE must be a number of metres, got "
            "\"a\"; COUNT must be a whole number of steps, got \"b\"");
  EXPECT_EQ(error_of("stairs:0.17:0.28:2.5"),
            "terrain \"stairs:0.17:0.28:2.5\": COUNT must be a whole number "
            "of steps, got \"2.5\"");
  EXPECT_EQ(error_of("stairs:0:0.28:5"),
            "terrain \"stairs:0:0.28:5\": rise: expected a step height other than 0 "
            "and at most 2 m either way (+ up, - down), got 0");
  EXPECT_EQ(error_of("Slope:8"),
            "terrain \"Slope:8\": unknown terrain \"Slope\"; expected flat, slope:DEG or "
            "stairs:RISE:RUN:COUNT");
}

TEST(TerrainSpec, EveryBadStairValueIsInTheOneMessage) {
  EXPECT_EQ(
      error_of("stairs:0:0:20000"),
      "terrain \"stairs:0:0:20000\": rise: expected a step height other than 0 and at most 2 m either way (+ "
      "up, - down), got 0; run: expected a tread depth > 0 m and at most 20 m, got 0; count: expected 1 to "
      "10000 steps, got 20000");
}

TEST(TerrainSpec, ACountTooLargeForAnIntIsMalformed) {
  EXPECT_EQ(error_of("stairs:0.1:0.2:99999999999"),
            "terrain \"stairs:0.1:0.2:99999999999\": COUNT must be a "
            "whole number of steps, got \"99999999999\"");
}

}  // namespace
}  // namespace fuzzygait::world
