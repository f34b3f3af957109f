// The points a step hands to its pose (StepPoints) are the points the pose computes from the state, bit
// for bit: on every step of walks up and down stairs and slopes, at fine and coarse internal steps, from
// standing and random starts (Crowd writes its poses from them).
#include <gtest/gtest.h>

#include <cstring>
#include <ostream>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::gait {
namespace {

bool same_bits(const motion::Frame& a, const motion::Frame& b) {
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& p = a.legs[side];
    const auto& q = b.legs[side];
    for (auto [u, v] : {std::pair{p.hip, q.hip}, {p.knee, q.knee}, {p.ankle, q.ankle}, {p.heel, q.heel},
                        {p.ball, q.ball}, {p.toe, q.toe}}) {
      if (std::memcmp(&u, &v, sizeof u) != 0) return false;
    }
  }
  return true;
}

struct PointsCase {
  std::string terrain;
  double time_step_s;
};

void PrintTo(const PointsCase& c, std::ostream* os) { *os << c.terrain << " at " << c.time_step_s << " s"; }

class StepPointsTest : public ::testing::TestWithParam<PointsCase> {};

TEST_P(StepPointsTest, PoseFromTheStepsPointsIsThePoseFromTheState) {
  auto scene = world::parse_terrain_spec(GetParam().terrain);
  ASSERT_TRUE(scene.ok()) << to_string(scene.errors());
  auto terrain = world::Terrain::build(scene.value());
  ASSERT_TRUE(terrain.ok());
  auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  auto workspace = set->make_workspace();
  WalkSettings settings;
  settings.body = body::from_height(1.7);
  settings.time_step_s = GetParam().time_step_s;
  auto gait = Gait::build(settings, terrain.value(), set.value());
  ASSERT_TRUE(gait.ok());
  for (const StartPose start : {StartPose{}, StartPose{true, 7, 0.0}}) {
    auto state = gait->start(start);
    int placed = 0, landings = 0;
    const int steps = static_cast<int>(8.0 / GetParam().time_step_s);
    for (int i = 0; i < steps; ++i) {
      StepPoints points;
      gait->step(state, workspace, points);
      placed += points.swing_placed ? 1 : 0;
      landings += state.landed;
      ASSERT_TRUE(same_bits(gait->frame(state, points), gait->frame(state))) << "step " << i;
    }
    // Most steps swing a leg and hand its points over; the walk went on through its landings.
    EXPECT_GT(placed, steps / 2);
    EXPECT_GE(landings, 8);
  }
}

INSTANTIATE_TEST_SUITE_P(Terrains, StepPointsTest,
                         ::testing::Values(PointsCase{"flat", 1.0 / 480.0}, PointsCase{"flat", 1.0 / 60.0},
                                           PointsCase{"slope:8", 1.0 / 120.0}, PointsCase{"slope:-8", 1.0 / 60.0},
                                           PointsCase{"stairs:0.17:0.28:5", 1.0 / 480.0},
                                           PointsCase{"stairs:-0.17:0.28:5", 1.0 / 60.0}));

}  // namespace
}  // namespace fuzzygait::gait
