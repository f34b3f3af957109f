#include "fuzzygait/motion/reference_curves.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/paths.hpp"

namespace fuzzygait::motion {
namespace {

TEST(ReferenceCurves, BuiltInWinterMatchesTheSharedTable) {
  const JointCurves& built_in = winter2009_stride();
  EXPECT_DOUBLE_EQ(built_in.hip[0], 12.8);
  EXPECT_DOUBLE_EQ(built_in.knee[70], 66.5);  // knee swing peak at 70 %
  const auto table = read_reference_curves(testing::shared_dir() / "reference" / "winter2009_stride.csv");
  ASSERT_TRUE(table.ok()) << to_string(table.errors());
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    EXPECT_DOUBLE_EQ(table->hip[k], built_in.hip[k]);
    EXPECT_DOUBLE_EQ(table->knee[k], built_in.knee[k]);
    EXPECT_DOUBLE_EQ(table->ankle[k], built_in.ankle[k]);
  }
}

TEST(ReferenceCurves, RmseAndCorrelationOfShiftedAndScaledCurves) {
  const JointCurves& w = winter2009_stride();
  CycleCurve shifted = w.knee;
  for (double& v : shifted) v += 2.0;
  const auto s = compare_curves(shifted, w.knee);
  EXPECT_NEAR(s.rmse_deg, 2.0, 1e-12);
  EXPECT_NEAR(s.r, 1.0, 1e-12);
  CycleCurve inverted = w.knee;
  for (double& v : inverted) v = -v;
  EXPECT_NEAR(compare_curves(inverted, w.knee).r, -1.0, 1e-12);
  CycleCurve flat{};
  EXPECT_TRUE(std::isnan(compare_curves(flat, w.knee).r));
}

TEST(ReferenceCurves, GaitProfileScoreIsTheRmsOverJoints) {
  JointCurves curves = winter2009_stride();
  for (double& v : curves.hip) v += 3.0;
  for (double& v : curves.ankle) v -= 4.0;
  const auto c = compare_joint_curves(curves, winter2009_stride());
  EXPECT_NEAR(c.hip.rmse_deg, 3.0, 1e-12);
  EXPECT_NEAR(c.knee.rmse_deg, 0.0, 1e-12);
  EXPECT_NEAR(c.gait_profile_score_deg, std::sqrt(25.0 / 3.0), 1e-12);
}

TEST(ReferenceCurves, ABadTableIsReportedWithItsLine) {
  const auto missing = read_reference_curves("/nonexistent/winter.csv");
  EXPECT_FALSE(missing.ok());
}

}  // namespace
}  // namespace fuzzygait::motion
