#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fuzzygait/render/filmstrip.hpp"
#include "render/png_probe.hpp"
#include "render/synthetic_walk.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::render {
namespace {

namespace fs = std::filesystem;

std::vector<Vec2> stairs_terrain() { return {{-5, 0}, {1.5, 0}, {1.5, 0.17}, {1.8, 0.17}, {1.8, 0.34}, {10, 0.34}}; }

TEST(FilmstripFrames, EvenlySpreadFirstToLast) {
  EXPECT_EQ(filmstrip_frames(121, 5), (std::vector<std::size_t>{0, 30, 60, 90, 120}));
  EXPECT_EQ(filmstrip_frames(3, 12), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(filmstrip_frames(1, 12), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(filmstrip_frames(0, 12).empty());
}

TEST(Filmstrip, EveryCellShowsAFigureOnTheTerrain) {
  const auto clip = testing::synthetic_walk(2.0);
  const auto path = fs::temp_directory_path() / "fuzzygait_test_filmstrip.png";
  FilmstripSettings settings;
  settings.columns = 4;
  settings.rows = 2;
  ASSERT_EQ(render_filmstrip(clip, stairs_terrain(), settings, path), "");
  const testing::PngImage image(testing::read_text(path));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image.width(), 4 * (settings.cell_width_px + 4) + 4);
  EXPECT_EQ(image.height(), 2 * (settings.cell_height_px + 4) + 4);
  for (int cell = 0; cell < 8; ++cell) {
    const int left = 4 + cell % 4 * (settings.cell_width_px + 4);
    const int top = 4 + cell / 4 * (settings.cell_height_px + 4);
    // Figure in the middle third, terrain in the bottom fifth: both drawn, neither blank paper.
    EXPECT_GT(image.distinct_colours(left + 80, top + 60, left + 180, top + 240), 10u) << "cell " << cell;
    EXPECT_GT(image.distinct_colours(left + 10, top + 250, left + 250, top + 336), 2u) << "cell " << cell;
  }
  if (!std::getenv("FUZZYGAIT_KEEP_TEST_IMAGES")) fs::remove(path);
}

TEST(Filmstrip, RefusesAnEmptyClipAndAnUnknownFormat) {
  motion::Clip empty;
  EXPECT_NE(render_filmstrip(empty, stairs_terrain(), {}, fs::temp_directory_path() / "x.png"), "");
  EXPECT_NE(render_filmstrip(testing::synthetic_walk(0.2), stairs_terrain(), {}, "x.gif").find(".png or .svg"),
            std::string::npos);
}

TEST(Video, FrameTimingFollowsTheClip) {
  const auto clip = testing::synthetic_walk(2.0, 60.0);
  EXPECT_EQ(video_frame_count(clip, 30.0), 61u);
  EXPECT_EQ(clip_frame_at(clip, 0.0), 0u);
  EXPECT_EQ(clip_frame_at(clip, 1.0), 60u);
  EXPECT_EQ(clip_frame_at(clip, 99.0), clip.frames.size() - 1);
}

TEST(Video, EncodesAnMp4WithOneFramePerVideoFrame) {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  const auto clip = testing::synthetic_walk(1.0, 60.0);
  const auto path = fs::temp_directory_path() / "fuzzygait_test_walk.mp4";
  VideoSettings settings;
  settings.width_px = 320;
  settings.height_px = 180;
  std::size_t last_done = 0, calls = 0;
  ASSERT_EQ(render_video(clip, stairs_terrain(), settings, path,
                         [&](std::size_t done, std::size_t total) {
                           EXPECT_EQ(total, 31u);
                           last_done = done;
                           ++calls;
                         }),
            "");
  EXPECT_EQ(calls, 31u);
  EXPECT_EQ(last_done, 31u);
  const auto probe = testing::run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height "
      "-of csv=p=0 " + path.string());
  EXPECT_EQ(probe.out, "320,180,31\n");
  fs::remove(path);
}

TEST(Video, ReportsAMissingEncoderAndLeavesNoFile) {
  const auto clip = testing::synthetic_walk(0.2);
  const auto path = fs::temp_directory_path() / "fuzzygait_test_noffmpeg.mp4";
  VideoSettings settings;
  settings.ffmpeg = "fuzzygait-no-such-ffmpeg";
  const std::string error = render_video(clip, stairs_terrain(), settings, path);
  EXPECT_NE(error.find("not found"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
  settings.width_px = 321;
  EXPECT_NE(render_video(clip, stairs_terrain(), settings, path).find("even"), std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::render
