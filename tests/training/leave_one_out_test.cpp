// Learning that carries to a capture it has not seen: for each of the four level captures in ../shared/mocap,
// a set trained on the other three (training::train_from_clips) walks at the held-out capture's step and cadence
// with its body, and is compared with it (training::compare_with_capture). The limits are what the training
// reaches on every fold, a little rounded; the figures are printed for docs/benchmarks.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/training/capture_comparison.hpp"
#include "fuzzygait/training/capture_training.hpp"
#include "fuzzygait/training/set_files.hpp"
#include "hardening/scratch_dir.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::training {
namespace {

const std::vector<std::string> kLevelCaptures{"snu_walk_slow", "snu_walk_normal", "snu_walk_fast", "cmu_02_01_walk"};

motion::Clip capture(const std::string& name) {
  auto bvh = motion::read_bvh(fuzzygait::testing::shared_dir() / "mocap" / (name + ".bvh"));
  EXPECT_TRUE(bvh.ok());
  auto extracted = motion::extract_sagittal(*bvh);
  EXPECT_TRUE(extracted.ok());
  return std::move(extracted->clip);
}

class LeaveOneOut : public ::testing::TestWithParam<std::string> {
 protected:
  fuzzygait::testing::ScratchDir dir_{"leave_one_out"};
};

TEST_P(LeaveOneOut, ASetTrainedOnTheOtherCapturesWalksLikeTheHeldOutOne) {
  std::vector<motion::Clip> clips;
  std::vector<std::string> names;
  for (const auto& name : kLevelCaptures)
    if (name != GetParam()) {
      clips.push_back(capture(name));
      names.push_back(name);
    }
  std::vector<NamedCapture> captures;
  for (std::size_t i = 0; i < clips.size(); ++i) captures.push_back({names[i], &clips[i]});
  const auto from = read_set_files("default");
  ASSERT_TRUE(from.ok());
  const auto trained = train_from_clips(captures, *from);
  ASSERT_TRUE(trained.ok()) << to_string(trained.errors());
  EXPECT_TRUE(trained->follows_speed);
  ASSERT_EQ(write_trained_set(*trained, dir_.path(), trained->report), "");
  const auto set = gait::ControllerSet::load(dir_.path());
  ASSERT_TRUE(set.ok()) << to_string(set.errors());

  const auto held = capture(GetParam());
  const auto c = compare_with_capture(*set, held);
  ASSERT_TRUE(c.ok()) << to_string(c.errors());
  std::printf(
      "held out %s (v / sqrt(g L) %.3f): hip %.1f deg r %.3f, knee %.1f deg r %.3f, ankle %.1f deg r %.3f, "
      "stance %.1f %% (capture %.1f), swing knee peak %.1f (capture %.1f)\n",
      GetParam().c_str(), c->pace.speed, c->hip.rmse_deg, c->hip.r, c->knee.rmse_deg, c->knee.r, c->ankle.rmse_deg,
      c->ankle.r, c->stance_percent, c->capture_stance_percent, c->swing_peak_deg, c->capture_swing_peak_deg);
  EXPECT_LE(c->hip.rmse_deg, 5.0);
  EXPECT_GE(c->hip.r, 0.94);
  EXPECT_LE(c->knee.rmse_deg, 10.0);
  EXPECT_GE(c->knee.r, 0.93);
  EXPECT_GE(c->ankle.r, 0.45);
  EXPECT_NEAR(c->stance_percent, c->capture_stance_percent, 3.0);
  EXPECT_NEAR(c->swing_peak_deg, c->capture_swing_peak_deg, 5.0);
}

INSTANTIATE_TEST_SUITE_P(LevelCaptures, LeaveOneOut, ::testing::ValuesIn(kLevelCaptures),
                         [](const ::testing::TestParamInfo<std::string>& held) { return held.param; });

// The comparison itself: the default set against a capture, through `fuzzygait compare`.
TEST(CompareCommand, PrintsTheFiguresOfTheSetAgainstTheCapture) {
  const auto bvh = fuzzygait::testing::shared_dir() / "mocap/snu_walk_slow.bvh";
  const auto run = fuzzygait::testing::run_cli("compare --bvh " + bvh.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("steady strides, step 0.514 m at 96.0 steps/min"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("default walked at that pace with the capture's body on level ground"), std::string::npos);
  for (const char* joint : {"  hip    RMSE", "  knee   RMSE", "  ankle  RMSE", "  stance "})
    EXPECT_NE(run.out.find(joint), std::string::npos) << joint << "\n" << run.out;
  const auto pace = pace_of(capture("snu_walk_slow"));
  ASSERT_TRUE(pace.ok());
  EXPECT_NEAR(pace->step_m, 0.514, 0.0005);
  EXPECT_GT(pace->strides, 40u);
}

}  // namespace
}  // namespace fuzzygait::training
