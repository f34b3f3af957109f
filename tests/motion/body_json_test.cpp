#include "fuzzygait/motion/body_json.hpp"

#include <gtest/gtest.h>

#include "fuzzygait/body/anthropometry.hpp"

namespace fuzzygait::motion {
namespace {

TEST(BodyJson, RoundTripsEveryMeasurementWithUnitsInTheKeys) {
  body::SegmentLengths body;
  body.thigh_m = 0.5123456789;
  body.toe_m = 0.0712345678;
  const std::string text = format_body_json(body);
  for (const char* key : {"\"thigh_m\"", "\"shank_m\"", "\"ankle_height_m\"", "\"heel_back_m\"",
                          "\"ball_forward_m\"", "\"toe_m\"", "\"leg_length_m\""}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const auto back = parse_body_json(text, "body.json");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_DOUBLE_EQ(back->thigh_m, body.thigh_m);
  EXPECT_DOUBLE_EQ(back->toe_m, body.toe_m);
  EXPECT_DOUBLE_EQ(back->leg_length_m(), body.leg_length_m());
}

// The 3D body's widths and arms: written as the body has them (its proportions' where not given), read
// back as given, absent from an older file (then from the proportions), refused out of range at their value.
TEST(BodyJson, WidthsAndArmsAreWrittenReadAndChecked) {
  body::SegmentLengths body;
  body.shoulder_width_m = 0.47;
  const std::string text = format_body_json(body);
  const auto back = parse_body_json(text, "body.json");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_DOUBLE_EQ(back->shoulder_width_m, 0.47);
  EXPECT_DOUBLE_EQ(back->hip_width_m, body::upper_body_of(body).hip_width_m);
  EXPECT_DOUBLE_EQ(body::upper_body_of(*back).upper_arm_m, body::upper_body_of(body).upper_arm_m);

  const auto older = parse_body_json(
      "{\"thigh_m\": 0.43, \"shank_m\": 0.43, \"ankle_height_m\": 0.07, \"heel_back_m\": 0.07,\n"
      " \"ball_forward_m\": 0.13, \"toe_m\": 0.07}",
      "old.json");
  ASSERT_TRUE(older.ok()) << to_string(older.errors());
  EXPECT_EQ(older->forearm_m, 0.0);
  EXPECT_NEAR(body::upper_body_of(*older).forearm_m, 0.146 * older->leg_length_m() / 0.53, 1e-12);

  std::string wide = text;
  const std::size_t at = wide.find("\"upper_arm_m\": ") + 15;
  wide.replace(at, wide.find(',', at) - at, "4.0");
  const auto refused = parse_body_json(wide, "walk/body.json");
  ASSERT_FALSE(refused.ok());
  const Diagnostic& d = refused.errors().front();
  EXPECT_NE(d.message.find("upper_arm_m: expected 0 (from the body's proportions) or 0.01 m to 3 m, got 4 m"),
            std::string::npos)
      << d.message;
  EXPECT_GT(d.line, 8u);
  std::string named = text;
  named.replace(named.find("\"hip_width_m\": ") + 15, 1, "\"x\", \"y\": 0");
  const auto typed = parse_body_json(named, "b.json");
  ASSERT_FALSE(typed.ok());
  EXPECT_NE(to_string(typed.errors()).find("expected \"hip_width_m\" to be a number"), std::string::npos)
      << to_string(typed.errors());
}

TEST(BodyJson, ReportsEveryMissingOrBadMemberAtItsLineAndColumn) {
  const auto result =
      parse_body_json("{\"thigh_m\": \"long\",\n \"shank_m\": 0.4, \"ankle_height_m\": 0.07}", "b.json");
  ASSERT_FALSE(result.ok());
  const std::string text = to_string(result.errors());
  EXPECT_NE(text.find("b.json:1:13: expected \"thigh_m\" to be a number"), std::string::npos) << text;
  EXPECT_NE(text.find("b.json:1:1: expected a key \"toe_m\""), std::string::npos) << text;
  EXPECT_EQ(result.errors().size(), 4u) << text;  // thigh, heel_back, ball_forward, toe
}

TEST(BodyJson, ImplausibleLengthsGetTheBodyLayersBoundsAtTheirValue) {
  body::SegmentLengths body;
  std::string text = format_body_json(body);
  text.replace(text.find("0.4305"), 6, "-0.43");
  const auto result = parse_body_json(text, "walk/body.json");
  ASSERT_FALSE(result.ok());
  const Diagnostic& d = result.errors().front();
  EXPECT_EQ(d.line, 3u);
  EXPECT_EQ(d.column, 14u);
  EXPECT_NE(d.message.find("shank_m: expected 0.05 m to 2 m"), std::string::npos) << d.message;
}

TEST(BodyJson, HugeNumbersAndDeepNestingAreErrorsNotCrashes) {
  const auto overflow = parse_body_json(R"({"thigh_m": 1e999})", "b.json");
  ASSERT_FALSE(overflow.ok());
  EXPECT_EQ(overflow.errors().front().file, "b.json");
  const auto deep = parse_body_json(std::string(100000, '[') + std::string(100000, ']'), "deep.json");
  ASSERT_FALSE(deep.ok());
  EXPECT_NE(deep.errors().front().to_string().find("deep.json:1:65: expected a flat JSON object"),
            std::string::npos)
      << deep.errors().front().to_string();
}

TEST(BodyJson, SyntaxErrorsNameLineAndColumn) {
  const auto result = parse_body_json("{\n  \"thigh_m\": 0.4,\n  \"shank_m\" 0.4\n}\n", "b.json");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.errors().front().line, 3u);
  EXPECT_GT(result.errors().front().column, 1u);
  EXPECT_FALSE(parse_body_json("[1, 2]", "b.json").ok());
}

}  // namespace
}  // namespace fuzzygait::motion
