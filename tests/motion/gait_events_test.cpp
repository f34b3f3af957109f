#include "fuzzygait/motion/gait_events.hpp"

#include <gtest/gtest.h>

#include "fuzzygait/motion/cycle.hpp"
#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

// Stride 1 s at 100 fps, stance 60 %: left strikes at frames 100, 200, ..., right half a stride earlier.
TEST(GaitEvents, HeelStrikesAndToeOffsComeFromTheContactFlags) {
  const Clip clip = testing::make_synthetic_walk({});
  const GaitEvents events = events_from_contacts(clip);
  EXPECT_EQ(events.legs[kLeft].heel_strikes, (std::vector<std::size_t>{100, 200, 300, 400}));
  EXPECT_EQ(events.legs[kRight].heel_strikes, (std::vector<std::size_t>{50, 150, 250, 350}));
  ASSERT_EQ(events.legs[kLeft].toe_offs.size(), 4u);
  EXPECT_NEAR(static_cast<double>(events.legs[kLeft].toe_offs[1]), 160.0, 1.0);
  const auto strides = strides_of(events.legs[kLeft], kLeft);
  ASSERT_EQ(strides.size(), 3u);
  EXPECT_EQ(strides[0].begin_frame, 100u);
  EXPECT_EQ(strides[0].end_frame, 200u);
  EXPECT_NEAR(static_cast<double>(strides[0].toe_off_frame), 160.0, 1.0);
}

TEST(GaitEvents, StridesWithoutAToeOffAreNotStrides) {
  LegEvents events{{10, 20, 30}, {25}};
  const auto strides = strides_of(events, kRight);
  ASSERT_EQ(strides.size(), 1u);
  EXPECT_EQ(strides[0].begin_frame, 20u);
  EXPECT_EQ(strides[0].side, kRight);
}

TEST(GaitEvents, KinematicDetectionRecoversTheContactsOfAKnownWalk) {
  const Clip truth = testing::make_synthetic_walk({});
  Clip clip = truth;
  for (Frame& f : clip.frames) f.legs[kLeft].contact = f.legs[kRight].contact = false;
  detect_contacts(clip);
  const GaitEvents expected = events_from_contacts(truth);
  const GaitEvents found = events_from_contacts(clip);
  for (int side = 0; side < 2; ++side) {
    ASSERT_EQ(found.legs[side].heel_strikes.size(), expected.legs[side].heel_strikes.size()) << side;
    ASSERT_EQ(found.legs[side].toe_offs.size(), expected.legs[side].toe_offs.size()) << side;
    for (std::size_t k = 0; k < expected.legs[side].heel_strikes.size(); ++k) {
      EXPECT_NEAR(static_cast<double>(found.legs[side].heel_strikes[k]),
                  static_cast<double>(expected.legs[side].heel_strikes[k]), 3.0);
    }
    for (std::size_t k = 0; k < expected.legs[side].toe_offs.size(); ++k) {
      EXPECT_NEAR(static_cast<double>(found.legs[side].toe_offs[k]),
                  static_cast<double>(expected.legs[side].toe_offs[k]), 3.0);
    }
  }
}

TEST(Cycle, NormalizationInterpolatesLinearlyBetweenFrames) {
  std::vector<double> samples(50);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i] = 2.0 * static_cast<double>(i) + 1.0;
  const CycleCurve curve = normalize_cycle(samples, 10, 30);
  EXPECT_DOUBLE_EQ(curve[0], 21.0);
  EXPECT_DOUBLE_EQ(curve[100], 61.0);
  EXPECT_NEAR(curve[37], 2.0 * (10.0 + 0.2 * 37.0) + 1.0, 1e-12);
}

TEST(Cycle, MeanSkipsTheFirstStrideWhenThereAreAtLeastThree) {
  std::vector<double> samples(40, 0.0);
  for (std::size_t i = 0; i < 10; ++i) samples[i] = 100.0;  // the first stride starts from standing
  for (std::size_t i = 10; i < 40; ++i) samples[i] = static_cast<double>(i % 10);
  std::vector<Stride> strides = {{kLeft, 0, 5, 10}, {kLeft, 10, 15, 20}, {kLeft, 20, 25, 30}};
  const CycleCurve mean = mean_cycle(samples, strides);
  EXPECT_DOUBLE_EQ(mean[0], 0.0);
  EXPECT_DOUBLE_EQ(mean[50], 5.0);
  EXPECT_NEAR(mean[99], 0.9, 1e-9);  // 9 -> 0 at 99 %: the standing stride's 100 never enters
  strides.pop_back();
  EXPECT_DOUBLE_EQ(mean_cycle(samples, strides)[0], 50.0);  // two strides: both count
  EXPECT_TRUE(std::isnan(mean_cycle(samples, {})[0]));
}

TEST(Cycle, PercentTablesResampleToOneHundredAndOneSamples) {
  const std::vector<double> percent = {0.0, 50.0, 100.0};
  const std::vector<double> values = {0.0, 10.0, 0.0};
  const CycleCurve curve = resample_percent(percent, values);
  EXPECT_DOUBLE_EQ(curve[25], 5.0);
  EXPECT_DOUBLE_EQ(curve[50], 10.0);
  EXPECT_DOUBLE_EQ(curve[100], 0.0);
}

}  // namespace
}  // namespace fuzzygait::motion
