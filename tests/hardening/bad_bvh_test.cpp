// Malformed BVH files through `fuzzygait analyze FILE --out DIR`: every one rejected with a message
// naming the file and the line, no crash, no memory or stack exhausted, nothing written.
#include <gtest/gtest.h>

#include <string>

#include "hardening/bad_file.hpp"

namespace fuzzygait::testing {
namespace {

// A small capture-like hierarchy: a root with six channels, a two-joint leg and a one-joint leg.
const char* const kValidBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0.00 0.00 0.00
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftUpLeg
  {
    OFFSET 3.91 -3.8 0.0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT LeftLeg
    {
      OFFSET 0.0 -17.6 0.0
      CHANNELS 1 Xrotation
      End Site
      {
        OFFSET 0.0 -17.1 0.0
      }
    }
  }
  JOINT RightUpLeg
  {
    OFFSET -3.91 -3.8 0.0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0.0 -34.7 0.0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 35.2 0 0 0 0 10 0 0 20 -10 0 0
1 35.1 0.1 1.5 -2 3 12 1 0 25 -8 0 0
2 35.0 0.2 3 -4 6 14 2 0 30 -6 0 1
)";

// A chain `depth` joints deep below the root, with one rotation channel each and a row of zeros.
std::string deep_chain(int depth) {
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < depth; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  text += "End Site\n{\nOFFSET 0 1 0\n}\n" + repeated("}\n", static_cast<std::size_t>(depth) + 1);
  return text + "MOTION\nFrames: 1\nFrame Time: 0.01\n" + repeated("0 ", static_cast<std::size_t>(depth) + 3) + "\n";
}

// `count` sibling joints under the root.
std::string wide_hierarchy(int count) {
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
  for (int i = 0; i < count; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n}\n";
  return text + "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n\n";
}

std::string cut_at(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return text.substr(0, at);
}

const BadFile kBadBvh[] = {
    {"a_billion_frames", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: 1000000000"); }},
    {"frames_1e300", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: 1e300"); }},
    {"frames_nan", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: nan"); }},
    {"frames_negative", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: -3"); }},
    {"frames_fractional", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: 2.5"); }},
    {"more_frames_than_rows", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: 5"); }},
    {"more_rows_than_frames", [](const std::string& v) { return replaced(v, "Frames: 3", "Frames: 2"); }},
    {"nested_20000_deep", [](const std::string&) { return deep_chain(20000); }},
    {"five_thousand_joints", [](const std::string&) { return wide_hierarchy(5000); }},
    {"channel_count_7", [](const std::string& v) {
       return replaced(v, "CHANNELS 1 Xrotation", "CHANNELS 7 Xrotation"); }},
    {"channel_count_above_names", [](const std::string& v) {
       return replaced(v, "CHANNELS 1 Xrotation", "CHANNELS 2 Xrotation"); }},
    {"channel_count_huge", [](const std::string& v) {
       return replaced(v, "CHANNELS 1 Xrotation", "CHANNELS 99999999999999999999 Xrotation"); }},
    {"unknown_channel", [](const std::string& v) {
       return replaced(v, "CHANNELS 1 Xrotation", "CHANNELS 1 Wrotation"); }},
    {"unknown_keyword", [](const std::string& v) { return replaced(v, "JOINT LeftLeg", "JIONT LeftLeg"); }},
    {"short_row", [](const std::string& v) { return replaced(v, "1 35.1 0.1 1.5 -2 3 12 1 0 25 -8 0 0", "1 35.1"); }},
    {"long_row", [](const std::string& v) { return replaced(v, "2 35.0 0.2", "2 35.0 0.2 7 7 7"); }},
    {"word_in_a_row", [](const std::string& v) { return replaced(v, "1 35.1 0.1", "1 thirty 0.1"); }},
    {"value_out_of_range", [](const std::string& v) { return replaced(v, "1 35.1 0.1", "1 1e999 0.1"); }},
    {"value_nan", [](const std::string& v) { return replaced(v, "1 35.1 0.1", "1 nan 0.1"); }},
    {"offset_nan", [](const std::string& v) { return replaced(v, "OFFSET 0.0 -17.6 0.0", "OFFSET 0.0 nan 0.0"); }},
    {"frame_time_zero", [](const std::string& v) { return replaced(v, "Frame Time: 0.0333333", "Frame Time: 0"); }},
    {"frame_time_negative", [](const std::string& v) {
       return replaced(v, "Frame Time: 0.0333333", "Frame Time: -0.03"); }},
    {"frame_time_missing", [](const std::string& v) { return replaced(v, "Frame Time: 0.0333333\n", ""); }},
    {"unclosed_brace", [](const std::string& v) { return cut_at(v, "MOTION"); }},
    {"extra_closing_brace", [](const std::string& v) { return replaced(v, "}\nMOTION", "}\n}\nMOTION"); }},
    {"truncated_in_the_hierarchy", [](const std::string& v) { return cut_at(v, "Xrotation Yrotation\n    JOINT"); }},
    {"truncated_in_a_row", [](const std::string& v) { return cut_at(v, " -6 0 1\n"); }},
    {"megabyte_line", [](const std::string& v) { return replaced(v, "JOINT LeftLeg", "JOINT " + std::string(3 << 20, 'L')); }},
    {"binary_junk", [](const std::string&) { return binary_junk(4096, 4); }},
    {"binary_after_the_header", [](const std::string&) { return "HIERARCHY\n" + binary_junk(4096, 5); }},
    {"empty_file", [](const std::string&) { return std::string(); }, false},
};

class BadBvh : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadBvh, IsRejectedWithFileAndLine) {
  const ScratchDir dir("bvh");
  const auto file = dir / "capture.bvh";
  write_text(file, GetParam().make(kValidBvh));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("analyze " + quoted(file) + " --out " + quoted(out));
  expect_rejected(result, file, GetParam().names_a_line, out);
}

// `fuzzygait compare` reads the capture with the same reader and says the same.
TEST_P(BadBvh, IsRejectedByCompareWithFileAndLine) {
  const ScratchDir dir("bvh_compare");
  const auto file = dir / "capture.bvh";
  write_text(file, GetParam().make(kValidBvh));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("compare --bvh " + quoted(file));
  expect_rejected(result, file, GetParam().names_a_line, out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadBvh, ::testing::ValuesIn(kBadBvh), bad_file_name);

}  // namespace
}  // namespace fuzzygait::testing
