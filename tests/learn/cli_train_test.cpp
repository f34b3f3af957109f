// `fuzzygait train`: a capture to a controller set the walk loads, through the real binary.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

class TrainCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fuzzygait_cli_train_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::vector<std::string> rule_lines(const std::string& fll) {
  std::vector<std::string> rules;
  std::istringstream in(fll);
  for (std::string line; std::getline(in, line);)
    if (line.find("rule:") != std::string::npos) rules.push_back(line.substr(line.find("rule:")));
  return rules;
}

// The number after "key": in a flat JSON text (std::regex is avoided: GCC 12 under the sanitizers warns
// inside its internals with -Wmaybe-uninitialized).
double json_number(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\":";
  const auto at = json.find(quoted);
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return 0.0;
  return std::strtod(json.c_str() + at + quoted.size(), nullptr);
}

TEST_F(TrainCommand, LearnsTheStyleAndTheSwingKneeFromACapture) {
  const auto bvh = shared_dir() / "mocap/snu_walk_normal.bvh";
  const auto out = dir_ / "set";
  const auto run = run_cli("train --bvh " + bvh.string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("knee_lift: "), std::string::npos) << run.out;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;  // a level walk it can follow
  for (const char* stem : {"hip_swing", "knee_lift", "knee_reach", "knee_stance", "ankle_swing",
                           "ankle_stance", "ball_swing", "foot_roll", "heel_rise"})
    EXPECT_TRUE(fs::exists(out / (std::string(stem) + ".fll"))) << stem;
  EXPECT_TRUE(fs::exists(out / "report.txt"));
  // The trained files stay the starting set's: its comments and rules as written, the terms reshaped; the
  // report says in words how (where a term now peaks); the style controller goes along.
  const std::string knee_lift = read_text(out / "knee_lift.fll");
  EXPECT_EQ(knee_lift.rfind("# Knee, initial swing: the knee folds to its peak flexion", 0), 0u) << knee_lift;
  EXPECT_NE(knee_lift.find("  # fold quickly to lift the foot clear\n"), std::string::npos) << knee_lift;
  EXPECT_NE(run.out.find("  alpha is center: highest at 0.5 -> "), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out / "style.fll"));

  // The capture's style (fuzzygait analyze on the same file: 94.7 steps/min, 0.69 leg lengths, stance
  // 59-60 %, swing knee peak 66.5-67.6 deg).
  const std::string style = read_text(out / "style.json");
  EXPECT_NEAR(json_number(style, "tempo_steps_per_min"), 95.0, 5.0);
  EXPECT_NEAR(json_number(style, "step_length_leg_lengths"), 0.69, 0.05);
  EXPECT_NEAR(0.5 * (1.0 + json_number(style, "double_support_share")), 0.595, 0.05);
  EXPECT_NEAR(json_number(style, "knee_swing_peak_deg"), 67.0, 8.0);
  // Pre-swing: the knee at toe off as measured (the capture: about 39 deg); then the walk calibration
  // moves it by at most 10 deg, and keeps the toe clearance at 1 cm or more.
  const auto measured_at = run.out.find(" at toe off\n");
  ASSERT_NE(measured_at, std::string::npos) << run.out;
  const auto measured_from = run.out.rfind(' ', measured_at - 1) + 1;
  EXPECT_NEAR(std::stod(run.out.substr(measured_from, measured_at - measured_from)), 39.0, 6.0) << run.out;
  EXPECT_NEAR(json_number(style, "toe_off_knee_deg"), 39.0, 16.0);
  EXPECT_GE(json_number(style, "toe_clearance_m"), 0.01);
  EXPECT_NE(run.out.find("walk calibration: knee curve RMSE "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("limits broken "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("hip_swing: "), std::string::npos) << run.out;

  // The same rules with moved terms.
  const std::string original = read_text(source_dir() / "data/controllers/default/knee_lift.fll");
  const std::string trained = read_text(out / "knee_lift.fll");
  EXPECT_EQ(rule_lines(trained), rule_lines(original));
  EXPECT_NE(trained.find("term: fast Triangle"), std::string::npos);
  EXPECT_EQ(trained.find("term: fast Triangle 1.000 1.500 2.000"), std::string::npos);

  // The walk uses the set; an animator's change to one term changes the walk.
  const auto walk =
      run_cli("walk --controllers " + out.string() + " --steps 6 --out " + (dir_ / "w1").string());
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  std::string edited = trained;
  const auto at = edited.find("term: fast Triangle");
  const auto end = edited.find('\n', at);
  edited.replace(at, end - at, "term: fast Triangle 0.9 1.2 1.6");
  std::ofstream(out / "knee_lift.fll") << edited;
  const auto changed =
      run_cli("walk --controllers " + out.string() + " --steps 6 --out " + (dir_ / "w2").string());
  ASSERT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_NE(read_text(dir_ / "w1/motion.csv"), read_text(dir_ / "w2/motion.csv"));
}

// Winter's stride table instead of a capture: the style of that stride (0.987 s, 1.414 m, toe off 61 %).
TEST_F(TrainCommand, LearnsTheStyleOfAReferenceStrideTable) {
  const auto out = dir_ / "winter";
  const auto run = run_cli("train --curves " + (shared_dir() / "reference/winter2009_stride.csv").string() +
                           " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("knee_lift: kept as it was"), std::string::npos) << run.out;
  const std::string style = read_text(out / "style.json");
  EXPECT_NEAR(json_number(style, "tempo_steps_per_min"), 120.0 / 0.987, 0.5);
  EXPECT_NEAR(json_number(style, "double_support_share"), 2 * 0.61 - 1, 0.011);
  EXPECT_NEAR(json_number(style, "knee_swing_peak_deg"), 66.5, 1.0);
  const auto walk =
      run_cli("walk --controllers " + out.string() + " --steps 4 --out " + (dir_ / "w").string());
  EXPECT_EQ(walk.exit_code, 0) << walk.err;
  const auto both = run_cli("train --curves a.csv --bvh b.bvh --out " + out.string());
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("give --bvh (one capture or several) or --curves (a stride table)"), std::string::npos)
      << both.err;
}

// A capture the heavy set's level walk cannot follow (a 10 degree slope): the closest set is still written,
// with a warning that names how many limits it breaks.
TEST_F(TrainCommand, WarnsWhenTheCalibratedWalkBreaksLimits) {
  const auto out = dir_ / "slope";
  const auto run = run_cli("train --bvh " + (shared_dir() / "mocap/snu_slope_10deg.bvh").string() +
                           " --from heavy --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("warning: no calibrated walk kept every limit"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("report.txt"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(out / "style.json"));
}

TEST_F(TrainCommand, MissingCaptureIsAUsageError) {
  const auto run =
      run_cli("train --bvh " + (dir_ / "none.bvh").string() + " --out " + (dir_ / "set").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("none.bvh: no such file"), std::string::npos) << run.err;
  const auto set = run_cli("train --bvh " + (shared_dir() / "mocap/snu_walk_normal.bvh").string() +
                           " --from nowhere --out " + (dir_ / "set").string());
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_NE(set.err.find("--from nowhere"), std::string::npos) << set.err;
}

}  // namespace
}  // namespace fuzzygait::testing
