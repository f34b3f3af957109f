#include "fuzzygait/world/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/allocation_counter.hpp"

namespace fuzzygait::world {
namespace {

Terrain build(const SceneDescription& scene) {
  auto terrain = Terrain::build(scene);
  EXPECT_TRUE(terrain.ok()) << (terrain.ok() ? "" : terrain.errors()[0].message);
  return terrain.ok() ? *terrain : Terrain();
}

TEST(Terrain, AnEmptySceneIsLevelGroundEverywhere) {
  const Terrain t = build({});
  for (double x : {-1e9, -5.0, 0.0, 3.0, 1e9}) {
    EXPECT_EQ(t.height_at(x), 0.0);
    EXPECT_EQ(t.surface_angle_at(x), 0.0);
  }
  ASSERT_EQ(t.vertices().size(), 2u);
  EXPECT_EQ(t.vertices()[0], (Vec2{-5.0, 0.0}));
  EXPECT_EQ(t.vertices()[1], (Vec2{0.0, 0.0}));
  EXPECT_EQ(t.scene_end_x(), 0.0);
  EXPECT_EQ(Terrain().features().size(), t.features().size());
}

TEST(Terrain, StairsUpAreTreadsJoinedByVerticalRisers) {
  const Terrain t = build({{flat_segment(2.0), stairs_segment(0.17, 0.28, 3)}});
  const std::vector<Vec2> expected{{-5, 0},
                                   {0, 0},
                                   {2, 0},
                                   {2, 0.17},
                                   {2.28, 0.17},
                                   {2.28, 0.34},
                                   {2 + 2 * 0.28, 0.34},
                                   {2 + 2 * 0.28, 0.51},
                                   {2 + 3 * 0.28, 0.51}};
  ASSERT_EQ(t.vertices().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(t.vertices()[i].x, expected[i].x, 1e-12) << i;
    EXPECT_NEAR(t.vertices()[i].y, expected[i].y, 1e-12) << i;
  }
  EXPECT_EQ(t.height_at(1.999), 0.0);
  EXPECT_NEAR(t.height_at(2.0), 0.17, 1e-12);  // on the riser: the higher tread
  EXPECT_NEAR(t.height_at(2.1), 0.17, 1e-12);
  EXPECT_NEAR(t.height_at(2.29), 0.34, 1e-12);
  EXPECT_NEAR(t.height_at(2.7), 0.51, 1e-12);
  EXPECT_NEAR(t.height_at(50.0), 0.51, 1e-12);  // level forever after the last segment
  EXPECT_EQ(t.surface_angle_at(2.0), 0.0);
  EXPECT_NEAR(t.scene_end_x(), 2.84, 1e-12);
}

TEST(Terrain, StairsDownKeepTheUpperTreadAtEachRiser) {
  const Terrain t = build({{flat_segment(1.0), stairs_segment(-0.2, 0.3, 2)}});
  EXPECT_EQ(t.height_at(1.0), 0.0);  // the riser at x = 1: the landing above is the higher tread
  EXPECT_NEAR(t.height_at(1.0000001), -0.2, 1e-12);
  EXPECT_NEAR(t.height_at(1.3), -0.2, 1e-12);
  EXPECT_NEAR(t.height_at(1.3000001), -0.4, 1e-12);
  EXPECT_NEAR(t.height_at(9.0), -0.4, 1e-12);
  const Feature& landing = t.feature_at(1.0);
  EXPECT_EQ(landing.type, FeatureType::kFlat);
  EXPECT_EQ(landing.segment_index, 0);
  const Feature& second = t.feature_at(1.45);
  EXPECT_EQ(second.type, FeatureType::kTread);
  EXPECT_EQ(second.step_index, 1);
  EXPECT_EQ(second.segment_index, 1);
  EXPECT_NEAR(second.x_begin, 1.3, 1e-12);
  EXPECT_NEAR(second.x_end, 1.6, 1e-12);
}

TEST(Terrain, SlopesRiseByTheTangentOfTheirAngle) {
  const Terrain t = build({{flat_segment(2.0), slope_segment(10.0, 4.0), slope_segment(-5.0, 2.0)}});
  const double top = 4.0 * std::tan(degrees_to_radians(10.0));
  EXPECT_EQ(t.height_at(2.0), 0.0);
  EXPECT_NEAR(t.height_at(4.0), top / 2, 1e-12);
  EXPECT_DOUBLE_EQ(t.height_at(6.0), top);
  EXPECT_NEAR(t.height_at(7.0), top - std::tan(degrees_to_radians(5.0)), 1e-12);
  EXPECT_NEAR(t.height_at(100.0), top - 2.0 * std::tan(degrees_to_radians(5.0)), 1e-12);
  EXPECT_NEAR(t.surface_angle_at(3.0), degrees_to_radians(10.0), 1e-15);
  EXPECT_NEAR(t.surface_angle_at(6.5), degrees_to_radians(-5.0), 1e-15);
  EXPECT_EQ(t.surface_angle_at(1.0), 0.0);
  EXPECT_EQ(t.surface_angle_at(100.0), 0.0);
  EXPECT_EQ(t.feature_at(3.0).type, FeatureType::kSlope);
  EXPECT_EQ(t.feature_at(3.0).step_index, -1);
}

TEST(Terrain, FeaturesTileTheWholeLineInOrder) {
  const Terrain t = build({{stairs_segment(0.15, 0.3, 4), slope_segment(-12, 3), flat_segment(1)}});
  const auto f = t.features();
  ASSERT_EQ(f.size(), 1 + 4 + 1 + 1 + 1u);
  EXPECT_TRUE(std::isinf(f.front().x_begin) && f.front().x_begin < 0);
  EXPECT_TRUE(std::isinf(f.back().x_end) && f.back().x_end > 0);
  EXPECT_EQ(f.front().segment_index, -1);
  EXPECT_EQ(f.back().segment_index, -1);
  for (std::size_t i = 1; i < f.size(); ++i) {
    EXPECT_EQ(f[i].x_begin, f[i - 1].x_end) << i;
    EXPECT_LT(f[i].x_begin, f[i].x_end) << i;
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(f[1 + k].step_index, k);
  EXPECT_EQ(t.feature_index_at(-100.0), 0u);
  EXPECT_EQ(t.feature_index_at(1e6), f.size() - 1);
}

TEST(Terrain, ALongFlightEndsExactlyWhereCountTimesRunSays) {
  const Terrain t = build({{stairs_segment(0.1, 0.3, 10000)}});
  EXPECT_DOUBLE_EQ(t.scene_end_x(), 10000 * 0.3);
  EXPECT_NEAR(t.height_at(3000.5), 1000.0, 1e-9);
}

TEST(Terrain, BuildReportsEveryBadSegmentByIndexAndField) {
  const auto t =
      Terrain::build({{flat_segment(0.0), slope_segment(60.0, 3.0), stairs_segment(0.0, -1.0, 0)}});
  ASSERT_FALSE(t.ok());
  ASSERT_EQ(t.errors().size(), 5u);
  EXPECT_EQ(t.errors()[0].message, "segments[0].length: expected a length > 0 m and at most 100000 m, got 0");
  EXPECT_EQ(t.errors()[1].message.rfind("segments[1].degrees: expected an inclination between -60 and 60", 0),
            0u);
  EXPECT_EQ(t.errors()[2].message.rfind("segments[2].rise: expected a step height other than 0", 0), 0u);
  EXPECT_EQ(t.errors()[3].message, "segments[2].run: expected a tread depth > 0 m and at most 20 m, got -1");
  EXPECT_EQ(t.errors()[4].message, "segments[2].count: expected 1 to 10000 steps, got 0");
}

TEST(Terrain, BuildRefusesAsceneWithTooManyPiecesOfGround) {
  SceneDescription scene;
  for (int i = 0; i < 101; ++i) scene.segments.push_back(stairs_segment(0.1, 0.2, 10000));
  const auto t = Terrain::build(scene);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(
      t.errors()[0].message,
      "the scene has 1010002 pieces of ground (flats, slopes, stair treads); at most 1000000 are allowed");
}

TEST(Terrain, NonFiniteQueriesNeitherCrashNorHang) {
  const Terrain t = build({{flat_segment(2.0), stairs_segment(0.17, 0.28, 3)}});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(t.height_at(inf), 0.51, 1e-12);
  EXPECT_EQ(t.height_at(-inf), 0.0);
  EXPECT_NEAR(t.signed_distance({inf, 1.0}), 0.49, 1e-12);
  EXPECT_NEAR(t.signed_distance({-inf, -1.0}), -1.0, 1e-12);
  (void)t.height_at(nan);
  (void)t.feature_at(nan);
  (void)t.signed_distance({nan, nan});
  EXPECT_EQ(t.vertices_between(nan, 1.0).size(), 1u);
}

TEST(Terrain, QueriesDoNotAllocate) {
  const Terrain t = build({{flat_segment(2.0), stairs_segment(0.17, 0.28, 20), slope_segment(8, 5)}});
  const long before = testing::allocation_count();
  double sink = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double x = -6.0 + i * 1.5e-4;
    sink += t.height_at(x) + t.surface_angle_at(x) + t.feature_at(x).x_end * 0.0;
    sink += t.depth_below_surface({x, 0.3}) + t.signed_distance({x, 0.3});
  }
  EXPECT_EQ(testing::allocation_count(), before);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace fuzzygait::world
