// Schwartz 2008's speed groups read from the shared table, and a walk's curves judged against a group.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fuzzygait/motion/speed_groups.hpp"
#include "support/paths.hpp"

namespace fuzzygait::motion {
namespace {

const auto kTable = fuzzygait::testing::shared_dir() / "reference/schwartz2008_all_planes.csv";

TEST(SpeedGroups, ReadsTheFiveGroupsFromTheSharedTable) {
  const auto groups = read_speed_groups(kTable);
  ASSERT_TRUE(groups.ok()) << to_string(groups.errors());
  ASSERT_EQ(groups->size(), 5u);
  EXPECT_EQ(groups->front().name, "very_slow");
  EXPECT_DOUBLE_EQ(groups->front().speed, 0.172);
  EXPECT_DOUBLE_EQ(groups->back().step_leg_lengths, 0.92);
  EXPECT_DOUBLE_EQ((*groups)[2].foot_off_percent, 59.0);
  // People fold the swing knee further and take more loading flexion as they walk faster.
  double last_peak = 0.0, last_loading = 0.0;
  for (const auto& g : *groups) {
    const auto self = compare_with_group(g.mean, g);
    EXPECT_GT(self.group_swing_knee_peak_deg, last_peak - 1.5) << g.name;
    EXPECT_NEAR(self.knee.rmse_deg, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(self.knee.inside_sd, 1.0);
    last_peak = self.group_swing_knee_peak_deg;
    last_loading = std::max(last_loading, self.group_knee_loading_peak_deg);
  }
  EXPECT_NEAR(compare_with_group((*groups)[0].mean, (*groups)[0]).group_swing_knee_peak_deg, 44.71, 0.01);
  EXPECT_GT(last_loading, 20.0);
  EXPECT_TRUE(std::isfinite((*groups)[2].excursion_min_leg_lengths));
  EXPECT_TRUE(std::isnan((*groups)[0].excursion_min_leg_lengths));
}

TEST(SpeedGroups, TheHipIsJudgedWithItsMeanOffsetRemoved) {
  const auto groups = read_speed_groups(kTable).value();
  auto shifted = groups[2].mean;
  for (auto& v : shifted.hip) v -= 12.0;  // a walk whose pelvis is level, against Schwartz's tilted one
  for (auto& v : shifted.knee) v += 3.0;
  const auto c = compare_with_group(shifted, groups[2]);
  EXPECT_NEAR(c.hip.rmse_deg, 0.0, 1e-9);
  EXPECT_NEAR(c.knee.rmse_deg, 3.0, 1e-9);
  EXPECT_NEAR(c.knee.r, 1.0, 1e-12);
}

std::string table(const std::string& rows) {
  return "# a comment\nangle,percent_cycle,very_slow_mean,very_slow_sd,slow_mean,slow_sd,free_mean,free_sd,"
         "fast_mean,fast_sd,very_fast_mean,very_fast_sd\n" + rows;
}

void expect_refused(const std::string& text, const std::string& says) {
  const auto groups = parse_speed_groups(text, "groups.csv");
  ASSERT_FALSE(groups.ok()) << text;
  const std::string message = to_string(groups.errors());
  EXPECT_NE(message.find(says), std::string::npos) << message;
}

TEST(SpeedGroups, ABadTableIsRefusedWithTheFileAndLine) {
  expect_refused("joint,percent\n", "groups.csv:1:1: expected the header angle,percent_cycle");
  expect_refused("", "expected a header line");
  expect_refused(table("knee_flexion,0,1,2,3\n"), "groups.csv:3:1: expected 12 columns, found 5");
  expect_refused(table("knee_flexion,0,1,2,3,4,5,x,7,8,9,10\n"), "groups.csv:3:26: expected a number");
  expect_refused(table("knee_flexion,0,1,1,1,1,1,1,1,1,1,1\nknee_flexion,0,1,1,1,1,1,1,1,1,1,1\n"),
                 "groups.csv:4:14: expected percent_cycle to increase for knee_flexion");
  expect_refused(table("knee_flexion,0,1,1,1,1,1,1,1,1,1,1\nknee_flexion,100,1,1,1,1,1,1,1,1,1,1\n"),
                 "expected hip_flexion rows from 0 to 100 % of the cycle");
}

}  // namespace
}  // namespace fuzzygait::motion
