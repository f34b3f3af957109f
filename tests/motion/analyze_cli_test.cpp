// `fuzzygait analyze` through the real binary: files written, figures printed, errors and exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::motion {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("fuzzygait_analyze_" + std::to_string(::getpid()) + name);
  fs::remove_all(dir);
  return dir;
}

TEST(AnalyzeCli, WritesTheSameFilesAsAWalkForACmuCapture) {
  const fs::path dir = fresh_dir("cmu");
  const auto bvh = testing::shared_dir() / "mocap" / "cmu_02_01_walk.bvh";
  const auto result = testing::run_cli("analyze '" + bvh.string() + "' --out '" + dir.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("unit 0.056444 m"), std::string::npos) << result.out;
  for (const char* file : {"motion.csv", "curves.csv", "events.csv", "metrics.json", "body.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
  }
  const auto clip = read_motion_csv(dir / "motion.csv");
  ASSERT_TRUE(clip.ok()) << to_string(clip.errors());
  EXPECT_EQ(clip->frames.size(), 343u);
  const auto body = read_body_json(dir / "body.json");
  ASSERT_TRUE(body.ok()) << to_string(body.errors());
  EXPECT_NEAR(body->leg_length_m(), 0.86, 0.08);
  const auto metrics = nlohmann::json::parse(testing::read_text(dir / "metrics.json"));
  EXPECT_GT(metrics["stance_fraction_left"].get<double>(), 0.5);
  EXPECT_TRUE(metrics["winter"]["knee"]["r"].is_number());
  const std::string curves = testing::read_text(dir / "curves.csv");
  EXPECT_EQ(
      curves.rfind("percent_stride,L_hip_deg,L_knee_deg,L_ankle_deg,R_hip_deg,R_knee_deg,R_ankle_deg,", 0),
      0u);
  EXPECT_EQ(std::count(curves.begin(), curves.end(), '\n'), 102);
  const std::string events = testing::read_text(dir / "events.csv");
  EXPECT_EQ(events.rfind("frame,time_s,side,event\n", 0), 0u);
  EXPECT_NE(events.find(",L,heel_strike\n"), std::string::npos);
  fs::remove_all(dir);
}

TEST(AnalyzeCli, ContactThresholdsChangeTheDetectedStance) {
  const auto bvh = testing::shared_dir() / "mocap" / "snu_slope_10deg.bvh";
  const fs::path loose = fresh_dir("loose"), strict = fresh_dir("strict");
  ASSERT_EQ(testing::run_cli("analyze '" + bvh.string() + "' --out '" + loose.string() +
                             "' --contact-speed-m-per-s 0.8")
                .exit_code,
            0);
  ASSERT_EQ(testing::run_cli("analyze '" + bvh.string() + "' --out '" + strict.string() +
                             "' --contact-speed-m-per-s 0.3")
                .exit_code,
            0);
  const auto stance = [](const fs::path& dir) {
    return nlohmann::json::parse(testing::read_text(dir / "metrics.json"))["stance_fraction_left"]
        .get<double>();
  };
  EXPECT_GT(stance(loose), stance(strict));
  fs::remove_all(loose);
  fs::remove_all(strict);
}

TEST(AnalyzeCli, AMissingFileOrABadArgumentExitsTwo) {
  const fs::path dir = fresh_dir("bad");
  auto result = testing::run_cli("analyze /nonexistent/walk.bvh --out '" + dir.string() + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/nonexistent/walk.bvh: no such file"), std::string::npos) << result.err;
  const auto bvh = testing::shared_dir() / "mocap" / "snu_slope_10deg.bvh";
  result = testing::run_cli("analyze '" + bvh.string() + "' --out '" + dir.string() + "' --map left_knee");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("expected ROLE=JOINT"), std::string::npos) << result.err;
  result = testing::run_cli("analyze '" + bvh.string() + "' --out '" + dir.string() + "' --unit-m -1");
  EXPECT_EQ(result.exit_code, 2);
  result = testing::run_cli("analyze '" + bvh.string() + "' --out '" + dir.string() +
                            "' --contact-speed-m-per-s 0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--contact-speed-m-per-s: expected a positive number"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(AnalyzeCli, AMalformedCaptureOrAnUnmappableOneExitsOneWithFileAndLine) {
  const fs::path dir = fresh_dir("malformed");
  fs::create_directories(dir);
  const fs::path broken = dir / "broken.bvh";
  {
    std::ofstream out(broken);
    out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n}\n";
  }
  auto result = testing::run_cli("analyze '" + broken.string() + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(broken.string() + ":4:14: expected a number (OFFSET z), found 'zero'"),
            std::string::npos)
      << result.err;
  const auto bvh = testing::shared_dir() / "mocap" / "snu_slope_10deg.bvh";
  result = testing::run_cli("analyze '" + bvh.string() + "' --out '" + (dir / "out").string() +
                            "' --map left_knee=Knee");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("snu_slope_10deg.bvh: mapping: left_knee=Knee: no joint named 'Knee'"),
            std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fuzzygait::motion
