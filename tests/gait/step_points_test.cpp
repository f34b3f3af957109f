// The points a step hands to its pose (StepPoints) are the points the pose computes from the state, bit
// for bit: on every step of walks up and down stairs and slopes, at fine and coarse internal steps, from
// standing and random starts; and Crowd's pose arrays, written from them, are Gait::frame's on every frame.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <ostream>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/crowd.hpp"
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

// Crowd::write_pose writes the pose arrays without a Frame between: every value of every frame is
// frame()'s, bit for bit, up and down stairs, at a frame per internal step and at eight.
TEST(StepPoints, CrowdPoseArraysAreTheFramesBitForBit) {
  auto scene = world::parse_terrain_spec("stairs:0.17:0.28:5");
  ASSERT_TRUE(scene.ok());
  auto terrain = world::Terrain::build(scene.value());
  ASSERT_TRUE(terrain.ok());
  auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  for (const double time_step : {1.0 / 60.0, 1.0 / 480.0}) {
    CrowdDescription d;
    for (int k = 0; k < 2; ++k) {
      WalkSettings settings;
      settings.body = body::from_height(1.6 + 0.2 * k);
      settings.time_step_s = time_step;
      d.gaits.push_back(*Gait::build(settings, terrain.value(), set.value()));
    }
    for (std::uint32_t i = 0; i < 6; ++i) d.members.push_back({i % 2, {i % 3 == 2, i}});
    auto crowd = Crowd::build(std::move(d));
    ASSERT_TRUE(crowd.ok());
    for (int k = 0; k < 360; ++k) {
      crowd->step_frame();
      for (std::size_t i = 0; i < crowd->size(); ++i) {
        const auto f = crowd->frame(i);
        std::array<double, kCrowdAngles> angles{f.trunk_pitch_deg};
        std::array<double, kCrowdPoints * 2> points{f.root.x, f.root.y};
        std::uint8_t contact = 0;
        for (std::size_t side = 0; side < 2; ++side) {
          const auto& leg = f.legs[side];
          const std::array<double, 4> degrees{leg.hip_deg, leg.knee_deg, leg.ankle_deg, leg.ball_deg};
          const std::array<Vec2, 6> at{leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe};
          for (std::size_t j = 0; j < 4; ++j) angles[1 + 4 * side + j] = degrees[j];
          for (std::size_t j = 0; j < 6; ++j) {
            points[2 + 12 * side + 2 * j] = at[j].x;
            points[3 + 12 * side + 2 * j] = at[j].y;
          }
          if (leg.contact) contact = static_cast<std::uint8_t>(contact | (side == 0 ? kLeftContact : kRightContact));
        }
        ASSERT_EQ(0, std::memcmp(angles.data(), &crowd->joint_angles_deg()[i * kCrowdAngles], sizeof angles))
            << "frame " << k << ", character " << i;
        ASSERT_EQ(0, std::memcmp(points.data(), &crowd->positions_m()[i * kCrowdPoints * 2], sizeof points))
            << "frame " << k << ", character " << i;
        ASSERT_EQ(contact, crowd->contacts()[i]) << "frame " << k << ", character " << i;
      }
    }
    EXPECT_GE(crowd->states()[0].steps, 8u);
  }
}

}  // namespace
}  // namespace fuzzygait::gait
