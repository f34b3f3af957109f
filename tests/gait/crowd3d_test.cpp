// A crowd poses each character's 3D body as its walk alone writes it (motion.glb, motion3d.csv): the same
// rotations, root and points, bit for bit, whatever the threads; and it allocates nothing per frame.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <memory>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/crowd.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/allocation_counter.hpp"

namespace fuzzygait::gait {
namespace {

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Three sets (each with its frontal.fll) over level ground, stairs, a slope, a cross slope, a cross slope
// with stairs and a path around corners; bodies from a child to a tall adult.
struct World3d {
  std::vector<std::unique_ptr<ControllerSet>> sets;
  std::vector<std::unique_ptr<world::Terrain>> terrains;
  std::vector<Gait> gaits;

  World3d() {
    for (const char* name : {"default", "light", "heavy"}) {
      auto set = ControllerSet::load_builtin(name);
      EXPECT_TRUE(set.ok()) << to_string(set.errors());
      EXPECT_NE(set->frontal(), nullptr) << name;
      sets.push_back(std::make_unique<ControllerSet>(std::move(set).value()));
    }
    const std::pair<const char*, double> grounds[] = {
        {"flat", 0.0}, {"stairs:0.15:0.30:6", 0.0}, {"slope:8", 0.0}, {"flat", 10.0}, {"stairs:-0.17:0.28:5", -6.0}};
    for (const auto& [spec, cross] : grounds) {
      auto scene = world::parse_terrain_spec(spec);
      EXPECT_TRUE(scene.ok()) << spec;
      scene->cross_slope_deg = cross;
      auto terrain = world::Terrain::build(*scene);
      EXPECT_TRUE(terrain.ok()) << spec;
      terrains.push_back(std::make_unique<world::Terrain>(std::move(terrain).value()));
    }
    // And level ground with a path: a right-angle corner after half a metre, then an S-bend.
    world::SceneDescription path_scene;
    path_scene.segments = {world::flat_segment(1.0)};
    path_scene.path = {{0, 0, 0}, {1.5, 0, 1}, {1.5, 3, 1}, {3.5, 5, 1.5}, {7.5, 5, 0}};
    auto path_terrain = world::Terrain::build(path_scene);
    EXPECT_TRUE(path_terrain.ok()) << to_string(path_terrain.errors());
    terrains.push_back(std::make_unique<world::Terrain>(std::move(path_terrain).value()));
    const struct {
      double height_m;
      int set, terrain;
      double time_step_s;
    } walks[] = {{1.75, 0, 0, 1.0 / 480.0}, {1.2, 1, 1, 1.0 / 480.0}, {2.0, 2, 2, 1.0 / 480.0},
                 {1.6, 0, 3, 1.0 / 60.0},   {1.85, 1, 4, 1.0 / 480.0}, {1.7, 2, 5, 1.0 / 480.0}};
    for (const auto& w : walks) {
      WalkSettings settings;
      settings.body = body::from_height(w.height_m);
      settings.time_step_s = w.time_step_s;
      auto gait = Gait::build(settings, *terrains[static_cast<std::size_t>(w.terrain)],
                              *sets[static_cast<std::size_t>(w.set)]);
      EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
      gaits.push_back(std::move(gait).value());
    }
  }

  // `count` members over every gait in turn, every third with a random start; 3D poses on.
  CrowdDescription crowd(std::size_t count) const {
    CrowdDescription d;
    d.gaits = gaits;
    for (std::size_t i = 0; i < count; ++i)
      d.members.push_back({static_cast<std::uint32_t>(i % gaits.size()), {i % 3 == 2, 2000 + i}});
    d.frame_time_s = 1.0 / 60.0;
    d.body3d = true;
    return d;
  }
};

const World3d& shared_world() {
  static const World3d world;
  return world;
}

TEST(Crowd3d, EveryCharacterPosesAsItsWalkAloneBitForBit) {
  const auto& world = shared_world();
  auto crowd = Crowd::build(world.crowd(10));
  ASSERT_TRUE(crowd.ok()) << to_string(crowd.errors());
  ASSERT_TRUE(crowd->body3d());
  const std::size_t frames = 150;
  std::vector<motion::AnimatedSkeleton> alone;
  for (std::size_t i = 0; i < crowd->size(); ++i) {
    const Gait& gait = world.gaits[i % world.gaits.size()];
    WalkRun run;
    run.steps = 8;
    run.fps = 60.0;
    run.start = {i % 3 == 2, 2000 + i};
    const auto walk = simulate_walk(gait, run);
    ASSERT_GT(walk.clip.frames.size(), frames) << i;
    alone.push_back(build_body3d(walk.clip, gait.controllers().frontal(), body3d_settings_for(gait)));
  }
  for (std::size_t k = 0; k <= frames; ++k) {
    if (k > 0) crowd->step_frame();
    for (std::size_t i = 0; i < crowd->size(); ++i) {
      const auto& skeleton = alone[i];
      const double* q = &crowd->rotations_3d()[i * kCrowdRotations3d * 4];
      for (std::size_t j = 0; j < kCrowdRotations3d; ++j, q += 4) {
        const motion::Quat& r = skeleton.rotation(k, j);
        ASSERT_TRUE(same(q[0], r.x) && same(q[1], r.y) && same(q[2], r.z) && same(q[3], r.w))
            << "character " << i << " joint " << skeleton.joints[j].name << " frame " << k;
      }
      const double* root = &crowd->roots_3d_m()[i * 3];
      const motion::Vec3 r = skeleton.root_position_m[k];
      ASSERT_TRUE(same(root[0], r.x) && same(root[1], r.y) && same(root[2], r.z)) << i << " frame " << k;
      const auto points = motion::body_points_3d(skeleton, k);
      const double* p = &crowd->positions_3d_m()[i * kCrowdPoints3d * 3];
      for (std::size_t n = 0; n < kCrowdPoints3d; ++n, p += 3) {
        ASSERT_TRUE(same(p[0], points[n].x) && same(p[1], points[n].y) && same(p[2], points[n].z))
            << "character " << i << " point " << motion::body_point_names_3d()[n] << " frame " << k;
      }
    }
  }
  // The bodies did move in 3D: the pelvis swayed off the walking line.
  double widest = 0.0;
  for (std::size_t i = 0; i < crowd->size(); ++i) widest = std::max(widest, std::abs(crowd->roots_3d_m()[i * 3 + 2]));
  EXPECT_GT(widest, 0.005);
  // The members on the path (every sixth) are into its first corner: their pelvis has turned off to the right.
  for (std::size_t i = 5; i < crowd->size(); i += world.gaits.size()) EXPECT_GT(crowd->roots_3d_m()[i * 3 + 2], 0.1) << i;
}

TEST(Crowd3d, SagittalArraysAreThoseOfTheCrowdWithout) {
  const auto& world = shared_world();
  auto with = Crowd::build(world.crowd(10));
  auto description = world.crowd(10);
  description.body3d = false;
  auto without = Crowd::build(std::move(description));
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_TRUE(without->rotations_3d().empty());
  for (int k = 0; k < 60; ++k) {
    with->step_frame();
    without->step_frame();
  }
  EXPECT_EQ(0, std::memcmp(with->positions_m().data(), without->positions_m().data(), with->positions_m().size_bytes()));
  EXPECT_EQ(0, std::memcmp(with->joint_angles_deg().data(), without->joint_angles_deg().data(),
                           with->joint_angles_deg().size_bytes()));
}

TEST(Crowd3d, ThreadsGiveTheSameBits) {
  const auto& world = shared_world();
  auto reference = Crowd::build(world.crowd(23));
  ASSERT_TRUE(reference.ok());
  for (int k = 0; k < 60; ++k) reference->step_frame();
  for (unsigned threads : {2u, 3u}) {
    CrowdThreads pool(threads);
    auto crowd = Crowd::build(world.crowd(23));
    ASSERT_TRUE(crowd.ok());
    for (int k = 0; k < 60; ++k) crowd->step_frame(pool);
    for (auto [a, b] : {std::pair{crowd->rotations_3d(), reference->rotations_3d()},
                        {crowd->roots_3d_m(), reference->roots_3d_m()},
                        {crowd->positions_3d_m(), reference->positions_3d_m()}}) {
      ASSERT_EQ(a.size(), b.size());
      EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size_bytes())) << threads << " threads";
    }
  }
}

TEST(Crowd3d, NoAllocationPerFrameAfterTheFirst) {
  const auto& world = shared_world();
  auto crowd = Crowd::build(world.crowd(12));
  ASSERT_TRUE(crowd.ok());
  CrowdThreads pool(2);
  crowd->step_frame();
  crowd->step_frame(pool);
  const long before = testing::allocation_count();
  for (int k = 0; k < 40; ++k) {
    crowd->step_frame();
    crowd->step_frame(pool);
  }
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

TEST(Crowd3d, WantsThePosesOn) {
  auto description = shared_world().crowd(2);
  description.poses = false;
  auto crowd = Crowd::build(std::move(description));
  ASSERT_FALSE(crowd.ok());
  EXPECT_NE(to_string(crowd.errors()).find("body3d"), std::string::npos) << to_string(crowd.errors());
}

}  // namespace
}  // namespace fuzzygait::gait
