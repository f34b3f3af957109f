#include "fuzzygait/motion/motion_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "motion/synthetic_walk.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::motion {
namespace {

Clip two_frame_clip() {
  Clip clip = testing::make_synthetic_walk({.fps = 50.0, .strides = 1});
  clip.frames.resize(3);
  return clip;
}

TEST(MotionCsv, HeaderHasTheColumnsOfTheDesignInOrder) {
  const std::string header = motion_csv_header();
  EXPECT_EQ(
      header.rfind("frame,time_s,root_x,root_y,trunk_pitch_deg,L_hip_deg,L_knee_deg,L_ankle_deg,L_ball_deg,"
                   "R_hip_deg,",
                   0),
      0u);
  EXPECT_NE(header.find(",R_ball_deg,L_hip_x,L_hip_y,L_knee_x,"), std::string::npos);
  EXPECT_NE(header.find(",L_toe_y,R_hip_x,"), std::string::npos);
  EXPECT_NE(header.find(",R_toe_x,R_toe_y,L_contact,R_contact"), std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ',') + 1, static_cast<long>(kMotionCsvColumns));
}

TEST(MotionCsv, RoundTripKeepsPositionsWellUnderATenthOfAMillimetre) {
  const Clip clip = testing::make_synthetic_walk({});
  const auto back = parse_motion_csv(format_motion_csv(clip), "walk.csv");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  ASSERT_EQ(back->frames.size(), clip.frames.size());
  EXPECT_NEAR(back->fps, clip.fps, 1e-6);
  double worst_m = 0.0, worst_deg = 0.0;
  for (std::size_t i = 0; i < clip.frames.size(); ++i) {
    const Frame& a = clip.frames[i];
    const Frame& b = back->frames[i];
    worst_m = std::max(worst_m, distance(a.root, b.root));
    for (int side = 0; side < 2; ++side) {
      const LegFrame& la = a.legs[side];
      const LegFrame& lb = b.legs[side];
      for (auto p : {&LegFrame::hip, &LegFrame::knee, &LegFrame::ankle, &LegFrame::heel, &LegFrame::ball,
                     &LegFrame::toe}) {
        worst_m = std::max(worst_m, distance(la.*p, lb.*p));
      }
      for (auto q : {&LegFrame::hip_deg, &LegFrame::knee_deg, &LegFrame::ankle_deg, &LegFrame::ball_deg}) {
        worst_deg = std::max(worst_deg, std::abs(la.*q - lb.*q));
      }
      EXPECT_EQ(la.contact, lb.contact);
    }
  }
  EXPECT_LT(worst_m, 1e-6);  // 0.001 mm
  EXPECT_LT(worst_deg, 1e-4);
}

TEST(MotionCsv, WritesThroughTheAtomicWriterAndReadsTheFileBack) {
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_motion_csv_test" / "motion.csv";
  const Clip clip = two_frame_clip();
  ASSERT_EQ(write_motion_csv(path, clip), "");
  const auto back = read_motion_csv(path);
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_EQ(back->frames.size(), 3u);
  std::filesystem::remove_all(path.parent_path());
}

TEST(MotionCsv, ReportsEveryMalformedRowWithLineAndColumn) {
  std::string text = format_motion_csv(two_frame_clip());
  // Row 2 (line 3): one column short. Row 3 (line 4): a word instead of root_x, and a contact of 2.
  auto lines = std::vector<std::string>();
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  lines[2] = lines[2].substr(0, lines[2].rfind(','));
  {
    auto& row = lines[3];
    const auto first = row.find(',', row.find(',') + 1);
    const auto second = row.find(',', first + 1);
    row = row.substr(0, first + 1) + "abc" + row.substr(second);
    row = row.substr(0, row.rfind(',') + 1) + "2";
  }
  std::string broken;
  for (const auto& line : lines) broken += line + "\n";
  const auto result = parse_motion_csv(broken, "bad.csv");
  ASSERT_FALSE(result.ok());
  const std::string message = to_string(result.errors());
  EXPECT_NE(message.find("bad.csv:3: expected 39 comma-separated columns, found 38"), std::string::npos)
      << message;
  EXPECT_NE(message.find("bad.csv:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a number in column 3, found 'abc'"), std::string::npos) << message;
}

TEST(MotionCsv, RejectsAWrongHeaderNamingTheColumn) {
  std::string text = format_motion_csv(two_frame_clip());
  text.replace(text.find("L_knee_deg"), 10, "L_knie_deg");
  const auto result = parse_motion_csv(text, "m.csv");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors().front().line, 1u);
  EXPECT_NE(result.errors().front().message.find("expected header column 7 'L_knee_deg', found 'L_knie_deg'"),
            std::string::npos)
      << result.errors().front().message;
}

TEST(MotionCsv, RejectsTimeThatDoesNotIncrease) {
  Clip clip = two_frame_clip();
  clip.frames[2].time_s = clip.frames[1].time_s;
  std::string text = format_motion_csv(clip);
  const auto result = parse_motion_csv(text, "m.csv");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(to_string(result.errors()).find("m.csv:4: expected time_s to increase"), std::string::npos);
}

TEST(MotionCsv, RejectsAContactFlagOtherThanZeroOrOne) {
  std::string text = format_motion_csv(two_frame_clip());
  const auto line_end = text.find('\n', text.find('\n') + 1);  // end of the first frame row
  text[line_end - 1] = '2';
  const auto result = parse_motion_csv(text, "m.csv");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(to_string(result.errors()).find("m.csv:2:"), std::string::npos);
  EXPECT_NE(to_string(result.errors()).find("expected a contact flag 0 or 1"), std::string::npos);
}

TEST(MotionCsv, EmptyAndHeaderOnlyFilesAreErrorsNotCrashes) {
  EXPECT_FALSE(parse_motion_csv("", "e.csv").ok());
  EXPECT_FALSE(parse_motion_csv(motion_csv_header() + "\n", "e.csv").ok());
  EXPECT_FALSE(parse_motion_csv("\xff\xfe garbage", "e.csv").ok());
  const auto missing = read_motion_csv("/nonexistent/motion.csv");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.errors().front().to_string().find("/nonexistent/motion.csv"), std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::motion
