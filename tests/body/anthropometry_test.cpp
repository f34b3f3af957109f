#include "fuzzygait/body/anthropometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "support/paths.hpp"

namespace fuzzygait::body {
namespace {

// The typed-in ratios must be the published ones in the team's reference table.
TEST(Anthropometry, RatiosMatchTheSharedReferenceTable) {
  std::ifstream in(testing::shared_dir() / "reference" / "anthropometry.csv");
  ASSERT_TRUE(in) << "missing ../shared/reference/anthropometry.csv";
  std::map<std::string, double> table;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("quantity", 0) == 0) continue;
    const auto comma = line.find(',');
    table[line.substr(0, comma)] = std::stod(line.substr(comma + 1));
  }
  EXPECT_DOUBLE_EQ(table.at("thigh_length_hip_to_knee"), kWinterRatios.thigh);
  EXPECT_DOUBLE_EQ(table.at("shank_length_knee_to_ankle"), kWinterRatios.shank);
  EXPECT_DOUBLE_EQ(table.at("ankle_joint_height"), kWinterRatios.ankle_height);
  EXPECT_DOUBLE_EQ(table.at("foot_length_heel_to_toe"), kWinterRatios.foot_length);
}

TEST(Anthropometry, FromHeightScalesEveryLength) {
  const SegmentLengths s = from_height(1.75);
  EXPECT_NEAR(s.thigh_m, 0.245 * 1.75, 1e-12);
  EXPECT_NEAR(s.shank_m, 0.246 * 1.75, 1e-12);
  EXPECT_NEAR(s.ankle_height_m, 0.039 * 1.75, 1e-12);
  EXPECT_NEAR(s.foot_length_m(), 0.152 * 1.75, 1e-12);
  EXPECT_NEAR(s.heel_back_m, 0.25 * 0.152 * 1.75, 1e-12);
  EXPECT_NEAR(s.ball_forward_m, 0.50 * 0.152 * 1.75, 1e-12);
  EXPECT_NEAR(s.toe_m, 0.25 * 0.152 * 1.75, 1e-12);
  // Leg length is the hip joint height: 0.245 + 0.246 + 0.039 = 0.530 H, Winter's hip height.
  EXPECT_NEAR(s.leg_length_m(), 0.530 * 1.75, 1e-12);
}

TEST(Anthropometry, DefaultSegmentLengthsAreThoseOfA175mAdult) {
  const SegmentLengths defaults;
  const SegmentLengths adult = from_height(1.75);
  EXPECT_NEAR(defaults.thigh_m, adult.thigh_m, 1e-4);
  EXPECT_NEAR(defaults.shank_m, adult.shank_m, 1e-4);
  EXPECT_NEAR(defaults.ankle_height_m, adult.ankle_height_m, 1e-4);
  EXPECT_NEAR(defaults.foot_length_m(), adult.foot_length_m(), 1e-4);
}

TEST(Anthropometry, AcceptsAChildAndAGiant) {
  for (double h : {0.5, 0.9, 1.75, 2.4, 3.0}) {
    const auto s = build_segments_from_height(h);
    ASSERT_TRUE(s.ok()) << h;
    EXPECT_TRUE(check_segments(*s).empty()) << h;
    EXPECT_NEAR(s->leg_length_m(), 0.53 * h, 1e-12);
  }
}

TEST(Anthropometry, RejectsHeightsOutsideTheRangeWithAMessage) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double h : {0.0, -1.75, 0.49, 3.01, 7.0, nan, inf, -inf}) {
    const auto s = build_segments_from_height(h);
    ASSERT_FALSE(s.ok()) << h;
    ASSERT_EQ(s.errors().size(), 1u);
    EXPECT_NE(s.errors()[0].message.find("body height: expected 0.5 m to 3 m"), std::string::npos)
        << s.errors()[0].message;
  }
  EXPECT_EQ(build_segments_from_height(7.0).errors()[0].message,
            "body height: expected 0.5 m to 3 m, got 7 m");
  EXPECT_EQ(build_segments_from_height(nan).errors()[0].message,
            "body height: expected 0.5 m to 3 m, got a non-finite number");
}

TEST(Anthropometry, FromLengthsKeepsTheGivenLengthsAndDerivesTheFoot) {
  const auto s = build_segments_from_lengths(0.5, 0.45, 0.3);
  ASSERT_TRUE(s.ok());
  EXPECT_DOUBLE_EQ(s->thigh_m, 0.5);
  EXPECT_DOUBLE_EQ(s->shank_m, 0.45);
  EXPECT_NEAR(s->foot_length_m(), 0.3, 1e-12);
  EXPECT_NEAR(s->ankle_height_m, 0.3 * 0.039 / 0.152, 1e-12);
  EXPECT_NEAR(s->heel_back_m, 0.075, 1e-12);
  EXPECT_NEAR(s->ball_forward_m, 0.15, 1e-12);
  EXPECT_NEAR(s->toe_m, 0.075, 1e-12);
}

TEST(Anthropometry, FromLengthsReportsEveryBadLength) {
  const auto s = build_segments_from_lengths(-1.0, std::numeric_limits<double>::infinity(), 2.5);
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.errors().size(), 3u);
  EXPECT_EQ(s.errors()[0].message, "thigh_m: expected 0.05 m to 2 m, got -1 m");
  EXPECT_EQ(s.errors()[1].message, "shank_m: expected 0.05 m to 2 m, got a non-finite number");
  EXPECT_EQ(s.errors()[2].message, "foot_m: expected 0.05 m to 2 m, got 2.5 m");
  EXPECT_TRUE(s.errors()[0].file.empty());
  EXPECT_EQ(s.errors()[0].line, 0u);
}

TEST(Anthropometry, FromLengthsAcceptsTheBoundsOfThePlausibleRange) {
  EXPECT_TRUE(build_segments_from_lengths(0.05, 2.0, 0.05).ok());
  EXPECT_FALSE(build_segments_from_lengths(0.049, 0.4, 0.2).ok());
  EXPECT_FALSE(build_segments_from_lengths(0.4, 0.4, 0.0).ok());
}

TEST(Anthropometry, CheckSegmentsNamesEachBadField) {
  SegmentLengths s;
  s.ankle_height_m = 0.0;
  s.toe_m = std::numeric_limits<double>::quiet_NaN();
  s.thigh_m = 3.0;
  const Diagnostics problems = check_segments(s);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].message.rfind("thigh_m:", 0), 0u);
  EXPECT_EQ(problems[1].message.rfind("ankle_height_m:", 0), 0u);
  EXPECT_EQ(problems[2].message.rfind("toe_m:", 0), 0u);
  EXPECT_TRUE(check_segments(SegmentLengths{}).empty());
}

}  // namespace
}  // namespace fuzzygait::body
