// The artist's commands through the real binary: outputs, exit statuses and messages.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "render/png_probe.hpp"
#include "render/walk_folder_fixture.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

class ArtistCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per process: CTest runs these tests in parallel processes.
    folder_ = testing::write_synthetic_walk_folder("fuzzygait_test_cli_walk_" + std::to_string(::getpid()));
    ASSERT_FALSE(folder_.empty());
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path out(const std::string& name) const { return folder_ / name; }
  fs::path folder_;
};

TEST_F(ArtistCli, PlotCurvesWritesAPngWithThreePanels) {
  const auto result = run_cli("plot curves " + folder_.string() + " --out " + out("curves.png").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("wrote"), std::string::npos);
  const testing::PngImage image(testing::read_text(out("curves.png")));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 3 * 520);
  for (int panel = 0; panel < 3; ++panel)
    EXPECT_GT(image.distinct_colours(panel * 520 + 100, 120, panel * 520 + 480, 380), 20u) << panel;
}

TEST_F(ArtistCli, PlotCurvesSvg) {
  const auto result = run_cli("plot curves " + folder_.string() + " --out " + out("curves.svg").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(testing::read_text(out("curves.svg")).find("<svg"), std::string::npos);
}

TEST_F(ArtistCli, PlotCurvesErrors) {
  auto result = run_cli("plot curves /nonexistent/walk --out x.png");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/nonexistent/walk: no such folder"), std::string::npos) << result.err;
  result = run_cli("plot curves " + folder_.string() + " --out x.jpg");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("expected a .png or .svg"), std::string::npos) << result.err;
  // A malformed motion.csv: exit 1 and the file:line of the problem.
  {
    std::string text = testing::read_text(folder_ / "motion.csv");
    const auto third_line = text.find('\n', text.find('\n') + 1) + 1;
    text.insert(third_line, "1,2,oops\n");
    std::FILE* file = std::fopen((folder_ / "motion.csv").c_str(), "w");
    std::fputs(text.c_str(), file);
    std::fclose(file);
  }
  result = run_cli("plot curves " + folder_.string() + " --out " + out("c.png").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("motion.csv:3"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out("c.png")));
}

TEST_F(ArtistCli, PlotCurvesNeedsAStride) {
  fs::remove_all(folder_);
  folder_ = testing::write_synthetic_walk_folder("fuzzygait_test_cli_short_" + std::to_string(::getpid()), 0.3);
  const auto result = run_cli("plot curves " + folder_.string() + " --out " + out("c.png").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no complete stride"), std::string::npos) << result.err;
}

TEST_F(ArtistCli, PlotController) {
  const auto fll = out("ease.fll");
  std::FILE* file = std::fopen(fll.c_str(), "w");
  std::fputs(
      "Engine: ease\nInputVariable: alpha\n  range: 0 1\n  term: start Triangle -0.5 0 0.5\n"
      "  term: end Triangle 0.5 1 1.5\nOutputVariable: velocity\n  range: 0 1\n  aggregation: UnboundedSum\n"
      "  defuzzifier: Centroid 100\n  default: 0\n  term: slow Triangle 0 0.2 0.4\n  term: fast Triangle 0.5 0.8 1.1\n"
      "RuleBlock: r\n  implication: AlgebraicProduct\n  rule: if alpha is start then velocity is fast\n"
      "  rule: if alpha is end then velocity is slow\n",
      file);
  std::fclose(file);
  auto result = run_cli("plot controller " + fll.string() + " --out " + out("ease.png").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const testing::PngImage image(testing::read_text(out("ease.png")));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 3 * 560);
  result = run_cli("plot controller " + out("missing.fll").string() + " --out x.png");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no such file"), std::string::npos);
  file = std::fopen(fll.c_str(), "w");
  std::fputs("Engine: broken\nInputVariable: alpha\n  range: 0 one\n", file);
  std::fclose(file);
  result = run_cli("plot controller " + fll.string() + " --out " + out("bad.png").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("ease.fll:3"), std::string::npos) << result.err;
}

TEST_F(ArtistCli, RenderFilmstripPng) {
  const auto result = run_cli("render " + folder_.string() + " --out " + out("strip.png").string() + " --poses 8 --columns 4");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const testing::PngImage image(testing::read_text(out("strip.png")));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 4 * 264 + 4);
  EXPECT_EQ(image.height(), 2 * 344 + 4);
}

TEST_F(ArtistCli, RenderVideoMp4) {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  const auto result = run_cli("render " + folder_.string() + " --out " + out("walk.mp4").string() +
                              " --fps 10 --width 320 --height 240");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Not a terminal: no progress line in the captured output.
  EXPECT_EQ(result.err, "");
  const auto probe = testing::run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                          "stream=nb_read_frames,width,height -of csv=p=0 " + out("walk.mp4").string());
  EXPECT_EQ(probe.out, "320,240,31\n");  // 3 s at 10 frames per second, first and last included
}

TEST_F(ArtistCli, RenderVideoShowsProgressOnATerminal) {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "script (util-linux) is not on PATH";
  // script(1) gives the command a pseudo-terminal, as a user's shell would.
  const auto result = testing::run_command("script -qec \"" + testing::cli_path() + " render " + folder_.string() +
                                           " --out " + out("tty.mp4").string() +
                                           " --fps 10 --width 160 --height 120\" /dev/null");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("31/31 (100%)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find('\r'), std::string::npos);
}

TEST_F(ArtistCli, RenderErrors) {
  auto result = run_cli("render " + folder_.string() + " --out x.avi");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("FILE.mp4"), std::string::npos);
  result = run_cli("render " + folder_.string() + " --out x.png --poses 0");
  EXPECT_EQ(result.exit_code, 2);
  result = run_cli("render " + folder_.string() + " --out " + out("odd.mp4").string() + " --width 321");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("even"), std::string::npos) << result.err;
  fs::remove(folder_ / "motion.csv");
  result = run_cli("render " + folder_.string() + " --out x.png");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no motion.csv"), std::string::npos);
}

TEST_F(ArtistCli, RenderWithoutTerrainOrBodyFilesStillDraws) {
  fs::remove(folder_ / "terrain.csv");
  fs::remove(folder_ / "body.json");
  const auto result = run_cli("render " + folder_.string() + " --out " + out("strip.png").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
}

}  // namespace
}  // namespace fuzzygait
