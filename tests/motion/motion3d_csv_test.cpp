// motion3d.csv read back: a walk's file round trips to the micrometre, and every malformed file is an error
// that names file:line:column and what was expected.
#include "fuzzygait/motion/motion3d_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "fuzzygait/motion/motion_csv.hpp"
#include "synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

// One row of 70 columns: every coordinate `value`, the contacts as given.
std::string row(const std::string& frame, const std::string& time, const std::string& value = "0.5",
                const std::string& left = "1", const std::string& right = "0") {
  std::string out = frame + "," + time;
  for (std::size_t i = 0; i < 3 * kBodyPoints3d; ++i) out += "," + value;
  return out + "," + left + "," + right;
}

std::string three_frames() {
  return motion3d_csv_header() + "\n" + row("0", "0.000000") + "\n" + row("1", "0.016667") + "\n" +
         row("2", "0.033333") + "\n";
}

// The 1-based column where field `field` (from 0) of `line` starts.
std::size_t column_of(const std::string& line, std::size_t field) {
  std::size_t at = 0;
  for (std::size_t k = 0; k < field; ++k) at = line.find(',', at) + 1;
  return at + 1;
}

// `text` with field `field` of line `line` (1-based; 1 is the header) replaced by `value`.
std::string with_field(const std::string& text, std::size_t line, std::size_t field,
                       const std::string& value) {
  std::size_t start = 0;
  for (std::size_t k = 1; k < line; ++k) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  std::string row_text = text.substr(start, end - start);
  const std::size_t from = column_of(row_text, field) - 1;
  const std::size_t to = std::min(row_text.find(',', from), row_text.size());
  row_text.replace(from, to - from, value);
  return text.substr(0, start) + row_text + text.substr(end);
}

// The messages of a rejected text, one per line.
std::string errors_of(const std::string& text, const std::string& name = "m3.csv") {
  const auto result = parse_motion3d_csv(text, name);
  EXPECT_FALSE(result.ok());
  return result.ok() ? std::string() : to_string(result.errors());
}

// The column of field `field` in a row of three_frames().
std::string at(std::size_t line, std::size_t field) {
  return "m3.csv:" + std::to_string(line) + ":" + std::to_string(column_of(row("1", "0.016667"), field)) +
         ": ";
}

TEST(Motion3dCsvReader, AWalkRoundTripsToTheMicrometre) {
  const Clip clip = testing::make_synthetic_walk({.fps = 100.0, .strides = 2});
  const AnimatedSkeleton skeleton = build_animated_skeleton(clip);
  const auto back = parse_motion3d_csv(format_motion3d_csv(clip, skeleton), "motion3d.csv");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  ASSERT_EQ(back->time_s.size(), clip.frames.size());
  ASSERT_EQ(back->points.size(), clip.frames.size());
  ASSERT_EQ(back->contacts.size(), clip.frames.size());
  bool both_contacts_seen[2][2] = {};
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    EXPECT_EQ(back->time_s[f], clip.frames[f].time_s) << f;
    const auto points = body_points_3d(skeleton, f);
    for (std::size_t p = 0; p < kBodyPoints3d; ++p) {
      EXPECT_NEAR(back->points[f][p].x, points[p].x, 5e-7) << f << " " << body_point_names_3d()[p];
      EXPECT_NEAR(back->points[f][p].y, points[p].y, 5e-7) << f << " " << body_point_names_3d()[p];
      EXPECT_NEAR(back->points[f][p].z, points[p].z, 5e-7) << f << " " << body_point_names_3d()[p];
    }
    for (std::size_t side = 0; side < 2; ++side) {
      EXPECT_EQ(back->contacts[f][side], clip.frames[f].legs[side].contact) << f;
      both_contacts_seen[side][back->contacts[f][side]] = true;
    }
  }
  for (const auto& side : both_contacts_seen) EXPECT_TRUE(side[0] && side[1]);  // each foot lands and lifts
}

TEST(Motion3dCsvReader, ReadsTheWrittenFile) {
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_motion3d_csv_test" / "motion3d.csv";
  const Clip clip = testing::make_synthetic_walk({.fps = 30.0, .strides = 1});
  ASSERT_EQ(write_motion3d_csv(path, clip), "");
  const auto back = read_motion3d_csv(path);
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_EQ(back->time_s.size(), clip.frames.size());
  std::filesystem::remove_all(path.parent_path());
}

TEST(Motion3dCsvReader, AcceptsCrLfLineBreaksAndNoFinalBreak) {
  std::string text = three_frames();
  text.pop_back();
  EXPECT_TRUE(parse_motion3d_csv(text, "m3.csv").ok());
  std::string crlf;
  for (const char c : three_frames()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto back = parse_motion3d_csv(crlf, "m3.csv");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_EQ(back->time_s.size(), 3u);
  EXPECT_EQ(back->points[2][21].z, 0.5);
  EXPECT_TRUE(back->contacts[1][kLeft]);
  EXPECT_FALSE(back->contacts[1][kRight]);
}

TEST(Motion3dCsvReader, AnEmptyOrMissingFileIsAnError) {
  EXPECT_NE(errors_of("").find("m3.csv:1:1: expected the motion3d.csv header, found an empty file"),
            std::string::npos);
  const auto missing = read_motion3d_csv("/nonexistent/motion3d.csv");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.errors().front().to_string().find("/nonexistent/motion3d.csv: cannot read: no such file"),
            std::string::npos)
      << missing.errors().front().to_string();
}

TEST(Motion3dCsvReader, TheHeaderMustBeTheWrittenOneExactly) {
  const std::string header = motion3d_csv_header();
  std::string renamed = three_frames();
  renamed.replace(renamed.find("L_knee_y"), 8, "L_knie_y");
  EXPECT_NE(errors_of(renamed).find("m3.csv:1:" + std::to_string(header.find("L_knee_y") + 1) +
                                    ": expected header column 10 'L_knee_y', found 'L_knie_y'"),
            std::string::npos)
      << errors_of(renamed);
  std::string spaced = three_frames();
  spaced.insert(header.find("time_s"), " ");
  EXPECT_NE(errors_of(spaced).find("m3.csv:1:7: expected the header exactly as written, without spaces"),
            std::string::npos)
      << errors_of(spaced);
  const std::string short_header = three_frames().replace(header.size() - 10, 10, "");
  EXPECT_NE(errors_of(short_header)
                .find("m3.csv:1:" + std::to_string(header.size() - 9) +
                      ": header ends early: expected column 70 'R_contact' (motion3d.csv has 70 columns)"),
            std::string::npos)
      << errors_of(short_header);
  std::string long_header = three_frames();
  long_header.insert(header.size(), ",extra");
  EXPECT_NE(errors_of(long_header)
                .find("m3.csv:1:" + std::to_string(header.size() + 2) +
                      ": expected the header to end after 'R_contact' (70 columns)"),
            std::string::npos)
      << errors_of(long_header);
  EXPECT_NE(errors_of(motion_csv_header() + "\n").find("m3.csv:1:"), std::string::npos);  // the sagittal file
}

TEST(Motion3dCsvReader, AHeaderWithoutRowsIsAnError) {
  EXPECT_NE(errors_of(motion3d_csv_header() + "\n").find("m3.csv:2:1: expected at least one frame row"),
            std::string::npos);
  EXPECT_NE(errors_of(motion3d_csv_header()).find("m3.csv:2:1: expected at least one frame row"),
            std::string::npos);
}

TEST(Motion3dCsvReader, ARowOfTheWrongColumnCountIsAnError) {
  const std::string text = three_frames();
  const std::string one_short = row("1", "0.016667").substr(0, row("1", "0.016667").rfind(','));
  const std::string short_text = motion3d_csv_header() + "\n" + row("0", "0") + "\n" + one_short + "\n";
  EXPECT_NE(errors_of(short_text)
                .find("m3.csv:3:" + std::to_string(one_short.size() + 1) +
                      ": expected 70 comma-separated columns as in the header, found 69"),
            std::string::npos)
      << errors_of(short_text);
  const std::string long_text = motion3d_csv_header() + "\n" + row("0", "0") + ",7\n";
  EXPECT_NE(errors_of(long_text).find("m3.csv:2:" + std::to_string(row("0", "0").size() + 2) +
                                      ": expected 70 comma-separated columns as in the header, found 71"),
            std::string::npos)
      << errors_of(long_text);
  const std::string blank_inside =
      motion3d_csv_header() + "\n" + row("0", "0") + "\n\n" + row("2", "1") + "\n";
  EXPECT_NE(errors_of(blank_inside)
                .find("m3.csv:3:1: expected 70 comma-separated columns as in the header, found 1"),
            std::string::npos)
      << errors_of(blank_inside);
}

TEST(Motion3dCsvReader, AValueThatIsNotAFiniteNumberIsAnError) {
  const std::string text = three_frames();
  // Field 3 is pelvis_y, field 1 time_s, field 68 L_contact.
  EXPECT_NE(
      errors_of(with_field(text, 3, 3, "abc")).find(at(3, 3) + "expected a number for pelvis_y, found 'abc'"),
      std::string::npos)
      << errors_of(with_field(text, 3, 3, "abc"));
  EXPECT_NE(
      errors_of(with_field(text, 2, 3, "nan")).find(at(2, 3) + "expected a number for pelvis_y, found 'nan'"),
      std::string::npos);
  EXPECT_NE(
      errors_of(with_field(text, 4, 4, "inf")).find(at(4, 4) + "expected a number for pelvis_z, found 'inf'"),
      std::string::npos);
  EXPECT_NE(errors_of(with_field(text, 2, 1, "1e999"))
                .find(at(2, 1) + "expected a number for time_s, found '1e999'"),
            std::string::npos);
  EXPECT_NE(errors_of(with_field(text, 2, 5, "")).find(at(2, 5) + "expected a number for L_hip_x, found ''"),
            std::string::npos);
}

TEST(Motion3dCsvReader, ACoordinateBeyondAMillionMetresIsAnError) {
  const std::string text = three_frames();
  EXPECT_TRUE(parse_motion3d_csv(with_field(text, 2, 67, "-1000000"), "m3.csv").ok());
  EXPECT_NE(errors_of(with_field(text, 2, 67, "-1000000.5"))
                .find(at(2, 67) + "expected R_wrist_z within 1e6 m of the origin, found '-1000000.5'"),
            std::string::npos)
      << errors_of(with_field(text, 2, 67, "-1000000.5"));
  EXPECT_NE(errors_of(with_field(text, 3, 2, "2e6")).find(at(3, 2) + "expected pelvis_x within 1e6 m"),
            std::string::npos);
}

TEST(Motion3dCsvReader, FrameNumbersMustCountFromZero) {
  const std::string text = three_frames();
  EXPECT_NE(errors_of(with_field(text, 2, 0, "1"))
                .find("m3.csv:2:1: expected frame number 0 (0, 1, 2, ... from the first row), found '1'"),
            std::string::npos)
      << errors_of(with_field(text, 2, 0, "1"));
  EXPECT_NE(errors_of(with_field(text, 4, 0, "3")).find("m3.csv:4:1: expected frame number 2"),
            std::string::npos);
  EXPECT_NE(errors_of(with_field(text, 3, 0, "1.0")).find("m3.csv:3:1: expected frame number 1"),
            std::string::npos);
  EXPECT_NE(errors_of(with_field(text, 3, 0, "-1")).find("m3.csv:3:1: expected frame number 1"),
            std::string::npos);
}

TEST(Motion3dCsvReader, TimeMustIncrease) {
  const std::string text = three_frames();
  EXPECT_NE(errors_of(with_field(text, 4, 1, "0.016667"))
                .find(at(4, 1) + "expected time_s to increase from row to row, found '0.016667'"),
            std::string::npos)
      << errors_of(with_field(text, 4, 1, "0.016667"));
  EXPECT_NE(errors_of(with_field(text, 3, 1, "-0.5")).find(at(3, 1) + "expected time_s to increase"),
            std::string::npos);
}

TEST(Motion3dCsvReader, ContactsMustBeZeroOrOne) {
  const std::string text = three_frames();
  EXPECT_NE(errors_of(with_field(text, 2, 68, "2"))
                .find(at(2, 68) + "expected a contact flag 0 or 1 for L_contact, found '2'"),
            std::string::npos)
      << errors_of(with_field(text, 2, 68, "2"));
  EXPECT_NE(errors_of(with_field(text, 3, 69, "0.5"))
                .find(at(3, 69) + "expected a contact flag 0 or 1 for R_contact, found '0.5'"),
            std::string::npos);
}

TEST(Motion3dCsvReader, ReportsEveryBadRowAtOnce) {
  std::string text = with_field(with_field(three_frames(), 2, 3, "abc"), 4, 68, "7");
  const auto result = parse_motion3d_csv(text, "m3.csv");
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 2u) << to_string(result.errors());
  EXPECT_EQ(result.errors()[0].line, 2u);
  EXPECT_EQ(result.errors()[1].line, 4u);
}

}  // namespace
}  // namespace fuzzygait::motion
