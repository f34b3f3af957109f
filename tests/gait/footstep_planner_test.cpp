// The footstep planner: the requested step on level ground, the whole foot on one piece of ground, one
// tread per step on stairs with the toes clear of the riser going up and the heel clear of it going down.
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/footstep_planner.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::gait {
namespace {

world::Terrain terrain(const char* spec) { return world::Terrain::build(world::parse_terrain_spec(spec).value()).value(); }

TEST(FootstepPlanner, LevelGroundGetsTheRequestedStep) {
  const auto t = terrain("flat");
  const auto body = body::from_height(1.75);
  const auto step = plan_footstep(t, body, 0.3, 0.7);
  EXPECT_DOUBLE_EQ(step.heel_x, 1.0);
  EXPECT_EQ(step.landing, LandingPoint::kHeel);
  EXPECT_DOUBLE_EQ(step.point.y, 0.0);
}

TEST(FootstepPlanner, AFootNeverStraddlesAKink) {
  const auto t = terrain("slope:12");  // the slope begins at x = 2
  const auto body = body::from_height(1.75);
  for (double stance = 0.5; stance < 2.5; stance += 0.05) {
    const auto step = plan_footstep(t, body, stance, 0.7);
    const double toe = step.heel_x + body.foot_length_m() * std::cos(step.surface_angle_rad);
    EXPECT_FALSE(step.heel_x < 2.0 && toe > 2.0) << "stance " << stance << " heel " << step.heel_x;
  }
}

TEST(FootstepPlanner, StairsUpOneTreadPerStepToesClearOfTheRiser) {
  const auto t = terrain("stairs:0.17:0.28:6");
  const auto body = body::from_height(1.75);
  double heel = 1.4;
  for (int k = 0; k < 6; ++k) {
    const auto step = plan_footstep(t, body, heel, 0.7);
    const auto& f = t.features()[step.feature];
    if (f.type == world::FeatureType::kTread) {
      EXPECT_EQ(step.landing, LandingPoint::kBall);
      const double toe = step.heel_x + body.foot_length_m();
      EXPECT_LE(toe, f.x_end - 0.02 + 1e-9);  // toes clear of the next riser
      EXPECT_GE(step.point.x, f.x_begin);      // the ball on the tread
      EXPECT_DOUBLE_EQ(step.point.y, f.y_begin);
    }
    heel = step.heel_x;
  }
}

TEST(FootstepPlanner, StairsDownHeelClearOfTheRiserBehind) {
  const auto t = terrain("stairs:-0.17:0.28:6");
  const auto body = body::from_height(1.75);
  double heel = 1.4;
  int treads = 0;
  for (int k = 0; k < 8; ++k) {
    const auto step = plan_footstep(t, body, heel, 0.7);
    const auto& f = t.features()[step.feature];
    if (f.type == world::FeatureType::kTread) {
      ++treads;
      EXPECT_GE(step.heel_x, f.x_begin + 0.02 - 1e-9);
      EXPECT_LE(step.point.x, f.x_end);
    }
    EXPECT_GT(step.heel_x, heel);
    heel = step.heel_x;
  }
  EXPECT_GE(treads, 5);
}

TEST(FootstepPlanner, StairsDownATreadShorterThanHeelToBallGetsTheBallNearTheNosing) {
  const auto t = terrain("stairs:-0.16:0.25:5");
  const auto body = body::build_segments_from_lengths(0.40, 0.40, 0.32).value();  // heel to ball 0.24 m
  double heel = 1.4;
  int treads = 0;
  for (int k = 0; k < 7; ++k) {
    const auto step = plan_footstep(t, body, heel, 0.55);
    const auto& f = t.features()[step.feature];
    const bool drop_ahead = step.feature + 1 < t.features().size() && t.features()[step.feature + 1].y_begin < f.y_end;
    if (f.type == world::FeatureType::kTread && drop_ahead) {
      ++treads;
      EXPECT_EQ(step.landing, LandingPoint::kBall);
      EXPECT_NEAR(step.point.x, f.x_end - FootstepRules{}.ball_margin_m, 1e-9);  // not strided over
      EXPECT_DOUBLE_EQ(step.point.y, f.y_begin);
    }
    EXPECT_GT(step.heel_x, heel);
    heel = step.heel_x;
  }
  EXPECT_EQ(treads, 4);
}

TEST(FootstepPlanner, StayAboveDropStopsShortOfTheEdge) {
  const auto t = terrain("stairs:-0.18:0.30:5");  // the top level ends at x = 2
  const auto body = body::from_height(1.75);
  FootstepRules rules;
  const auto down = plan_footstep(t, body, 1.55, 0.7, rules);
  EXPECT_LT(down.point.y, -0.1);  // a step down onto the first tread
  rules.stay_above_drop = true;
  const auto edge = plan_footstep(t, body, 1.55, 0.7, rules);
  EXPECT_DOUBLE_EQ(edge.point.y, 0.0);
  EXPECT_GT(edge.heel_x, 1.55);
  EXPECT_LE(edge.point.x, 2.0);  // the ball still on the top level, the toes may overhang
}

}  // namespace
}  // namespace fuzzygait::gait
