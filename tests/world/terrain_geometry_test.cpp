// Penetration depth, signed distance and the polylines for terrain.csv, checked against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

Terrain mixed_terrain() {
  auto t = Terrain::build({{flat_segment(1.0), stairs_segment(0.17, 0.28, 4), slope_segment(-20, 1.5),
                            stairs_segment(-0.15, 0.3, 3), slope_segment(15, 1.0)}});
  EXPECT_TRUE(t.ok());
  return *t;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return distance(p, a + ab * t);
}

// The polyline over a wide window, rays included by reaching far beyond the scene.
double brute_force_distance(const Terrain& t, Vec2 p) {
  const auto line = t.vertices_between(-1e3, 1e3);
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, distance_to_segment(p, line[i], line[i + 1]));
  return best;
}

TEST(TerrainGeometry, APointJustBehindARiserTopAndBelowTheUpperTreadIsInside) {
  const auto t = Terrain::build({{flat_segment(2.0), stairs_segment(0.17, 0.28, 2)}});
  ASSERT_TRUE(t.ok());
  EXPECT_GT(t->depth_below_surface({2.001, 0.16}), 0.0);
  EXPECT_LT(t->signed_distance({2.001, 0.16}), 0.0);
  EXPECT_NEAR(t->signed_distance({2.001, 0.16}), -0.001, 1e-12);  // nearest is the riser face
  EXPECT_LT(t->depth_below_surface({1.999, 0.16}), 0.0);          // in front of the riser: in the air
  EXPECT_NEAR(t->signed_distance({1.999, 0.16}), 0.001, 1e-12);
  EXPECT_NEAR(t->signed_distance({2.1, 0.27}), 0.1, 1e-12);
  EXPECT_NEAR(t->depth_below_surface({2.1, 0.07}), 0.1, 1e-12);
  EXPECT_EQ(t->signed_distance({2.1, 0.17}), 0.0);
}

TEST(TerrainGeometry, SignedDistanceMatchesBruteForceEverywhere) {
  const Terrain t = mixed_terrain();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-8.0, 12.0), y(-1.5, 1.5);
  for (int i = 0; i < 3000; ++i) {
    const Vec2 p{x(rng), y(rng)};
    const double expected = brute_force_distance(t, p);
    const double signed_distance = t.signed_distance(p);
    EXPECT_NEAR(std::abs(signed_distance), expected, 1e-12) << p.x << " " << p.y;
    EXPECT_EQ(signed_distance<0.0, t.depth_below_surface(p)> 0.0) << p.x << " " << p.y;
  }
}

TEST(TerrainGeometry, VerticesBetweenStartAndEndOnTheQueriedXs) {
  const Terrain t = mixed_terrain();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-10.0, 15.0);
  for (int i = 0; i < 500; ++i) {
    double x0 = x(rng), x1 = x(rng);
    if (x0 > x1) std::swap(x0, x1);
    const auto line = t.vertices_between(x0, x1);
    ASSERT_GE(line.size(), 2u);
    EXPECT_EQ(line.front(), (Vec2{x0, t.height_at(x0)}));
    EXPECT_EQ(line.back(), (Vec2{x1, t.height_at(x1)}));
    for (std::size_t k = 1; k < line.size(); ++k) {
      EXPECT_LE(line[k - 1].x, line[k].x);
      EXPECT_NE(line[k - 1], line[k]);
      // Between two vertices the profile is the straight line joining them.
      if (line[k].x > line[k - 1].x) {
        const double mid = 0.5 * (line[k - 1].x + line[k].x);
        EXPECT_NEAR(t.height_at(mid), 0.5 * (line[k - 1].y + line[k].y), 1e-12);
      }
    }
  }
}

TEST(TerrainGeometry, VerticesBetweenRisersAtEitherEnd) {
  const auto t =
      Terrain::build({{flat_segment(1.0), stairs_segment(0.2, 0.5, 1), stairs_segment(-0.2, 0.5, 1)}});
  ASSERT_TRUE(t.ok());
  // Up riser at x = 1, down riser at x = 1.5.
  const auto up_start = t->vertices_between(1.0, 1.5);
  const std::vector<Vec2> expected_up{{1.0, 0.2}, {1.5, 0.2}};
  EXPECT_EQ(up_start, expected_up);
  const auto around = t->vertices_between(0.5, 2.0);
  const std::vector<Vec2> expected_around{{0.5, 0}, {1, 0}, {1, 0.2}, {1.5, 0.2}, {1.5, 0}, {2, 0}};
  EXPECT_EQ(around, expected_around);
  const auto ends_on_up = t->vertices_between(0.5, 1.0);
  const std::vector<Vec2> expected_ends_on_up{{0.5, 0}, {1, 0}, {1, 0.2}};
  EXPECT_EQ(ends_on_up, expected_ends_on_up);
  const auto starts_on_down = t->vertices_between(1.5, 3.0);
  const std::vector<Vec2> expected_starts_on_down{
      {1.5, 0.2}, {1.5, 0}, {2, 0}, {3, 0}};  // {2, 0}: end of the tread
  EXPECT_EQ(starts_on_down, expected_starts_on_down);
  const auto single = t->vertices_between(1.2, 1.2);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0], (Vec2{1.2, 0.2}));
}

TEST(TerrainGeometry, VerticesBetweenCoverTheLeadInAndTheRunOut) {
  const auto t = Terrain::build({{slope_segment(10.0, 1.0)}});
  ASSERT_TRUE(t.ok());
  const double top = std::tan(degrees_to_radians(10.0));
  const auto line = t->vertices_between(-8.0, 4.0);
  const std::vector<Vec2> expected{{-8, 0}, {-5, 0}, {0, 0}, {1, top}, {4, top}};
  ASSERT_EQ(line.size(), expected.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_DOUBLE_EQ(line[i].x, expected[i].x);
    EXPECT_DOUBLE_EQ(line[i].y, expected[i].y);
  }
}

}  // namespace
}  // namespace fuzzygait::world
