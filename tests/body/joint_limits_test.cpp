#include "fuzzygait/body/joint_limits.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace fuzzygait::body {
namespace {

TEST(JointLimits, DefaultsAreTypicalHumanRanges) {
  const JointLimitsDeg d;
  EXPECT_EQ(d.hip.min_deg, -30.0);
  EXPECT_EQ(d.hip.max_deg, 120.0);
  EXPECT_EQ(d.knee.min_deg, 0.0);
  EXPECT_EQ(d.knee.max_deg, 140.0);
  EXPECT_EQ(d.ankle.min_deg, -45.0);
  EXPECT_EQ(d.ankle.max_deg, 30.0);
  EXPECT_EQ(d.ball.min_deg, -10.0);
  EXPECT_EQ(d.ball.max_deg, 60.0);
}

// Winter's walk must fit inside the defaults: knee swing peak 66.6, hip -6.2..22.6, ankle -20.5.
TEST(JointLimits, DefaultsContainANormalWalk) {
  const auto limits = build_joint_limits();
  ASSERT_TRUE(limits.ok());
  const LegAngles walk_extremes[] = {{degrees_to_radians(22.6), degrees_to_radians(66.6),
                                      degrees_to_radians(-20.5), degrees_to_radians(30.0)},
                                     {degrees_to_radians(-6.2), 0.0, degrees_to_radians(10.0), 0.0}};
  for (const auto& pose : walk_extremes) EXPECT_TRUE(within_limits(pose, *limits));
}

TEST(JointLimits, BuildConvertsToRadians) {
  const auto limits = build_joint_limits();
  ASSERT_TRUE(limits.ok());
  EXPECT_DOUBLE_EQ(limits->min.hip, degrees_to_radians(-30.0));
  EXPECT_DOUBLE_EQ(limits->max.knee, degrees_to_radians(140.0));
  EXPECT_DOUBLE_EQ(limits->min.ankle, degrees_to_radians(-45.0));
  EXPECT_DOUBLE_EQ(limits->max.ball, degrees_to_radians(60.0));
}

TEST(JointLimits, ClampHoldsEachJointInsideItsRange) {
  const auto limits = build_joint_limits();
  ASSERT_TRUE(limits.ok());
  const LegAngles wild{3.0, -0.5, 1.0, -1.0};
  const LegAngles clamped = clamp_to_limits(wild, *limits);
  EXPECT_DOUBLE_EQ(clamped.hip, limits->max.hip);
  EXPECT_DOUBLE_EQ(clamped.knee, 0.0);
  EXPECT_DOUBLE_EQ(clamped.ankle, limits->max.ankle);
  EXPECT_DOUBLE_EQ(clamped.ball, limits->min.ball);
  EXPECT_TRUE(within_limits(clamped, *limits));
  EXPECT_FALSE(within_limits(wild, *limits));
  const LegAngles inside{0.1, 0.2, -0.1, 0.3};
  const LegAngles same = clamp_to_limits(inside, *limits);
  EXPECT_EQ(same.hip, inside.hip);
  EXPECT_EQ(same.knee, inside.knee);
  EXPECT_EQ(same.ankle, inside.ankle);
  EXPECT_EQ(same.ball, inside.ball);
}

TEST(JointLimits, ReportsEveryBadRange) {
  JointLimitsDeg d;
  d.hip = {100.0, 10.0};
  d.knee = {0.0, std::numeric_limits<double>::quiet_NaN()};
  d.ball = {-200.0, 60.0};
  const auto limits = build_joint_limits(d);
  ASSERT_FALSE(limits.ok());
  ASSERT_EQ(limits.errors().size(), 3u);
  EXPECT_EQ(limits.errors()[0].message, "hip: minimum 100 deg is above maximum 10 deg");
  EXPECT_EQ(limits.errors()[1].message, "knee: expected finite limits in degrees");
  EXPECT_EQ(limits.errors()[2].message, "ball: expected limits within -180 to 180 deg, got -200 to 60");
}

TEST(JointLimits, AFixedJointIsAllowed) {
  JointLimitsDeg d;
  d.ball = {0.0, 0.0};
  const auto limits = build_joint_limits(d);
  ASSERT_TRUE(limits.ok());
  EXPECT_EQ(clamp_to_limits({0, 0, 0, 0.7}, *limits).ball, 0.0);
}

}  // namespace
}  // namespace fuzzygait::body
