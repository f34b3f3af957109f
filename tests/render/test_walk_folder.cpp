#include <gtest/gtest.h>

#include <filesystem>

#include "fuzzygait/render/walk_folder.hpp"
#include "render/walk_folder_fixture.hpp"

namespace fuzzygait::render {
namespace {

namespace fs = std::filesystem;

TEST(WalkFolder, ReadsMotionTerrainAndBody) {
  const auto folder = testing::write_synthetic_walk_folder("fuzzygait_test_walk_folder");
  auto walk = read_walk_folder(folder);
  ASSERT_TRUE(walk.ok()) << to_string(walk.errors());
  EXPECT_EQ(walk->clip.frames.size(), 181u);
  EXPECT_EQ(walk->terrain.size(), 5u);
  EXPECT_NEAR(walk->clip.body.thigh_m, body::SegmentLengths{}.thigh_m, 1e-9);
  const auto curves = stride_curves(walk->clip);
  EXPECT_TRUE(curves.left && curves.right);
  EXPECT_GE(curves.left_strides, 2u);
  fs::remove_all(folder);
}

TEST(WalkFolder, BodyMeasuredAndGroundLevelWhenTheirFilesAreMissing) {
  const auto folder = testing::write_synthetic_walk_folder("fuzzygait_test_walk_folder_bare");
  fs::remove(folder / "terrain.csv");
  fs::remove(folder / "body.json");
  auto walk = read_walk_folder(folder);
  ASSERT_TRUE(walk.ok()) << to_string(walk.errors());
  EXPECT_NEAR(walk->clip.body.thigh_m, body::SegmentLengths{}.thigh_m, 1e-4);
  EXPECT_NEAR(walk->clip.body.shank_m, body::SegmentLengths{}.shank_m, 1e-4);
  ASSERT_EQ(walk->terrain.size(), 2u);
  EXPECT_EQ(walk->terrain[0].y, walk->terrain[1].y);
  fs::remove_all(folder);
}

TEST(WalkFolder, ReportsEveryBrokenFile) {
  const auto folder = testing::write_synthetic_walk_folder("fuzzygait_test_walk_folder_broken");
  {
    std::FILE* f = std::fopen((folder / "terrain.csv").c_str(), "w");
    std::fputs("x,y\n0,zero\n", f);
    std::fclose(f);
    f = std::fopen((folder / "body.json").c_str(), "w");
    std::fputs("{\"thigh_m\": -1}", f);
    std::fclose(f);
  }
  auto walk = read_walk_folder(folder);
  ASSERT_FALSE(walk.ok());
  const std::string text = to_string(walk.errors());
  EXPECT_NE(text.find("terrain.csv:2"), std::string::npos) << text;
  EXPECT_NE(text.find("body.json"), std::string::npos) << text;
  fs::remove_all(folder);
}

}  // namespace
}  // namespace fuzzygait::render
