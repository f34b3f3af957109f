// `fuzzygait train` on several captures of one walker at different speeds (training::train_from_clips).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fuzzygait/gait/controller_set.hpp"
#include "support/paths.hpp"
#include "hardening/scratch_dir.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::training {
namespace {

namespace fs = std::filesystem;
using fuzzygait::testing::read_text;
using fuzzygait::testing::run_cli;
using fuzzygait::testing::shared_dir;

class TrainCaptures : public ::testing::Test {
 protected:
  fuzzygait::testing::ScratchDir dir_{"train_captures"};
};

// Two captures of one walker at two speeds: one set, whose style controller gives each capture's stance at
// its speed and the mean between; style.json keeps only what a walk asked for no speed needs.
TEST_F(TrainCaptures, TwoCapturesAtTwoSpeedsGiveAStyleThatFollowsTheSpeed) {
  const auto slow = shared_dir() / "mocap/snu_walk_slow.bvh", fast = shared_dir() / "mocap/snu_walk_fast.bvh";
  const auto out = dir_ / "two";
  const auto run = run_cli("train --bvh " + slow.string() + " --bvh " + fast.string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("2 captures: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("snu_walk_slow: walk calibration: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("style controller: the key poses at the captures' speeds"), std::string::npos) << run.out;
  const std::string style = read_text(out / "style.json");
  EXPECT_EQ(style.find("double_support_share"), std::string::npos) << style;
  // The starting set's frontal controller goes with the trained set, unchanged.
  EXPECT_EQ(read_text(out / "frontal.fll"), read_text(fuzzygait::testing::source_dir() / "data/controllers/default/frontal.fll"));
  const std::string fll = read_text(out / "style.fll");
  EXPECT_NE(fll.find("rule: if speed is snu_walk_slow_1 then step_length_leg_lengths is snu_walk_slow_1"),
            std::string::npos);
  // The speeds the report gives, and each capture's stance (2 stance - 1 per step) at its own.
  const auto speed_after = [&](const std::string& name) {
    const auto at = run.out.find(name + " ", run.out.find("style controller:")) + name.size() + 1;
    return std::stod(run.out.substr(at));
  };
  const auto stance_of = [&](const std::string& capture) {
    const auto at = run.out.find("stance ", run.out.find(capture + ": ")) + 7;
    return std::stod(run.out.substr(at)) / 100.0;
  };
  const double v_slow = speed_after("snu_walk_slow_1"), v_fast = speed_after("snu_walk_fast_2");
  EXPECT_LT(v_slow, v_fast);
  const double s_slow = stance_of("snu_walk_slow"), s_fast = stance_of("snu_walk_fast");
  EXPECT_GT(s_slow, s_fast);
  const auto set = gait::ControllerSet::load(out);
  ASSERT_TRUE(set.ok()) << to_string(set.errors());
  EXPECT_TRUE(set->follows_speed("double_support_share"));
  EXPECT_NEAR(set->style_at(v_slow).double_support_share, 2.0 * s_slow - 1.0, 1e-3);
  EXPECT_NEAR(set->style_at(v_fast).double_support_share, 2.0 * s_fast - 1.0, 1e-3);
  EXPECT_NEAR(set->style_at(0.5 * (v_slow + v_fast)).double_support_share, s_slow + s_fast - 1.0, 1e-3);
}

TEST_F(TrainCaptures, TwoCapturesAtOneSpeedAreRefused) {
  const auto normal = shared_dir() / "mocap/snu_walk_normal.bvh";
  const auto run = run_cli("train --bvh " + normal.string() + " --bvh " + normal.string() + " --out " +
                           (dir_ / "same").string());
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("the captures all walk at one speed"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "same" / "style.fll"));
}

}  // namespace
}  // namespace fuzzygait::training
