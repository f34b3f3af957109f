// A character started at x along the terrain (StartPose::x_m) stands on the ground there from the first
// frame and walks on, on level ground, slopes and stairs; a crowd of mixed starts steps each as alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <memory>
#include <ostream>
#include <string>

#include "fuzzygait/gait/crowd.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct StartCase {
  const char* terrain;
  double x_m;
};

// Test names and CTest's list show the case, not its bytes (a pointer differs from run to run).
void PrintTo(const StartCase& c, std::ostream* out) { *out << c.terrain << " at " << c.x_m << " m"; }

class StartX : public ::testing::TestWithParam<StartCase> {};

double lowest_above(const motion::LegFrame& leg, const world::Terrain& terrain) {
  return std::min({leg.heel.y - terrain.height_at(leg.heel.x), leg.ball.y - terrain.height_at(leg.ball.x),
                   leg.toe.y - terrain.height_at(leg.toe.x)});
}

TEST_P(StartX, StandsOnTheGroundThereAndWalksOn) {
  const auto [terrain_spec, x] = GetParam();
  WalkCase c{terrain_spec, body::from_height(1.75), spec(terrain_spec)};
  c.start.x_m = x;
  c.steps = 6;
  const auto judged = run_and_judge(c);
  EXPECT_FALSE(judged.walk.stalled);
  EXPECT_EQ(judged.walk.steps_taken, c.steps);
  EXPECT_LE(judged.checks.max_penetration_m, 0.005);
  EXPECT_LE(judged.checks.max_support_float_m, 0.010);
  EXPECT_LT(judged.checks.max_segment_deviation_m, 0.001);

  // The first frame: both feet down at x (behind it, within a foot and a half), the pelvis above them.
  auto terrain = world::Terrain::build(c.scene);
  ASSERT_TRUE(terrain.ok());
  const auto& first = judged.walk.clip.frames.front();
  const double foot = c.body.foot_length_m();
  for (const auto& leg : first.legs) {
    EXPECT_TRUE(leg.contact);
    EXPECT_NEAR(lowest_above(leg, *terrain), 0.0, 0.005);
    EXPECT_GE(lowest_above(leg, *terrain), -0.005);
    EXPECT_LE(std::max({leg.heel.x, leg.ball.x, leg.toe.x}), x - 0.02 + 1e-9);
    EXPECT_GT(leg.heel.x, x - 1.5 * foot - 0.3);  // moved back off a riser at most by a tread
  }
  EXPECT_GT(first.root.y, terrain->height_at(first.root.x) + 0.7 * c.body.leg_length_m());
  // Making progress: most of the requested steps' length.
  EXPECT_GT(judged.gait.progress_m, 0.5 * (c.steps - 1) * std::min(judged.requested_step_m, 0.56));
}

INSTANTIATE_TEST_SUITE_P(Terrains, StartX,
                         ::testing::Values(StartCase{"flat", 3.0}, StartCase{"flat", 250.0},
                                           StartCase{"slope:8", 3.5}, StartCase{"slope:-6", 3.5},
                                           StartCase{"slope:8", 2.1},  // the feet would cross the kink
                                           StartCase{"stairs:0.17:0.28:8", 3.0},
                                           StartCase{"stairs:0.15:0.30:8", 2.33},  // just past a riser
                                           StartCase{"stairs:-0.16:0.30:8", 3.0}),
                         [](const ::testing::TestParamInfo<StartCase>& param_info) {
                           std::string name = param_info.param.terrain + std::string("_at_") +
                                              std::to_string(std::lround(param_info.param.x_m * 100)) + "cm";
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

TEST(StartX, ZeroIsTheDefaultStartBitForBit) {
  WalkCase c{"stairs", body::from_height(1.75), spec("stairs:0.15:0.30:4")};
  c.steps = 3;
  const auto a = run_and_judge(c);
  c.start.x_m = 0.0;
  const auto b = run_and_judge(c);
  ASSERT_EQ(a.walk.clip.frames.size(), b.walk.clip.frames.size());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.walk.clip.frames.back().root.x),
            std::bit_cast<std::uint64_t>(b.walk.clip.frames.back().root.x));
}

TEST(StartX, TheLimitIsTheEndOfTheTerrain) {
  auto stairs = world::Terrain::build(spec("stairs:0.15:0.30:8"));
  ASSERT_TRUE(stairs.ok());
  EXPECT_DOUBLE_EQ(start_x_limit_m(*stairs), stairs->scene_end_x());
  EXPECT_EQ(check_start_x(0.0, *stairs), "");
  EXPECT_EQ(check_start_x(stairs->scene_end_x(), *stairs), "");
  EXPECT_NE(check_start_x(stairs->scene_end_x() + 0.01, *stairs).find("start x: expected metres along the terrain"),
            std::string::npos);
  EXPECT_NE(check_start_x(-0.5, *stairs).find("got -0.5"), std::string::npos);
  EXPECT_NE(check_start_x(std::nan(""), *stairs), "");
  const world::Terrain level;
  EXPECT_EQ(start_x_limit_m(level), kLevelStartLimitM);
  EXPECT_NE(check_start_x(INFINITY, level), "");
}

// Mixed starts over three terrains, some random: the crowd's poses equal each character's own walk.
TEST(StartX, ACrowdOfMixedStartsStepsEachAsAloneBitForBit) {
  const auto& set = builtin_set("default");
  std::vector<std::unique_ptr<world::Terrain>> terrains;
  for (const char* s : {"flat", "slope:6", "stairs:0.15:0.30:8"}) {
    terrains.push_back(std::make_unique<world::Terrain>(world::Terrain::build(spec(s)).value()));
  }
  CrowdDescription d;
  for (std::size_t t = 0; t < terrains.size(); ++t) {
    WalkSettings settings;
    settings.body = body::from_height(1.5 + 0.2 * static_cast<double>(t));
    d.gaits.push_back(Gait::build(settings, *terrains[t], set).value());
  }
  const double starts[] = {0.0, 0.8, 2.4, 3.1, 1.7};
  for (std::uint32_t i = 0; i < 12; ++i) {
    d.members.push_back({i % 3, {i % 4 == 3, 50u + i, starts[i % 5]}});
  }
  const auto members = d.members;
  auto crowd = Crowd::build(d);
  ASSERT_TRUE(crowd.ok()) << to_string(crowd.errors());
  const std::size_t frames = 120;
  std::vector<WalkResult> alone;
  for (const auto& member : members) {
    WalkRun run;
    run.steps = 8;
    run.fps = 1.0 / crowd->frame_time_s();
    run.start = member.start;
    alone.push_back(simulate_walk(d.gaits[member.gait], run));
    ASSERT_GT(alone.back().clip.frames.size(), frames);
  }
  auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  for (std::size_t k = 0; k <= frames; ++k) {
    if (k > 0) crowd->step_frame();
    for (std::size_t i = 0; i < members.size(); ++i) {
      const auto pose = crowd->frame(i);
      const auto& want = alone[i].clip.frames[k];
      ASSERT_TRUE(same(pose.root.x, want.root.x) && same(pose.root.y, want.root.y)) << i << " at frame " << k;
      for (std::size_t side = 0; side < 2; ++side) {
        const auto& p = pose.legs[side];
        const auto& q = want.legs[side];
        ASSERT_TRUE(same(p.toe.x, q.toe.x) && same(p.toe.y, q.toe.y) && same(p.knee_deg, q.knee_deg) &&
                    same(p.ankle_deg, q.ankle_deg) && p.contact == q.contact)
            << i << " at frame " << k;
      }
    }
  }
  // The starts differ: the crowd is spread along the terrain.
  EXPECT_GT(alone[1].clip.frames[0].root.x, alone[0].clip.frames[0].root.x + 0.5);
}

TEST(StartX, TheCrowdRejectsAStartOffTheTerrain) {
  auto stairs = world::Terrain::build(spec("stairs:0.15:0.30:8"));
  ASSERT_TRUE(stairs.ok());
  CrowdDescription d;
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  d.gaits.push_back(Gait::build(settings, *stairs, builtin_set("default")).value());
  d.members.push_back({0, {false, 0, 1.0}});
  d.members.push_back({0, {false, 0, -1.0}});
  d.members.push_back({0, {false, 0, 100.0}});
  auto crowd = Crowd::build(std::move(d));
  ASSERT_FALSE(crowd.ok());
  ASSERT_EQ(crowd.errors().size(), 2u);
  EXPECT_EQ(crowd.errors()[0].message.rfind("members[1].start x: expected metres along the terrain from 0 to", 0), 0u);
  EXPECT_EQ(crowd.errors()[1].message.rfind("members[2].start x:", 0), 0u);
}


// A random start at x: the lowest foot point on the ground there and none below it, then the usual
// physical checks (as for a random start at 0, tests/gait/start_pose_test.cpp).
class RandomStartX : public ::testing::TestWithParam<int> {};

TEST_P(RandomStartX, StandsOnTheGroundThereAndWalksOn) {
  // Seed 35 at 4.05 m on the stairs stands on its heel with the toes bent down: they no longer are (a random
  // pose's toes never bend below the sole), else the stance that rolls the foot flat dug them 8.5 mm in.
  const char* terrains[] = {"flat", "slope:6", "stairs:0.15:0.30:8"};
  const char* terrain_spec = terrains[GetParam() % 3];
  WalkCase c{terrain_spec, body::from_height(1.75), spec(terrain_spec)};
  c.start = {true, static_cast<std::uint64_t>(GetParam()), 2.3 + 0.05 * GetParam()};  // up to 4.25 m
  c.steps = 6;
  const auto judged = run_and_judge(c);
  EXPECT_FALSE(judged.walk.stalled) << terrain_spec;
  EXPECT_LE(judged.checks.max_penetration_m, 0.005) << terrain_spec;
  EXPECT_LE(judged.checks.max_support_float_m, 0.010) << terrain_spec;
  EXPECT_GT(judged.gait.progress_m, 1.0) << terrain_spec;
  EXPECT_LE(judged.walk.clip.frames.front().root.x, c.start.x_m);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomStartX, ::testing::Range(1, 40));

}  // namespace
}  // namespace fuzzygait::gait::testing
