#include "fuzzygait/motion/gait_metrics.hpp"

#include <gtest/gtest.h>

#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

TEST(GaitMetrics, AKnownWalkGivesItsStepCadenceSpeedAndStance) {
  const testing::SyntheticWalk walk{.step_m = 0.6, .stride_s = 1.0, .stance_fraction = 0.6};
  const Clip clip = testing::make_synthetic_walk(walk);
  const GaitMetrics m = measure_gait(clip, events_from_contacts(clip));
  ASSERT_EQ(m.step_lengths_m.size(), 7u);  // R L R L R L R L strikes: 8, all alternating
  for (const double s : m.step_lengths_m) EXPECT_NEAR(s, 0.6, 1e-9);
  EXPECT_NEAR(m.median_step_m, 0.6, 1e-9);
  EXPECT_NEAR(m.cadence_steps_per_min, 120.0, 1e-9);
  EXPECT_NEAR(m.speed_m_per_s, 1.2, 1e-9);
  EXPECT_NEAR(m.progress_m, 4.8, 1e-9);
  EXPECT_NEAR(m.stance_fraction[kLeft], 0.6, 0.011);
  EXPECT_NEAR(m.stance_fraction[kRight], 0.6, 0.011);
  EXPECT_EQ(m.stride_count[kLeft], 3);
  EXPECT_NEAR(m.pelvis_vertical_excursion_m, 0.0, 1e-12);
  EXPECT_GT(m.swing_knee_peak_deg[kLeft], 10.0);
}

TEST(GaitMetrics, PelvisExcursionIgnoresTheRiseOfASlope) {
  Clip clip = testing::make_synthetic_walk({});
  for (Frame& f : clip.frames) f.root.y += 0.1 * f.time_s + 0.02 * std::sin(2.0 * kPi * 2.0 * f.time_s);
  const GaitMetrics m = measure_gait(clip, events_from_contacts(clip));
  EXPECT_NEAR(m.pelvis_vertical_excursion_m, 0.04, 2e-3);  // two bobs per stride of +-2 cm
}

TEST(GaitMetrics, AClipWithoutEventsGivesNaNNotGarbage) {
  Clip clip = testing::make_synthetic_walk({});
  for (Frame& f : clip.frames) f.legs[kLeft].contact = f.legs[kRight].contact = true;
  const GaitMetrics m = measure_gait(clip, events_from_contacts(clip));
  EXPECT_TRUE(m.step_lengths_m.empty());
  EXPECT_TRUE(std::isnan(m.median_step_m));
  EXPECT_TRUE(std::isnan(m.cadence_steps_per_min));
  EXPECT_TRUE(std::isnan(m.stance_fraction[kLeft]));
  EXPECT_EQ(measure_gait(Clip{}, GaitEvents{}).stride_count[kLeft], 0);
}

}  // namespace
}  // namespace fuzzygait::motion
