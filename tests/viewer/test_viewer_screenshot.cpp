// The real viewer under Xvfb with Mesa: its screenshot shows the character, the terrain and the panels.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/png_probe.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait {
namespace {

namespace fs = std::filesystem;

bool have(const char* program) { return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0; }

TEST(ViewerScreenshot, ShowsCharacterTerrainAndPanels) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  const auto png = fs::temp_directory_path() / "fuzzygait_test_viewer.png";
  fs::remove(png);
  // Mesa's software renderer, so no GPU is needed. Under the sanitized suite, leak checking is off for this
  // one child process: Mesa's driver, unloaded at exit, leaves allocations LeakSanitizer can only report as
  // "<unknown module>" (so tests/hardening/lsan.supp cannot name them); address and UB checks stay on, and
  // the viewer's own model is leak-checked in-process by the ViewerModel tests.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_options = "ASAN_OPTIONS='" + std::string(asan ? asan : "") + ":detect_leaks=0' ";
  const auto result = testing::run_command(asan_options + "LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s '-screen 0 1280x800x24' " +
                                           std::string(FUZZYGAIT_VIEWER) + " --screenshot " + png.string() +
                                           " --frames 40 --width 1280 --window-height 800");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const testing::PngImage image(testing::read_text(png));
  ASSERT_TRUE(image.ok());
  ASSERT_EQ(image.width(), 1280);
  ASSERT_EQ(image.height(), 800);
  // Layout (ui.hpp): the side view 0..409 x 0..431 and the 3D view 409..819 beside it, settings to their
  // right, editor and plots below.
  // The character: the middle of the side view, where the figure stands, has its colours.
  EXPECT_GT(image.distinct_colours(60, 80, 400, 330), 30u);
  // The terrain: the bottom band of the side view is not blank paper.
  EXPECT_GT(image.distinct_colours(20, 340, 400, 425), 3u);
  // The 3D view: the figure in its middle, the shaded and gridded ground in its lower part.
  EXPECT_GT(image.distinct_colours(520, 80, 720, 330), 30u);
  EXPECT_GT(image.distinct_colours(420, 340, 810, 425), 10u);
  // The panels: settings (text and sliders), editor, plots.
  EXPECT_GT(image.distinct_colours(830, 30, 1270, 420), 8u);
  EXPECT_GT(image.distinct_colours(10, 460, 630, 790), 20u);
  EXPECT_GT(image.distinct_colours(650, 460, 1270, 790), 20u);
}

TEST(ViewerScreenshot, BadArgumentsExitTwoAndNoDisplayExitsOne) {
  const auto result = testing::run_command(std::string(FUZZYGAIT_VIEWER) + " --terrain hills");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("expected flat, slope:DEG or stairs:RISE:RUN:COUNT"), std::string::npos) << result.err;
  const auto out_of_range = testing::run_command(std::string(FUZZYGAIT_VIEWER) + " --height 7");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_NE(out_of_range.err.find("--height"), std::string::npos) << out_of_range.err;
  const auto both = testing::run_command(std::string(FUZZYGAIT_VIEWER) + " --terrain flat --scene x.json");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
  const auto scene = fs::temp_directory_path() / ("fuzzygait_viewer_bad_scene_" + std::to_string(::getpid()) + ".json");
  std::ofstream(scene) << "{\"segments\": [{\"type\": \"flat\", \"length\": 1}],\n \"path\": [{\"x\": 0}]}";
  const auto bad_scene = testing::run_command(std::string(FUZZYGAIT_VIEWER) + " --scene " + scene.string());
  fs::remove(scene);
  EXPECT_EQ(bad_scene.exit_code, 1);
  EXPECT_NE(bad_scene.err.find(scene.string() + ":2:11: path[0]: missing key \"z\""), std::string::npos) << bad_scene.err;
  const auto no_display = testing::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(FUZZYGAIT_VIEWER) +
                                               " --screenshot /nonexistent/x.png --frames 1");
  EXPECT_EQ(no_display.exit_code, 1);
  EXPECT_NE(no_display.err.find("cannot open a display"), std::string::npos) << no_display.err;
}

}  // namespace
}  // namespace fuzzygait
