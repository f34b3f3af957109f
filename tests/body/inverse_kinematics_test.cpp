#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/body/kinematics.hpp"

namespace fuzzygait::body {
namespace {

TEST(InverseKinematics, RoundTripsForwardKinematicsForKneesBentForward) {
  for (double height : {0.5, 1.75, 3.0}) {
    const SegmentLengths s = from_height(height);
    std::mt19937 rng(static_cast<unsigned>(height * 100));
    std::uniform_real_distribution<double> hip_angle(-0.6, 2.0), knee_angle(0.0, 2.4), ankle_angle(-0.8, 0.5),
        pitch_angle(-0.4, 0.6);
    for (int i = 0; i < 500; ++i) {
      const double pitch = pitch_angle(rng);
      const LegAngles pose{hip_angle(rng), knee_angle(rng), ankle_angle(rng), 0.3};
      const Vec2 hip{0.4, 1.1};
      const LegPoints p = leg_points(s, hip, pitch, pose);
      const auto ik = solve_leg_ik(s, hip, pitch, p.ankle, sole_pitch(pitch, pose), pose.ball);
      ASSERT_TRUE(ik.reachable);
      EXPECT_GE(ik.angles.knee, 0.0);
      // Forward kinematics of the solution lands on the target with the requested sole (angles may differ
      // by rounding near a straight knee, positions may not).
      const LegPoints q = leg_points(s, hip, pitch, ik.angles);
      EXPECT_NEAR(q.ankle.x, p.ankle.x, 1e-9);
      EXPECT_NEAR(q.ankle.y, p.ankle.y, 1e-9);
      EXPECT_NEAR(q.heel.x, p.heel.x, 1e-9);
      EXPECT_NEAR(q.heel.y, p.heel.y, 1e-9);
      EXPECT_NEAR(q.toe.x, p.toe.x, 1e-9);
      EXPECT_NEAR(q.toe.y, p.toe.y, 1e-9);
      if (pose.knee > 1e-3) {
        EXPECT_NEAR(ik.angles.hip, pose.hip, 1e-7);
        EXPECT_NEAR(ik.angles.knee, pose.knee, 1e-7);
        EXPECT_NEAR(ik.angles.ankle, pose.ankle, 1e-7);
      }
    }
  }
}

TEST(InverseKinematics, TheKneeLiesForwardOfTheHipAnkleLine) {
  const SegmentLengths s;
  const Vec2 hip{0.0, 0.8};
  const auto ik = solve_leg_ik(s, hip, 0.0, {0.1, 0.15}, 0.0);
  ASSERT_TRUE(ik.reachable);
  EXPECT_GT(ik.angles.knee, 0.0);
  const LegPoints p = leg_points(s, hip, 0.0, ik.angles);
  EXPECT_GT(cross(p.ankle - p.hip, p.knee - p.hip), 0.0);  // knee on the forward (counter-clockwise) side
}

TEST(InverseKinematics, StandingStraightIsAStraightLegAtTheReachLimit) {
  const SegmentLengths s;
  const auto ik = solve_leg_ik(s, {0.0, s.leg_length_m()}, 0.0, {0.0, s.ankle_height_m}, 0.0);
  EXPECT_TRUE(ik.reachable);
  EXPECT_NEAR(ik.angles.hip, 0.0, 1e-7);
  EXPECT_NEAR(ik.angles.knee, 0.0, 1e-7);
  EXPECT_NEAR(ik.angles.ankle, 0.0, 1e-7);
}

TEST(InverseKinematics, OutOfReachGivesTheStraightLegPointingAtTheTarget) {
  const SegmentLengths s;
  const Vec2 hip{0.0, 1.0};
  const Vec2 target{0.6, -0.5};
  const double pitch = 0.2;
  const auto ik = solve_leg_ik(s, hip, pitch, target, 0.1);
  EXPECT_FALSE(ik.reachable);
  EXPECT_EQ(ik.angles.knee, 0.0);
  const LegPoints p = leg_points(s, hip, pitch, ik.angles);
  const Vec2 along = (target - hip) * (1.0 / distance(target, hip));
  EXPECT_NEAR(p.ankle.x, hip.x + along.x * (s.thigh_m + s.shank_m), 1e-12);
  EXPECT_NEAR(p.ankle.y, hip.y + along.y * (s.thigh_m + s.shank_m), 1e-12);
  EXPECT_NEAR(sole_pitch(pitch, ik.angles), 0.1, 1e-12);
}

TEST(InverseKinematics, TooCloseFoldsTheKneeTowardTheTarget) {
  SegmentLengths s;
  s.thigh_m = 0.45;
  s.shank_m = 0.40;
  const Vec2 hip{0.0, 1.0};
  const auto ik = solve_leg_ik(s, hip, 0.0, {0.01, 0.98}, 0.0);
  EXPECT_FALSE(ik.reachable);
  EXPECT_NEAR(ik.angles.knee, kPi, 1e-12);
  const LegPoints p = leg_points(s, hip, 0.0, ik.angles);
  EXPECT_NEAR(distance(p.hip, p.ankle), 0.05, 1e-12);
  // A longer shank folds the other way; the ankle still lies toward the target.
  s.thigh_m = 0.40;
  s.shank_m = 0.45;
  const auto other = solve_leg_ik(s, hip, 0.0, {0.01, 0.98}, 0.0);
  const LegPoints q = leg_points(s, hip, 0.0, other.angles);
  EXPECT_GT(dot(q.ankle - hip, Vec2{0.01, -0.02}), 0.0);
}

TEST(InverseKinematics, ATargetOnTheHipStaysFinite) {
  SegmentLengths s;
  s.shank_m = s.thigh_m;
  const auto ik = solve_leg_ik(s, {0.0, 1.0}, 0.3, {0.0, 1.0}, 0.0);
  EXPECT_TRUE(ik.reachable);
  EXPECT_TRUE(std::isfinite(ik.angles.hip));
  EXPECT_NEAR(ik.angles.hip, 0.0, 1e-12);
  EXPECT_NEAR(ik.angles.knee, kPi, 1e-12);
}

TEST(InverseKinematics, KeepsAPlantedHeelFixedWhileThePelvisMoves) {
  const SegmentLengths s;
  const Vec2 heel{0.2, 0.0};
  const double phi = 0.0;
  const Vec2 ankle = ankle_from_heel(s, heel, phi);
  for (double x = -0.25; x <= 0.25; x += 0.05) {
    const Vec2 hip{heel.x + x, 0.8};
    const auto ik = solve_leg_ik(s, hip, 0.05, ankle, phi);
    ASSERT_TRUE(ik.reachable) << x;
    const LegPoints p = leg_points(s, hip, 0.05, ik.angles);
    EXPECT_NEAR(p.heel.x, heel.x, 1e-9);
    EXPECT_NEAR(p.heel.y, heel.y, 1e-9);
    EXPECT_NEAR(p.ball.y, 0.0, 1e-9);
  }
}

TEST(InverseKinematics, ANonFiniteTargetIsFlaggedUnreachable) {
  const SegmentLengths s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(solve_leg_ik(s, {0.0, 1.0}, 0.0, {nan, 0.0}, 0.0).reachable);
  EXPECT_FALSE(
      solve_leg_ik(s, {0.0, 1.0}, 0.0, {0.0, -std::numeric_limits<double>::infinity()}, 0.0).reachable);
}

TEST(InverseKinematics, OddProportionsRoundTripToo) {
  // Long thighs on short shanks and the reverse (the gait matrix uses both).
  for (const auto& [thigh, shank] : {std::pair{0.55, 0.35}, std::pair{0.33, 0.52}}) {
    const auto s = build_segments_from_lengths(thigh, shank, 0.26);
    ASSERT_TRUE(s.ok());
    const Vec2 hip{0.0, 0.8};
    for (double knee = 0.05; knee < 2.5; knee += 0.1) {
      const LegAngles pose{0.3, knee, -0.1, 0.0};
      const LegPoints p = leg_points(*s, hip, 0.0, pose);
      const auto ik = solve_leg_ik(*s, hip, 0.0, p.ankle, sole_pitch(0.0, pose));
      ASSERT_TRUE(ik.reachable) << knee;
      EXPECT_NEAR(ik.angles.knee, knee, 1e-9);
      EXPECT_NEAR(ik.angles.hip, 0.3, 1e-9);
      EXPECT_NEAR(ik.angles.ankle, -0.1, 1e-9);
    }
  }
}

// shank_direction is the direction of solve_leg_ik's shank angle, to rounding, wherever the target lies:
// within reach (its own formula), out of reach, nearer than |thigh - shank|, on the hip.
TEST(InverseKinematics, ShankDirectionIsTheSolvedShanksDirection) {
  for (double height : {0.5, 1.75, 3.0}) {
    SegmentLengths s = from_height(height);
    for (double shank_scale : {1.0, 1.3, 0.7}) {
      s.shank_m = from_height(height).shank_m * shank_scale;
      std::mt19937 rng(static_cast<unsigned>(height * 100 + shank_scale * 10));
      const double leg = s.thigh_m + s.shank_m;
      std::uniform_real_distribution<double> along(-1.2 * leg, 1.2 * leg), pitch_angle(-0.4, 0.6);
      const Vec2 hip{0.4, 1.1};
      int within = 0;
      for (int i = 0; i < 2000; ++i) {
        const double pitch = pitch_angle(rng);
        const Vec2 target = i == 0 ? hip : Vec2{hip.x + along(rng), hip.y + along(rng)};
        const auto ik = solve_leg_ik(s, hip, pitch, target, 0.0);
        within += ik.reachable ? 1 : 0;
        const Vec2 expected = direction_at(shank_angle(pitch, ik.angles));
        const Vec2 got = shank_direction(s, hip, pitch, target);
        // Near a straight knee both lose digits to the cosine's rounding (acos and sqrt alike).
        const double tolerance = ik.angles.knee > 1e-3 ? 1e-12 : 1e-7;
        ASSERT_NEAR(got.x, expected.x, tolerance) << "target " << target.x << ", " << target.y;
        ASSERT_NEAR(got.y, expected.y, tolerance) << "target " << target.x << ", " << target.y;
        ASSERT_NEAR(got.length(), 1.0, 1e-12);
      }
      EXPECT_GT(within, 200);  // the formula's own branch is exercised, not only the fallback
    }
  }
}

}  // namespace
}  // namespace fuzzygait::body
