// An awkward start (random angles within the joint limits) settles into the gait within two strides, and
// the physical checks hold from the first frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

class RandomStart : public ::testing::TestWithParam<int> {};

TEST_P(RandomStart, SettlesWithinTwoStrides) {
  WalkCase c{"random", body::from_height(1.75), spec("flat")};
  c.start = {true, static_cast<std::uint64_t>(GetParam())};
  c.steps = 10;
  const auto judged = run_and_judge(c);
  EXPECT_FALSE(judged.walk.stalled);
  EXPECT_EQ(judged.walk.steps_taken, c.steps);
  EXPECT_LE(judged.checks.max_penetration_m, 0.005);
  EXPECT_LE(judged.checks.max_support_float_m, 0.010);
  EXPECT_LE(judged.checks.max_contact_slide_m, 0.005);
  EXPECT_LT(judged.checks.max_segment_deviation_m, 0.001);
  // After two strides (four steps) every step is the requested one.
  const auto& steps = judged.gait.step_lengths_m;
  ASSERT_GE(steps.size(), 6u);
  for (std::size_t k = 4; k < steps.size(); ++k) {
    EXPECT_NEAR(steps[k], judged.requested_step_m, 0.05 * judged.requested_step_m) << "step " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomStart, ::testing::Range(1, 21));

TEST(RandomStart, TheSameSeedGivesTheSameWalk) {
  WalkCase c{"random", body::from_height(1.6), spec("flat")};
  c.start = {true, 7};
  c.steps = 4;
  const auto a = run_and_judge(c), b = run_and_judge(c);
  ASSERT_EQ(a.walk.clip.frames.size(), b.walk.clip.frames.size());
  EXPECT_EQ(a.walk.clip.frames.back().root, b.walk.clip.frames.back().root);
  c.start.seed = 8;
  EXPECT_NE(run_and_judge(c).walk.clip.frames.front().legs[0].knee_deg, a.walk.clip.frames.front().legs[0].knee_deg);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
