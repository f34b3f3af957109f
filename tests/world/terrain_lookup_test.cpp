// Terrain::feature_index_at counts the feature starts for small scenes and searches them for large ones:
// both must give the feature std::upper_bound picks, at every x, vertices and NaN included.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

std::size_t by_search(const Terrain& terrain, double x) {
  const auto features = terrain.features();
  std::size_t i = 0;
  while (i + 1 < features.size() && !(x < features[i + 1].x_begin)) ++i;
  if (i > 0 && x == features[i].x_begin && features[i - 1].y_end > features[i].y_begin) --i;
  return i;
}

void expect_same_features(const SceneDescription& scene) {
  auto terrain = Terrain::build(scene);
  ASSERT_TRUE(terrain.ok());
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> x(-6.0, terrain->scene_end_x() + 3.0);
  std::vector<double> probes{std::nan(""), -1e300, 1e300, -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 20000; ++i) probes.push_back(x(random));
  for (const auto& f : terrain->features()) {
    for (double v : {f.x_begin, f.x_end}) {
      probes.insert(probes.end(), {v, std::nextafter(v, -1e9), std::nextafter(v, 1e9)});
    }
  }
  for (double p : probes) {
    ASSERT_EQ(terrain->feature_index_at(p), by_search(*terrain, p)) << "x = " << p << ", "
                                                                     << terrain->features().size() << " features";
  }
}

TEST(TerrainLookup, SmallScenesCountTheStarts) {
  expect_same_features({});
  expect_same_features({{flat_segment(2.0), stairs_segment(0.17, 0.28, 5), slope_segment(-10.0, 3.0)}});
  expect_same_features({{stairs_segment(-0.18, 0.3, 6), flat_segment(1.0)}});
}

TEST(TerrainLookup, LargeScenesSearchThem) {
  expect_same_features({{flat_segment(1.0), stairs_segment(0.15, 0.3, 40), stairs_segment(-0.15, 0.3, 40)}});
}

// The gait finds the ground over a short span with two lookups (Gait::ground_span): that holds only if the
// index never decreases as x grows, risers included (at a riser's x the higher tread, below and above it
// its neighbours), and if height_on the found piece is height_at.
void expect_monotone_lookups(const SceneDescription& scene) {
  auto terrain = Terrain::build(scene);
  ASSERT_TRUE(terrain.ok());
  std::vector<double> probes;
  for (double x = -6.0; x < terrain->scene_end_x() + 3.0; x += 0.0037) probes.push_back(x);
  for (const auto& f : terrain->features()) {
    if (!std::isfinite(f.x_begin)) continue;
    probes.insert(probes.end(), {f.x_begin, std::nextafter(f.x_begin, -1e9), std::nextafter(f.x_begin, 1e9)});
  }
  std::sort(probes.begin(), probes.end());
  std::size_t last = 0;
  for (double p : probes) {
    const std::size_t i = terrain->feature_index_at(p);
    ASSERT_GE(i, last) << "x = " << p;
    last = i;
    ASSERT_EQ(Terrain::height_on(terrain->features()[i], p), terrain->height_at(p)) << "x = " << p;
  }
}

TEST(TerrainLookup, IndexNeverDecreasesAlongX) {
  expect_monotone_lookups({{flat_segment(2.0), stairs_segment(0.17, 0.28, 5), slope_segment(-10.0, 3.0)}});
  expect_monotone_lookups({{stairs_segment(-0.18, 0.3, 6), slope_segment(12.0, 1.0), flat_segment(1.0)}});
  expect_monotone_lookups({{flat_segment(1.0), stairs_segment(0.15, 0.3, 40), stairs_segment(-0.15, 0.3, 40)}});
}

}  // namespace
}  // namespace fuzzygait::world
