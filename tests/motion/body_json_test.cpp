#include "fuzzygait/motion/body_json.hpp"

#include <gtest/gtest.h>

namespace fuzzygait::motion {
namespace {

TEST(BodyJson, RoundTripsEveryMeasurementWithUnitsInTheKeys) {
  body::SegmentLengths body;
  body.thigh_m = 0.5123456789;
  body.toe_m = 0.0712345678;
  const std::string text = format_body_json(body);
  for (const char* key : {"\"thigh_m\"", "\"shank_m\"", "\"ankle_height_m\"", "\"heel_back_m\"", "\"ball_forward_m\"",
                          "\"toe_m\"", "\"leg_length_m\""}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const auto back = parse_body_json(text, "body.json");
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_DOUBLE_EQ(back->thigh_m, body.thigh_m);
  EXPECT_DOUBLE_EQ(back->toe_m, body.toe_m);
  EXPECT_DOUBLE_EQ(back->leg_length_m(), body.leg_length_m());
}

TEST(BodyJson, ReportsEveryMissingOrBadMember) {
  const auto result = parse_body_json(R"({"thigh_m": "long", "shank_m": -1, "ankle_height_m": 0.07})", "b.json");
  ASSERT_FALSE(result.ok());
  const std::string text = to_string(result.errors());
  EXPECT_NE(text.find("\"thigh_m\" to be a number"), std::string::npos) << text;
  EXPECT_NE(text.find("\"shank_m\" between 0 and 100 m, found -1"), std::string::npos) << text;
  EXPECT_NE(text.find("expected a key \"toe_m\""), std::string::npos) << text;
  EXPECT_EQ(result.errors().size(), 5u);  // thigh, shank, heel_back, ball_forward, toe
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
