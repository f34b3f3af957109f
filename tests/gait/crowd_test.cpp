// A crowd steps each character exactly as it would walk alone: same bits, any size, order or threads.
#include "fuzzygait/gait/crowd.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <memory>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/allocation_counter.hpp"

namespace fuzzygait::gait {
namespace {

// Equal as bits, so that -0.0 vs 0.0 or a different rounding shows.
void expect_same(double a, double b, const char* what, std::size_t character) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b))
      << what << " of character " << character;
}

void expect_same_pose(const motion::Frame& a, const motion::Frame& b, std::size_t character) {
  expect_same(a.root.x, b.root.x, "root x", character);
  expect_same(a.root.y, b.root.y, "root y", character);
  expect_same(a.trunk_pitch_deg, b.trunk_pitch_deg, "trunk", character);
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& p = a.legs[side];
    const auto& q = b.legs[side];
    expect_same(p.hip_deg, q.hip_deg, "hip", character);
    expect_same(p.knee_deg, q.knee_deg, "knee", character);
    expect_same(p.ankle_deg, q.ankle_deg, "ankle", character);
    expect_same(p.ball_deg, q.ball_deg, "ball", character);
    for (auto [u, v] : {std::pair{p.hip, q.hip},
                        {p.knee, q.knee},
                        {p.ankle, q.ankle},
                        {p.heel, q.heel},
                        {p.ball, q.ball},
                        {p.toe, q.toe}}) {
      expect_same(u.x, v.x, "point x", character);
      expect_same(u.y, v.y, "point y", character);
    }
    EXPECT_EQ(p.contact, q.contact) << character;
  }
}

// Controller sets, terrains and gaits of a mixed crowd: three sets, three terrains, bodies from a child to
// a tall adult, their own step lengths and tempos.
struct World {
  std::vector<std::unique_ptr<ControllerSet>> sets;
  std::vector<std::unique_ptr<world::Terrain>> terrains;
  std::vector<Gait> gaits;

  World() {
    for (const char* name : {"default", "light", "heavy"}) {
      auto set = ControllerSet::load_builtin(name);
      EXPECT_TRUE(set.ok()) << to_string(set.errors());
      sets.push_back(std::make_unique<ControllerSet>(std::move(set).value()));
    }
    for (const char* spec : {"flat", "stairs:0.15:0.30:6", "slope:6"}) {
      auto scene = world::parse_terrain_spec(spec);
      EXPECT_TRUE(scene.ok()) << spec;
      auto terrain = world::Terrain::build(*scene);
      EXPECT_TRUE(terrain.ok()) << spec;
      terrains.push_back(std::make_unique<world::Terrain>(std::move(terrain).value()));
    }
    // The last four step at their own internal rates: a crowd frame is a time, not a number of steps; at
    // 1/60 s one step per frame, where a clock a rounding short of the frame's time must still count.
    const struct {
      double height_m, step_m, tempo;
      int set, terrain;
      double time_step_s;
    } walks[] = {{1.75, 0.0, 0.0, 0, 0, 1.0 / 480.0},   {1.2, 0.45, 130.0, 1, 0, 1.0 / 480.0},
                 {2.0, 0.85, 95.0, 2, 0, 1.0 / 480.0},  {1.75, 0.0, 0.0, 0, 1, 1.0 / 480.0},
                 {1.6, 0.6, 110.0, 1, 2, 1.0 / 480.0},  {1.9, 0.0, 105.0, 2, 0, 1.0 / 200.0},
                 {1.45, 0.0, 120.0, 0, 1, 1.0 / 1000.0}, {1.75, 0.0, 0.0, 0, 0, 1.0 / 60.0},
                 {1.6, 0.6, 110.0, 1, 2, 1.0 / 120.0}};
    for (const auto& w : walks) {
      WalkSettings settings;
      settings.body = body::from_height(w.height_m);
      settings.step_length_m = w.step_m;
      settings.tempo_steps_per_min = w.tempo;
      settings.time_step_s = w.time_step_s;
      auto gait = Gait::build(settings, *terrains[static_cast<std::size_t>(w.terrain)],
                              *sets[static_cast<std::size_t>(w.set)]);
      EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
      gaits.push_back(std::move(gait).value());
    }
  }

  // `count` members over every gait in turn, every third with a random start.
  CrowdDescription crowd(std::size_t count, std::size_t first = 0) const {
    CrowdDescription d;
    d.gaits = gaits;
    for (std::size_t i = first; i < first + count; ++i) {
      d.members.push_back({static_cast<std::uint32_t>(i % gaits.size()), {i % 3 == 2, 1000 + i}});
    }
    return d;
  }
};

const World& shared_world() {
  static const World world;
  return world;
}

TEST(Crowd, EveryCharacterMovesAsItWouldAloneBitForBit) {
  const auto& world = shared_world();
  auto crowd = Crowd::build(world.crowd(15));
  ASSERT_TRUE(crowd.ok()) << to_string(crowd.errors());
  const double frame_time = crowd->frame_time_s();
  const std::size_t frames = 150;  // 2.5 s: several steps of every walk, landings and toe offs included
  // Each character's own walk, sampled at the crowd's frame rate.
  std::vector<WalkResult> alone;
  for (std::size_t i = 0; i < crowd->size(); ++i) {
    WalkRun run;
    run.steps = 8;  // about 4 s of walking, more than the frames compared
    run.fps = 1.0 / frame_time;
    run.start = {i % 3 == 2, 1000 + i};
    alone.push_back(simulate_walk(world.gaits[i % world.gaits.size()], run));
    ASSERT_GT(alone.back().clip.frames.size(), frames) << i;
  }
  for (std::size_t k = 0; k <= frames; ++k) {
    if (k > 0) crowd->step_frame();
    for (std::size_t i = 0; i < crowd->size(); ++i) {
      auto pose = crowd->frame(i);
      pose.time_s = alone[i].clip.frames[k].time_s;  // the clip stamps frame times, the crowd state times
      expect_same_pose(pose, alone[i].clip.frames[k], i);
    }
    if (::testing::Test::HasFailure()) FAIL() << "first difference at frame " << k;
  }
  for (std::size_t i = 0; i < crowd->size(); ++i) {
    EXPECT_GE(crowd->states()[i].steps, 3u) << "character " << i << " should have walked a few steps";
  }
}

TEST(Crowd, SameBitsWhateverTheBatchSizeOrPosition) {
  const auto& world = shared_world();
  // Member 7 of a crowd of 20 is member 0 of a crowd of 1 and member 3 of a crowd of 5 (same gait, start).
  auto big = Crowd::build(world.crowd(20));
  auto one = Crowd::build(world.crowd(1, 7));
  auto some = Crowd::build(world.crowd(5, 4));
  ASSERT_TRUE(big.ok() && one.ok() && some.ok());
  for (int k = 0; k < 90; ++k) {
    big->step_frame();
    one->step_frame();
    some->step_frame();
  }
  expect_same_pose(big->frame(7), one->frame(0), 7);
  expect_same_pose(big->frame(7), some->frame(3), 7);
  const auto a = big->joint_angles_deg().subspan(7 * kCrowdAngles, kCrowdAngles);
  const auto b = one->joint_angles_deg();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size_bytes()));
}

TEST(Crowd, ThreadsGiveTheSameBits) {
  const auto& world = shared_world();
  auto reference = Crowd::build(world.crowd(37));
  ASSERT_TRUE(reference.ok());
  for (int k = 0; k < 60; ++k) reference->step_frame();
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    CrowdThreads pool(threads);
    EXPECT_EQ(pool.workers(), threads);
    auto crowd = Crowd::build(world.crowd(37));
    ASSERT_TRUE(crowd.ok());
    for (int k = 0; k < 60; ++k) crowd->step_frame(pool);
    EXPECT_EQ(crowd->frame_index(), 60u);
    const auto a = crowd->positions_m(), b = reference->positions_m();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size_bytes())) << threads << " threads";
    EXPECT_EQ(0, std::memcmp(crowd->joint_angles_deg().data(), reference->joint_angles_deg().data(),
                             reference->joint_angles_deg().size_bytes()))
        << threads << " threads";
    EXPECT_EQ(
        0, std::memcmp(crowd->contacts().data(), reference->contacts().data(), reference->contacts().size()));
  }
}

TEST(Crowd, NoAllocationPerFrameAfterTheFirst) {
  const auto& world = shared_world();
  auto crowd = Crowd::build(world.crowd(12));
  ASSERT_TRUE(crowd.ok());
  CrowdThreads pool(3);
  crowd->step_frame();
  crowd->step_frame(pool);
  const long before = testing::allocation_count();
  for (int k = 0; k < 40; ++k) {
    crowd->step_frame();
    crowd->step_frame(pool);
  }
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

TEST(Crowd, PoseArraysMatchTheFrames) {
  const auto& world = shared_world();
  auto crowd = Crowd::build(world.crowd(6));
  ASSERT_TRUE(crowd.ok());
  for (int k = 0; k < 37; ++k) crowd->step_frame();
  ASSERT_EQ(crowd->joint_angles_deg().size(), 6 * kCrowdAngles);
  ASSERT_EQ(crowd->positions_m().size(), 6 * kCrowdPoints * 2);
  ASSERT_EQ(crowd->contacts().size(), 6u);
  for (std::size_t i = 0; i < crowd->size(); ++i) {
    const auto f = crowd->frame(i);
    const double* angles = &crowd->joint_angles_deg()[i * kCrowdAngles];
    const double* points = &crowd->positions_m()[i * kCrowdPoints * 2];
    EXPECT_EQ(angles[0], f.trunk_pitch_deg);
    EXPECT_EQ(points[0], f.root.x);
    EXPECT_EQ(points[1], f.root.y);
    EXPECT_EQ(angles[1 + 4 + 1], f.legs[1].knee_deg);     // right knee
    EXPECT_EQ(points[2 * (1 + 6 + 5)], f.legs[1].toe.x);  // right toe
    EXPECT_EQ(points[2 * (1 + 6 + 5) + 1], f.legs[1].toe.y);
    EXPECT_EQ(points[2 * (1 + 3)], f.legs[0].heel.x);  // left heel
    const std::uint8_t contact = crowd->contacts()[i];
    EXPECT_EQ((contact & kLeftContact) != 0, f.legs[0].contact);
    EXPECT_EQ((contact & kRightContact) != 0, f.legs[1].contact);
    // A character's clock has reached the frame's (to the rounding simulate_walk allows too), by less than
    // one of its internal steps.
    const double t = crowd->states()[i].time_s;
    EXPECT_GE(t, crowd->time_s() - kFrameTimeToleranceS);
    EXPECT_LT(t, crowd->time_s() + crowd->gait_of(i).time_step_s());
  }
}

TEST(Crowd, PosesOffStepsTheSameStates) {
  const auto& world = shared_world();
  auto with = world.crowd(5);
  auto without = world.crowd(5);
  without.poses = false;
  auto a = Crowd::build(std::move(with));
  auto b = Crowd::build(std::move(without));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(b->positions_m().empty());
  for (int k = 0; k < 30; ++k) {
    a->step_frame();
    b->step_frame();
  }
  for (std::size_t i = 0; i < 5; ++i) expect_same_pose(a->frame(i), b->frame(i), i);
}

TEST(Crowd, RejectsABadDescriptionWithEveryProblem) {
  const auto& world = shared_world();
  auto d = world.crowd(3);
  d.members[1].gait = 11;
  d.frame_time_s = 0.0;
  auto crowd = Crowd::build(std::move(d));
  ASSERT_FALSE(crowd.ok());
  ASSERT_EQ(crowd.errors().size(), 2u);
  EXPECT_NE(crowd.errors()[0].message.find("frame time: expected a positive number of seconds"),
            std::string::npos);
  EXPECT_EQ(crowd.errors()[1].message,
            "members[1].gait: expected an index below 9 (the number of gaits), got 11");
}

TEST(Crowd, AnEmptyCrowdSteps) {
  auto crowd = Crowd::build({});
  ASSERT_TRUE(crowd.ok());
  CrowdThreads pool(2);
  crowd->step_frame();
  crowd->step_frame(pool);
  EXPECT_EQ(crowd->size(), 0u);
  EXPECT_EQ(crowd->frame_index(), 2u);
}

TEST(Crowd, StateStaysUnderOneKibibytePerCharacter) {
  EXPECT_LE(Crowd::kStateBytes, 1024u);
  EXPECT_EQ(Crowd::kPoseBytes, (9 + 26) * 8 + 1u);
}

}  // namespace
}  // namespace fuzzygait::gait
