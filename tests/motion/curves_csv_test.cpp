#include "fuzzygait/motion/curves_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CurvesCsv, OneRowPerPercentWithBothLegsAndWintersReference) {
  const Clip clip = testing::make_synthetic_walk({});
  const auto legs = leg_curves(clip, events_from_contacts(clip));
  const auto lines = lines_of(format_curves_csv(legs));
  ASSERT_EQ(lines.size(), 102u);
  EXPECT_EQ(lines[0],
            "percent_stride,L_hip_deg,L_knee_deg,L_ankle_deg,R_hip_deg,R_knee_deg,R_ankle_deg,"
            "winter_hip_deg,winter_knee_deg,winter_ankle_deg");
  EXPECT_EQ(lines[1].rfind("0,", 0), 0u);
  EXPECT_EQ(lines[101].rfind("100,", 0), 0u);
  EXPECT_NE(lines[1].find(",12.8000,-0.6000,-0.4000"), std::string::npos) << lines[1];  // Winter at 0 %
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.4f", legs[kLeft].knee[50]);
  EXPECT_NE(lines[51].find(std::string(",") + expected + ","), std::string::npos) << lines[51];
}

TEST(CurvesCsv, ALegWithoutStridesHasEmptyFields) {
  Clip clip = testing::make_synthetic_walk({});
  for (Frame& f : clip.frames) f.legs[kRight].contact = true;
  const auto lines = lines_of(format_curves_csv(leg_curves(clip, events_from_contacts(clip))));
  EXPECT_NE(lines[10].find(",,,,"), std::string::npos) << lines[10];
}

TEST(EventsCsv, EventsInFrameOrderWithSideAndKind) {
  const Clip clip = testing::make_synthetic_walk({});
  const auto lines = lines_of(format_events_csv(clip, events_from_contacts(clip)));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], "frame,time_s,side,event");
  EXPECT_EQ(lines[1].substr(0, lines[1].find(',')), "10");  // the right foot leaves the ground first
  EXPECT_NE(lines[1].find(",0.100000,R,toe_off"), std::string::npos) << lines[1];
  EXPECT_NE(std::find(lines.begin(), lines.end(), "100,1.000000,L,heel_strike"), lines.end());
  EXPECT_EQ(lines.size(), 1u + 4 + 4 + 4 + 4);
}

}  // namespace
}  // namespace fuzzygait::motion
