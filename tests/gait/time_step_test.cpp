// The walk holds its quality at a coarse internal step (WalkSettings::time_step_s). The default
// adult on flat ground at 1/480, 1/120 and 1/60 s keeps the limits against Winter's stride, its
// stance share and swing knee peak, and the physical checks; at 1/60 s slopes and stairs keep the matrix's
// physical checks. Events (stages, toe off by reach, the landing) are resolved inside a step, not at its
// end, so they hold at a step as long as a frame; `fuzzygait walk --time-step` picks the step.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "walk_support.hpp"
#include "winter_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

void expect_physics(const std::string& label, const WalkCase& c, const JudgedWalk& judged) {
  const auto& k = judged.checks;
  std::printf("%s: drift %.2g mm, penetration %.2f mm, float %.2f mm, slide %.2f mm, clearance %.1f mm, frames %zu\n",
              label.c_str(), k.max_segment_deviation_m * 1e3, k.max_penetration_m * 1e3, k.max_support_float_m * 1e3,
              k.max_contact_slide_m * 1e3, k.min_swing_toe_clearance_m * 1e3, judged.clip.frames.size());
  EXPECT_FALSE(judged.walk.stalled) << label;
  EXPECT_EQ(judged.walk.steps_taken, c.steps) << label;
  EXPECT_LT(k.max_segment_deviation_m, 0.001) << label;
  EXPECT_LE(k.max_penetration_m, 0.005) << label;
  EXPECT_LE(k.max_support_float_m, 0.010) << label;
  EXPECT_LE(k.max_contact_slide_m, 0.005) << label;
  EXPECT_GE(k.min_swing_toe_clearance_m, 0.005) << label;
  EXPECT_GT(judged.gait.progress_m, 0.5 * c.steps * judged.requested_step_m * 0.5) << label;
}

// Every frame is a new state: at a step as long as the frame, a frame left for the next step by rounding
// would repeat the one before it.
void expect_no_repeated_frames(const std::string& label, const motion::Clip& clip) {
  int repeats = 0;
  for (std::size_t i = 1; i < clip.frames.size(); ++i) {
    if (clip.frames[i].root.x == clip.frames[i - 1].root.x && clip.frames[i].root.y == clip.frames[i - 1].root.y) ++repeats;
  }
  EXPECT_EQ(repeats, 0) << label;
}

class TimeStep : public ::testing::TestWithParam<int> {};

TEST_P(TimeStep, DefaultAdultKeepsWinterAndPhysics) {
  const int hz = GetParam();
  WalkCase c{"adult", body::from_height(1.75), spec("flat")};
  c.time_step_s = 1.0 / hz;
  const auto judged = run_and_judge(c);
  const std::string label = "flat at 1/" + std::to_string(hz) + " s";
  expect_physics(label, c, judged);
  expect_no_repeated_frames(label, judged.walk.clip);

  const auto w = winter_of(judged);
  std::printf("%s: Winter hip %.2f/%.3f knee %.2f/%.3f ankle %.2f/%.3f; stance %.1f/%.1f %%, swing knee peak %.1f/%.1f\n",
              label.c_str(), w.hip.rmse_deg, w.hip.r, w.knee.rmse_deg, w.knee.r, w.ankle.rmse_deg, w.ankle.r,
              100.0 * judged.gait.stance_fraction[0], 100.0 * judged.gait.stance_fraction[1],
              judged.gait.swing_knee_peak_deg[0], judged.gait.swing_knee_peak_deg[1]);
  expect_winter_limits(label, judged, w);
}

std::string step_name(const ::testing::TestParamInfo<int>& param) { return "1_" + std::to_string(param.param) + "_s"; }

INSTANTIATE_TEST_SUITE_P(Steps, TimeStep, ::testing::Values(480, 120, 60), step_name);

class CoarseTerrain : public ::testing::TestWithParam<const char*> {};

TEST_P(CoarseTerrain, PhysicsHoldsAtOneSixtiethSecond) {
  WalkCase c{GetParam(), body::from_height(1.75), spec(GetParam())};
  c.time_step_s = 1.0 / 60.0;
  c.steps = 14;
  const auto judged = run_and_judge(c);
  expect_physics(std::string(GetParam()) + " at 1/60 s", c, judged);
}

// A GoogleTest name from a terrain spec: ':' '.' '-' become '_' '_' 'm'.
std::string terrain_name(const ::testing::TestParamInfo<const char*>& param) {
  std::string name = param.param;
  for (char& ch : name) {
    if (ch == ':' || ch == '.') ch = '_';
    if (ch == '-') ch = 'm';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(SlopesAndStairs, CoarseTerrain,
                         ::testing::Values("slope:8", "slope:-8", "stairs:0.17:0.28:5", "stairs:-0.17:0.28:5"),
                         terrain_name);

TEST(TimeStepCli, WalkTakesTheStepAndRefusesOneOutOfRange) {
  const auto dir = std::filesystem::temp_directory_path() / ("fuzzygait_time_step_" + std::to_string(::getpid()));
  const auto ok = fuzzygait::testing::run_cli("walk --steps 4 --time-step 0.0166667 --out " + dir.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "motion.csv"));
  std::filesystem::remove_all(dir);
  for (const char* bad : {"0.05", "0.00001", "0", "-0.01", "nan"}) {
    const auto r = fuzzygait::testing::run_cli(std::string("walk --time-step ") + bad + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--time-step: expected 1/10000 to 1/30 s"), std::string::npos) << bad << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace fuzzygait::gait::testing
