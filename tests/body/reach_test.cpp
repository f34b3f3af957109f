// ball_pitch_for_reach: the closed form against a dense search over the pitch.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/body/kinematics.hpp"

namespace fuzzygait::body {
namespace {

double distance_sq(const SegmentLengths& s, Vec2 ball, Vec2 hip, double pitch) {
  const Vec2 d = ankle_from_ball(s, ball, pitch) - hip;
  return dot(d, d);
}

// The largest pitch on a fine grid from highest down that reaches; NaN when none does.
double searched(const SegmentLengths& s, Vec2 ball, Vec2 hip, double reach_sq, double lowest, double highest) {
  constexpr int kSteps = 200000;
  for (int i = 0; i <= kSteps; ++i) {
    const double pitch = highest - (highest - lowest) * i / kSteps;
    if (distance_sq(s, ball, hip, pitch) <= reach_sq) return pitch;
  }
  return std::nan("");
}

TEST(BallPitchForReach, ReachingAtTheHighestPitchKeepsIt) {
  const SegmentLengths s = from_height(1.75);
  const Vec2 ball{0.0, 0.0};
  const Vec2 hip{-0.2, 0.8};
  const double reach = s.thigh_m + s.shank_m;
  EXPECT_EQ(ball_pitch_for_reach(s, ball, hip, reach * reach, -1.0, 0.0), 0.0);
}

TEST(BallPitchForReach, AgreesWithADenseSearchWhereTheHeelMustRise) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> height(1.2, 1.95), hip_x(-0.2, 0.8), hip_y(0.6, 1.0),
      surface(-0.3, 0.3);
  int rising = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const SegmentLengths s = from_height(height(random));
    const Vec2 ball{0.3, 0.05};
    const Vec2 hip{ball.x - hip_x(random), ball.y + hip_y(random) * s.leg_length_m()};
    const double reach = s.thigh_m + s.shank_m;
    const double reach_sq = reach * reach * 0.9998;
    const double highest = surface(random), lowest = highest - 0.9;
    const double closed = ball_pitch_for_reach(s, ball, hip, reach_sq, lowest, highest);
    const double dense = searched(s, ball, hip, reach_sq, lowest, highest);
    if (std::isnan(dense)) {
      EXPECT_TRUE(std::isnan(closed)) << "trial " << trial << ": " << closed;
      ++none;
      continue;
    }
    ASSERT_FALSE(std::isnan(closed)) << "trial " << trial << ": the search found " << dense;
    EXPECT_NEAR(closed, dense, 1e-5) << "trial " << trial;
    if (closed < highest) {
      ++rising;
      // On the boundary: within reach to rounding, and out of reach just above it.
      EXPECT_NEAR(distance_sq(s, ball, hip, closed), reach_sq, 1e-12);
      EXPECT_GT(distance_sq(s, ball, hip, closed + 1e-6), reach_sq);
    }
  }
  EXPECT_GT(rising, 15);  // the cases that matter were exercised
  EXPECT_GT(none, 5);
}

TEST(BallPitchForReach, NonFiniteInputsGiveNaN) {
  const SegmentLengths s = from_height(1.75);
  EXPECT_TRUE(std::isnan(ball_pitch_for_reach(s, {0.0, 0.0}, {std::nan(""), 0.9}, 0.64, -1.0, 0.0)));
  EXPECT_TRUE(std::isnan(ball_pitch_for_reach(s, {0.0, 0.0}, {0.0, 5.0}, 0.64, -1.0, 0.0)));
}

}  // namespace
}  // namespace fuzzygait::body
