// `fuzzygait walk` through the real binary: its files, its defaults and its error messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "support/files3d.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::testing {
namespace {

std::filesystem::path out_dir(const std::string& tag) {
  return std::filesystem::temp_directory_path() / ("fuzzygait_walk_cli_" + tag + std::to_string(::getpid()));
}

TEST(WalkCli, DefaultWalkWritesEveryFile) {
  const auto dir = out_dir("default");
  const auto r = run_cli("walk --steps 6 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"motion.csv", "terrain.csv", "body.json", "motion.bvh", "motion.glb", "motion3d.csv", "ground.obj",
                        "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  auto clip = motion::read_motion_csv(dir / "motion.csv");
  ASSERT_TRUE(clip.ok());
  EXPECT_GT(clip->frames.size(), 100u);
  EXPECT_NE(read_text(dir / "metrics.json").find("median_step_m"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(WalkCli, EveryOptionIsAccepted) {
  const auto dir = out_dir("options");
  const auto r = run_cli("walk --terrain stairs:0.16:0.3:3 --thigh 0.45 --shank 0.42 --foot 0.27 --step 0.65"
                         " --tempo 100 --steps 5 --fps 30 --controllers heavy --start-pose random:4 --knee-lift 1.1"
                         " --toe-clearance 0.03 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto terrain = motion::read_terrain_csv(dir / "terrain.csv");
  ASSERT_TRUE(terrain.ok());
  EXPECT_NEAR(terrain->height_at(10.0), 0.48, 1e-9);
  const auto folder = run_cli("walk --steps 3 --controllers " + (source_dir() / "data/controllers/light").string() +
                              " --out " + dir.string());
  EXPECT_EQ(folder.exit_code, 0) << folder.err;
  std::filesystem::remove_all(dir);
}

// --start-x moves the walk along the terrain: on level ground the same walk, 2.5 m further on; past the
// terrain's end, a usage error that says where a walk may start.
// The 3D body's widths and arms as given: motion3d.csv's points stand that far apart whatever the pose
// (each pair on one rigid segment), body.json records them, and the default body has Winter's proportions.
TEST(WalkCli, WidthsAndArmsShapeTheBody) {
  const auto dir = out_dir("widths");
  const auto r = run_cli("walk --steps 4 --hip-width 0.3 --shoulder-width 0.5 --upper-arm 0.33 --forearm 0.27 --out " +
                         dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto m = read_motion3d((dir / "motion3d.csv").string());
  ASSERT_TRUE(m.problem.empty()) << m.problem;
    for (const std::size_t f : {std::size_t{0}, m.frames.size() / 2, m.frames.size() - 1}) {
    const auto& p = m.frames[f].points;
    const auto apart = [&](const char* a, const char* b) { return norm(p[point_index(a)] - p[point_index(b)]); };
    EXPECT_NEAR(apart("L_hip", "R_hip"), 0.3, 2e-6) << f;
    EXPECT_NEAR(apart("L_shoulder", "R_shoulder"), 0.5, 2e-6) << f;
    EXPECT_NEAR(apart("L_shoulder", "L_elbow"), 0.33, 2e-6) << f;
    EXPECT_NEAR(apart("R_elbow", "R_wrist"), 0.27, 2e-6) << f;
  }
  std::ifstream body_file(dir / "body.json");
  const std::string body((std::istreambuf_iterator<char>(body_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(body.find("\"shoulder_width_m\": 0.5"), std::string::npos) << body;

  const auto plain = run_cli("walk --steps 2 --height 1.8 --out " + dir.string());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto d = read_motion3d((dir / "motion3d.csv").string());
  const auto& p = d.frames[0].points;
  const auto apart = [&](const char* a, const char* b) { return norm(p[point_index(a)] - p[point_index(b)]); };
  const double stature = fuzzygait::body::from_height(1.8).leg_length_m() / 0.53;
  EXPECT_NEAR(apart("L_shoulder", "R_shoulder"), 0.26 * stature, 2e-6);
  EXPECT_NEAR(apart("L_shoulder", "L_elbow"), 0.186 * stature, 2e-6);
  EXPECT_NEAR(apart("L_hip", "R_hip"), 0.17 * fuzzygait::body::from_height(1.8).leg_length_m(), 2e-6);
}

TEST(WalkCli, StartXBeginsTheWalkThere) {
  const auto dir = out_dir("start_x");
  const auto here = run_cli("walk --steps 4 --out " + dir.string());
  ASSERT_EQ(here.exit_code, 0) << here.err;
  auto from_zero = motion::read_motion_csv(dir / "motion.csv");
  ASSERT_TRUE(from_zero.ok());
  const auto there = run_cli("walk --steps 4 --start-x 2.5 --out " + dir.string());
  ASSERT_EQ(there.exit_code, 0) << there.err;
  auto from_there = motion::read_motion_csv(dir / "motion.csv");
  ASSERT_TRUE(from_there.ok());
  ASSERT_FALSE(from_zero->frames.empty());
  ASSERT_FALSE(from_there->frames.empty());
  EXPECT_NEAR(from_there->frames.front().root.x - from_zero->frames.front().root.x, 2.5, 1e-9);
  EXPECT_NEAR(from_there->frames.back().root.x - from_zero->frames.back().root.x, 2.5, 1e-6);
  const auto beyond = run_cli("walk --steps 2 --terrain stairs:0.16:0.3:3 --start-x 50 --out " + dir.string());
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("--start-x: start x: expected"), std::string::npos) << beyond.err;
  std::filesystem::remove_all(dir);
}

TEST(WalkCli, NonsenseArgumentsExitTwoWithAMessage) {
  const auto dir = out_dir("bad").string();
  struct Bad {
    const char* args;
    const char* says;
  };
  for (const auto& bad : {Bad{"--step 0", "--step"}, Bad{"--step -1", "--step"}, Bad{"--height 0", "--height"},
                          Bad{"--height 9", "height"}, Bad{"--fps 0", "--fps"}, Bad{"--steps 0", "--steps"},
                          Bad{"--tempo -5", "--tempo"}, Bad{"--terrain slope:abc", "slope:abc"},
                          Bad{"--terrain stairs:0.17:0.28", "stairs"}, Bad{"--scene /no/such.json", "/no/such.json"},
                          Bad{"--controllers /no/such/set", "/no/such/set"}, Bad{"--start-pose random:x", "random:x"}, Bad{"--start-x -1", "--start-x"}, Bad{"--start-x nan", "--start-x"},
                          Bad{"--thigh 0.4", "--shank"}, Bad{"--steps 100000 --fps 1000", "lower --steps or --fps"}, Bad{"--height 1.7 --thigh 0.4 --shank 0.4 --foot 0.25", "either"},
                          Bad{"--hip-width 5", "--hip-width: expected 0.01 to 3 m"}, Bad{"--forearm 0", "--forearm"},
                          Bad{"--shoulder-width nan", "--shoulder-width"}, Bad{"--upper-arm -0.3", "--upper-arm"}}) {
    const auto r = run_cli(std::string("walk ") + bad.args + " --out " + dir);
    EXPECT_EQ(r.exit_code, 2) << bad.args << ": " << r.err;
    EXPECT_NE(r.err.find(bad.says), std::string::npos) << bad.args << ": " << r.err;
  }
}

TEST(WalkCli, MalformedSceneExitsOneNamingFileAndLine) {
  const auto dir = out_dir("scene");
  std::filesystem::create_directories(dir);
  const auto scene = dir / "scene.json";
  std::ofstream(scene) << "{\n  \"segments\": [\n    {\"type\": \"slope\", \"degrees\": 75, \"length\": 2}\n  ]\n}\n";
  const auto r = run_cli("walk --scene " + scene.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("scene.json:3"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(WalkCli, MalformedControllerExitsOneNamingFileAndLine) {
  const auto dir = out_dir("fll");
  std::filesystem::create_directories(dir);
  std::filesystem::copy(source_dir() / "data/controllers/default", dir / "set");
  std::ofstream(dir / "set" / "knee_lift.fll") << "Engine: knee_lift\nInputVariable alpha\n";
  const auto r = run_cli("walk --controllers " + (dir / "set").string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("knee_lift.fll:2"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(WalkCli, MalformedStyleControllerExitsOneNamingFileAndLine) {
  const auto dir = out_dir("style");
  std::filesystem::create_directories(dir);
  std::filesystem::copy(source_dir() / "data/controllers/default", dir / "set");
  std::ofstream(dir / "set" / "style.fll") << "Engine: style\nInputVariable: pace\n  range: 0 1\n"
                                              "OutputVariable: knee_loading_deg\n  range: 0 45\n";
  const auto r = run_cli("walk --controllers " + (dir / "set").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("style.fll"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("named speed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

// Asked for a speed, the walk says the step and cadence it chose and walks at about that speed.
TEST(WalkCli, ASpeedChoosesTheStepAndTheCadence) {
  const auto dir = out_dir("speed");
  const auto r = run_cli("walk --speed 1.4 --steps 12 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("at 1.4 m/s: step "), std::string::npos) << r.out;
  auto clip = motion::read_motion_csv(dir / "motion.csv");
  ASSERT_TRUE(clip.ok());
  // Over the last six steps, past the start from standing.
  const auto& frames = clip->frames;
  const auto& a = frames[frames.size() / 2];
  const auto& b = frames.back();
  EXPECT_NEAR((b.root.x - a.root.x) / (b.time_s - a.time_s), 1.4, 0.06);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fuzzygait::testing
