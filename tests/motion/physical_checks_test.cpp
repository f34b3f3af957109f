#include "fuzzygait/motion/physical_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

const TerrainPolyline kFlat = TerrainPolyline::flat(0.0);

TEST(PhysicalChecks, AnExactWalkIsRigidGroundedAndDoesNotSlide) {
  const Clip clip = testing::make_synthetic_walk({});
  const PhysicalChecks checks = check_physics(clip, kFlat);
  EXPECT_LT(checks.max_segment_deviation_m, 1e-9);
  EXPECT_LT(checks.max_penetration_m, 1e-12);
  EXPECT_LT(std::abs(checks.max_support_float_m), 1e-12);
  EXPECT_LT(checks.max_contact_slide_m, 1e-12);
  // Swing height 6 cm sin(pi s): the middle 70 % starts at s = 0.15.
  EXPECT_NEAR(checks.min_swing_toe_clearance_m, 0.06 * std::sin(kPi * 0.15), 2e-3);
  EXPECT_EQ(checks.swings_judged, 8);  // four complete swings per leg
}

TEST(PhysicalChecks, MeasuresASlidingStanceFoot) {
  Clip clip = testing::make_synthetic_walk({});
  // The left foot drifts 1 mm per frame forward during its stance from frame 200 to 259.
  for (std::size_t f = 200; f < 260; ++f) {
    const double shift = 0.001 * static_cast<double>(f - 200);
    for (auto p : {&LegFrame::heel, &LegFrame::ball, &LegFrame::toe, &LegFrame::ankle}) {
      clip.frames[f].legs[kLeft].*p = clip.frames[f].legs[kLeft].*p + Vec2{shift, 0.0};
    }
  }
  const PhysicalChecks checks = check_physics(clip, kFlat);
  EXPECT_NEAR(checks.max_contact_slide_m, 0.059, 1e-9);
  EXPECT_NEAR(checks.max_contact_slide_horizontal_m, 0.059, 1e-9);
}

TEST(PhysicalChecks, MeasuresPenetrationFloatingAndStretching) {
  Clip clip = testing::make_synthetic_walk({});
  clip.frames[120].legs[kLeft].toe.y = -0.013;  // sinks 13 mm
  for (auto p : {&LegFrame::heel, &LegFrame::ball, &LegFrame::toe})
    clip.frames[160].legs[kRight].*p = clip.frames[160].legs[kRight].*p + Vec2{0.0, 0.021};
  ASSERT_TRUE(clip.frames[160].legs[kRight].contact);
  const PhysicalChecks checks = check_physics(clip, kFlat);
  EXPECT_NEAR(checks.max_penetration_m, 0.013, 1e-12);
  EXPECT_NEAR(checks.max_support_float_m, 0.021, 1e-12);
}

TEST(PhysicalChecks, MeasuresAStretchedSegment) {
  Clip clip = testing::make_synthetic_walk({});
  clip.frames[140].legs[kRight].knee = clip.frames[140].legs[kRight].knee + Vec2{0.0, 0.004};
  const double deviation = check_physics(clip, kFlat).max_segment_deviation_m;
  EXPECT_GT(deviation, 0.002);  // the knee moved 4 mm, mostly along the thigh and the shank
  EXPECT_LT(deviation, 0.004 + 1e-9);
}

TEST(PhysicalChecks, OnAStairAPointBelowTheTreadAtItsXIsInTheGround) {
  Clip clip = testing::make_synthetic_walk({.ground_m = 0.0});
  // A riser at x = 100 m (beyond the walk) changes nothing; one right under frame 0's left heel does.
  const TerrainPolyline far({{-10.0, 0.0}, {100.0, 0.0}, {100.0, 0.2}});
  EXPECT_LT(check_physics(clip, far).max_penetration_m, 1e-12);
  const double heel_x = clip.frames[0].legs[kLeft].heel.x;
  const TerrainPolyline step({{-10.0, 0.0}, {heel_x, 0.0}, {heel_x, 0.17}, {heel_x + 0.3, 0.17}});
  EXPECT_NEAR(check_physics(clip, step).max_penetration_m, 0.17, 1e-9);
}

}  // namespace
}  // namespace fuzzygait::motion
