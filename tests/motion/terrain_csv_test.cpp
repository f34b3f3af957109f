#include "fuzzygait/motion/terrain_csv.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fuzzygait::motion {
namespace {

// One stair up: level to x = 1, a 0.17 m riser, a tread to 1.3, then a 10 % ramp.
const std::vector<Vec2> kStairAndRamp = {{-1.0, 0.0}, {1.0, 0.0}, {1.0, 0.17}, {1.3, 0.17}, {2.3, 0.27}};

TEST(TerrainCsv, HeightInterpolatesAndARiserReadsItsHigherSide) {
  const TerrainPolyline terrain(kStairAndRamp);
  EXPECT_DOUBLE_EQ(terrain.height_at(0.5), 0.0);
  EXPECT_DOUBLE_EQ(terrain.height_at(1.0), 0.17);
  EXPECT_DOUBLE_EQ(terrain.height_at(0.999999), 0.0);
  EXPECT_NEAR(terrain.height_at(1.8), 0.22, 1e-12);
  EXPECT_DOUBLE_EQ(terrain.height_at(-5.0), 0.0);  // level beyond the ends
  EXPECT_DOUBLE_EQ(terrain.height_at(9.0), 0.27);
  EXPECT_DOUBLE_EQ(TerrainPolyline::flat(0.3).height_at(-7.0), 0.3);
}

TEST(TerrainCsv, RoundTripsVerticesExactlyAtMicrometreResolution) {
  const std::string text = format_terrain_csv(kStairAndRamp);
  EXPECT_EQ(text.rfind("x,y\n-1.000000,0.000000\n1.000000,0.000000\n1.000000,0.170000\n", 0), 0u) << text;
  const auto back = parse_terrain_csv(text, "terrain.csv");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  ASSERT_EQ(back->vertices().size(), kStairAndRamp.size());
  for (std::size_t i = 0; i < kStairAndRamp.size(); ++i)
    EXPECT_NEAR(distance(back->vertices()[i], kStairAndRamp[i]), 0.0, 1e-9);
}

TEST(TerrainCsv, ReportsEveryBadRowWithFileLineAndColumn) {
  const auto result = parse_terrain_csv("x,y\n0,0\n1,abc\n2,0\n0.5,0\n1,2,3\n", "t.csv");
  ASSERT_FALSE(result.ok());
  const std::string text = to_string(result.errors());
  EXPECT_NE(text.find("t.csv:3:3: expected a number for y, found 'abc'"), std::string::npos) << text;
  EXPECT_NE(text.find("t.csv:5:1: expected x in increasing order"), std::string::npos) << text;
  EXPECT_NE(text.find("t.csv:6: expected 2 comma-separated columns x,y, found 3"), std::string::npos) << text;
}

TEST(TerrainCsv, RejectsAMissingHeaderAndAnEmptyProfile) {
  EXPECT_FALSE(parse_terrain_csv("0,0\n1,0\n", "t.csv").ok());
  EXPECT_FALSE(parse_terrain_csv("x,y\n", "t.csv").ok());
  EXPECT_FALSE(parse_terrain_csv("", "t.csv").ok());
  EXPECT_FALSE(parse_terrain_csv("x,y\nnan,0\n", "t.csv").ok());
}

}  // namespace
}  // namespace fuzzygait::motion
