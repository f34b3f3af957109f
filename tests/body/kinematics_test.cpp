#include "fuzzygait/body/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fuzzygait/body/anthropometry.hpp"
#include "support/allocation_counter.hpp"

namespace fuzzygait::body {
namespace {

constexpr double kTol = 1e-12;

void expect_near(Vec2 actual, Vec2 expected, double tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
}

TEST(Kinematics, DirectionIsMeasuredFromTheDownwardVerticalForwardPositive) {
  expect_near(direction_at(0.0), {0.0, -1.0});
  expect_near(direction_at(kPi / 2), {1.0, 0.0});
  expect_near(direction_at(-kPi / 2), {-1.0, 0.0});
  for (double t : {-3.0, -1.0, 0.0, 0.4, 2.9})
    EXPECT_NEAR(angle_of_direction(direction_at(t) * 2.5), t, kTol);
}

TEST(Kinematics, StandingStraightPutsTheHipALegLengthAboveAFlatSole) {
  const SegmentLengths s = from_height(1.8);
  const Vec2 hip{1.0, s.leg_length_m()};
  const LegPoints p = leg_points(s, hip, 0.0, LegAngles{});
  expect_near(p.hip, hip);
  expect_near(p.knee, {1.0, s.leg_length_m() - s.thigh_m});
  expect_near(p.ankle, {1.0, s.ankle_height_m});
  expect_near(p.heel, {1.0 - s.heel_back_m, 0.0});
  expect_near(p.ball, {1.0 + s.ball_forward_m, 0.0});
  expect_near(p.toe, {1.0 + s.ball_forward_m + s.toe_m, 0.0});
}

TEST(Kinematics, HipFlexionSwingsTheThighForwardAndTrunkPitchTakesItBack) {
  const SegmentLengths s;
  const LegPoints flexed = leg_points(s, {0, 1}, 0.0, {kPi / 2, 0, 0, 0});
  expect_near(flexed.knee, {s.thigh_m, 1.0});
  // Pitching the trunk forward by the same angle brings the thigh back to vertical.
  const LegPoints pitched = leg_points(s, {0, 1}, kPi / 2, {kPi / 2, 0, 0, 0});
  expect_near(pitched.knee, {0.0, 1.0 - s.thigh_m});
}

TEST(Kinematics, KneeFlexionSwingsTheShankBack) {
  const SegmentLengths s;
  const LegPoints p = leg_points(s, {0, 0}, 0.0, {0, kPi / 2, 0, 0});
  expect_near(p.ankle, {-s.shank_m, -s.thigh_m});
  // The sole stays perpendicular to the shank: pitched by -90 deg, toes pointing down.
  expect_near(p.ball - p.heel, Vec2{0.0, -1.0} * (s.heel_back_m + s.ball_forward_m));
}

TEST(Kinematics, DorsiflexionLiftsTheToesAndBallExtensionBendsThemUp) {
  const SegmentLengths s;
  const double a = degrees_to_radians(20.0);
  const LegPoints p = leg_points(s, {0, 1}, 0.0, {0, 0, a, 0});
  EXPECT_GT(p.ball.y, p.heel.y);
  EXPECT_NEAR(std::atan2(p.ball.y - p.heel.y, p.ball.x - p.heel.x), a, kTol);
  EXPECT_NEAR(sole_pitch(0.0, {0, 0, a, 0}), a, kTol);
  const LegPoints toes_up = leg_points(s, {0, 1}, 0.0, {0, 0, 0, kPi / 2});
  expect_near(toes_up.toe, toes_up.ball + Vec2{0.0, s.toe_m});
}

TEST(Kinematics, EverySegmentKeepsItsLengthInAnyPose) {
  const SegmentLengths s = from_height(1.2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const double pitch = angle(rng);
    const LegAngles a{angle(rng), angle(rng), angle(rng), angle(rng)};
    const LegPoints p = leg_points(s, {angle(rng), angle(rng)}, pitch, a);
    EXPECT_NEAR(distance(p.hip, p.knee), s.thigh_m, 1e-12);
    EXPECT_NEAR(distance(p.knee, p.ankle), s.shank_m, 1e-12);
    EXPECT_NEAR(distance(p.ball, p.heel), s.heel_back_m + s.ball_forward_m, 1e-12);
    EXPECT_NEAR(distance(p.ball, p.toe), s.toe_m, 1e-12);
    const double ankle_to_heel_sq = s.heel_back_m * s.heel_back_m + s.ankle_height_m * s.ankle_height_m;
    EXPECT_NEAR(distance(p.ankle, p.heel), std::sqrt(ankle_to_heel_sq), 1e-12);
  }
}

TEST(Kinematics, AnkleFromHeelAndBallInvertTheFootChain) {
  const SegmentLengths s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int i = 0; i < 100; ++i) {
    const double pitch = angle(rng);
    const LegAngles a{angle(rng), angle(rng), angle(rng), angle(rng)};
    const LegPoints p = leg_points(s, {0.3, 0.9}, pitch, a);
    const double phi = sole_pitch(pitch, a);
    expect_near(ankle_from_heel(s, p.heel, phi), p.ankle);
    expect_near(ankle_from_ball(s, p.ball, phi), p.ankle);
  }
}

TEST(Kinematics, LegPointsDoesNotAllocate) {
  const SegmentLengths s;
  const long before = testing::allocation_count();
  double sink = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * 1e-4;
    sink += leg_points(s, {t, 1.0}, 0.1, {t, t, -t, t}).toe.x;
    sink += solve_leg_ik(s, {t, 1.0}, 0.1, {t + 0.2, 0.2}, 0.0).angles.knee;
  }
  EXPECT_EQ(testing::allocation_count(), before);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace fuzzygait::body
