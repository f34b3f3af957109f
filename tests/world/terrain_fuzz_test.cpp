// Random scenes and damaged scene files: invariants that must hold for any input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

SceneDescription random_scene(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 2), count(1, 12), segments(0, 8);
  std::uniform_real_distribution<double> length(0.05, 6.0), degrees(-59.0, 59.0), rise(0.05, 0.25),
      run(0.15, 0.5);
  std::bernoulli_distribution down(0.5);
  SceneDescription scene;
  for (int n = segments(rng); n > 0; --n) {
    switch (kind(rng)) {
      case 0:
        scene.segments.push_back(flat_segment(length(rng)));
        break;
      case 1:
        scene.segments.push_back(slope_segment(degrees(rng), length(rng)));
        break;
      default:
        scene.segments.push_back(stairs_segment(down(rng) ? -rise(rng) : rise(rng), run(rng), count(rng)));
    }
  }
  return scene;
}

// Where the scene should end and at what height, summed segment by segment.
Vec2 expected_end(const SceneDescription& scene) {
  Vec2 end{0.0, 0.0};
  for (const auto& s : scene.segments) {
    if (s.type == SegmentType::kStairs) {
      end = end + Vec2{s.count * s.run_m, s.count * s.rise_m};
    } else {
      end = end + Vec2{s.length_m, s.length_m * std::tan(degrees_to_radians(s.slope_deg))};
    }
  }
  return end;
}

TEST(TerrainFuzz, RandomScenesGiveAConsistentProfile) {
  std::mt19937 rng(2012);
  for (int trial = 0; trial < 300; ++trial) {
    const SceneDescription scene = random_scene(rng);
    const auto built = Terrain::build(scene);
    ASSERT_TRUE(built.ok());
    const Terrain& t = *built;
    const Vec2 end = expected_end(scene);
    EXPECT_NEAR(t.scene_end_x(), end.x, 1e-9);
    EXPECT_NEAR(t.height_at(end.x + 100.0), end.y, 1e-9);
    const auto v = t.vertices();
    EXPECT_EQ(v.front(), (Vec2{-kLeadInM, 0.0}));
    EXPECT_NEAR(v.back().x, end.x, 1e-9);
    for (std::size_t i = 1; i < v.size(); ++i) {
      ASSERT_LE(v[i - 1].x, v[i].x) << trial;
      if (v[i - 1].x == v[i].x) {
        // A riser: exactly two vertices at this x, and the query answers with the higher one.
        EXPECT_NE(v[i - 1].y, v[i].y);
        EXPECT_EQ(t.height_at(v[i].x), std::max(v[i - 1].y, v[i].y));
        if (i + 1 < v.size()) {
          EXPECT_NE(v[i + 1].x, v[i].x);
        }
      } else {
        const bool riser_follows = i + 1 < v.size() && v[i + 1].x == v[i].x;
        // Exact at vertices, so terrain.csv and the queries agree (a riser's foot reads its top instead).
        if (!riser_follows) {
          EXPECT_EQ(t.height_at(v[i].x), v[i].y);
        }
        const double mid = 0.5 * (v[i - 1].x + v[i].x);
        EXPECT_NEAR(t.height_at(mid), 0.5 * (v[i - 1].y + v[i].y), 1e-9);
        const double angle = std::atan2(v[i].y - v[i - 1].y, v[i].x - v[i - 1].x);
        EXPECT_NEAR(t.surface_angle_at(mid), angle, 1e-9);
      }
    }
    EXPECT_EQ(t.vertices_between(-kLeadInM, t.scene_end_x()).size(), v.size());
  }
}

TEST(TerrainFuzz, DamagedSceneFilesAreRejectedCleanlyOrRead) {
  const std::string good = R"({"segments": [
  {"type": "flat", "length": 2.5},
  {"type": "slope", "degrees": 8, "length": 3},
  {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 10}
]})";
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> where(0, good.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255), edit(0, 2);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = good;
    for (int edits = 1 + trial % 3; edits > 0; --edits) {
      const std::size_t at = where(rng) % text.size();
      switch (edit(rng)) {
        case 0:
          text[at] = static_cast<char>(byte(rng));
          break;
        case 1:
          text.erase(at, 1);
          break;
        default:
          text.insert(at, 1, "{}[],:\"0-e."[static_cast<std::size_t>(byte(rng)) % 11]);
      }
    }
    const auto scene = read_scene_json(text, "damaged.json");
    if (scene.ok()) {
      EXPECT_TRUE(Terrain::build(*scene).ok()) << text;
      continue;
    }
    ASSERT_FALSE(scene.errors().empty());
    for (const auto& d : scene.errors()) {
      EXPECT_EQ(d.file, "damaged.json");
      EXPECT_GE(d.line, 1u) << d.message;
      EXPECT_GE(d.column, 1u) << d.message;
      EXPECT_FALSE(d.message.empty());
      for (const char c : d.message) ASSERT_TRUE(static_cast<unsigned char>(c) >= 0x20) << d.message;
    }
  }
}

}  // namespace
}  // namespace fuzzygait::world
