#include "fuzzygait/world/scene_json.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

std::string messages(const Diagnostics& d) {
  std::string text;
  for (const auto& one : d) {
    text += one.file + ":" + std::to_string(one.line) + ":" + std::to_string(one.column) + ": " + one.message;
    text += "\n";
  }
  return text;
}

TEST(SceneJson, ReadsEveryKindOfSegmentInOrder) {
  const auto scene = read_scene_json(R"({"segments": [
    {"type": "flat", "length": 2.5},
    {"type": "slope", "degrees": -8, "length": 3},
    {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 10}
  ]})",
                                     "walk.json");
  ASSERT_TRUE(scene.ok()) << messages(scene.errors());
  ASSERT_EQ(scene->segments.size(), 3u);
  EXPECT_EQ(scene->segments[0].type, SegmentType::kFlat);
  EXPECT_EQ(scene->segments[0].length_m, 2.5);
  EXPECT_EQ(scene->segments[1].type, SegmentType::kSlope);
  EXPECT_EQ(scene->segments[1].slope_deg, -8.0);
  EXPECT_EQ(scene->segments[1].length_m, 3.0);
  EXPECT_EQ(scene->segments[2].type, SegmentType::kStairs);
  EXPECT_EQ(scene->segments[2].rise_m, 0.17);
  EXPECT_EQ(scene->segments[2].run_m, 0.28);
  EXPECT_EQ(scene->segments[2].count, 10);
}

TEST(SceneJson, AnEmptyListIsLevelGround) {
  const auto scene = read_scene_json(R"({"segments": []})", "a.json");
  ASSERT_TRUE(scene.ok());
  EXPECT_TRUE(scene->segments.empty());
}

TEST(SceneJson, AWholeNumberWrittenAsAFloatIsACount) {
  const auto scene =
      read_scene_json(R"({"segments": [{"type": "stairs", "rise": -0.2, "run": 0.3, "count": 4.0}]})", "a");
  ASSERT_TRUE(scene.ok()) << messages(scene.errors());
  EXPECT_EQ(scene->segments[0].count, 4);
}

TEST(SceneJson, SyntaxErrorsGiveLineAndColumn) {
  const auto scene =
      read_scene_json("{\"segments\": [\n  {\"type\": \"flat\", \"length\": 2,}\n]}", "bad.json");
  ASSERT_FALSE(scene.ok());
  ASSERT_EQ(scene.errors().size(), 1u);
  const Diagnostic& d = scene.errors()[0];
  EXPECT_EQ(d.file, "bad.json");
  EXPECT_EQ(d.line, 2u);
  EXPECT_EQ(d.column, 32u);
  EXPECT_EQ(d.message, "syntax error while parsing object key - unexpected '}'; expected string literal");
}

TEST(SceneJson, AnEmptyFileIsASyntaxError) {
  const auto scene = read_scene_json("", "empty.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].line, 1u);
  EXPECT_EQ(scene.errors()[0].column, 1u);
  EXPECT_NE(scene.errors()[0].message.find("unexpected end of input"), std::string::npos);
}

TEST(SceneJson, ReportsEveryValueOutOfRangeWithItsPathAndPosition) {
  const std::string text = R"({"segments": [
  {"type": "flat", "length": -1},
  {"type": "slope", "degrees": 75, "length": 0},
  {"type": "stairs", "rise": 0, "run": 0, "count": 0}
]})";
  const auto scene = read_scene_json(text, "scene.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(
      messages(scene.errors()),
      "scene.json:2:30: segments[0].length: expected a length > 0 m and at most 100000 m, got -1\n"
      "scene.json:3:32: segments[1].degrees: expected an inclination between -60 and 60 degrees (exclusive; "
      "+ up, - down), got 75\n"
      "scene.json:3:46: segments[1].length: expected a length > 0 m and at most 100000 m, got 0\n"
      "scene.json:4:30: segments[2].rise: expected a step height other than 0 and at most 2 m either way "
      "(+ up, - down), got 0\n"
      "scene.json:4:40: segments[2].run: expected a tread depth > 0 m and at most 20 m, got 0\n"
      "scene.json:4:52: segments[2].count: expected 1 to 10000 steps, got 0\n");
}

TEST(SceneJson, SixtyDegreesIsTooSteepEitherWay) {
  for (const char* degrees : {"60", "-60", "59.9999"}) {
    const std::string text =
        std::string(R"({"segments": [{"type": "slope", "degrees": )") + degrees + R"(, "length": 1}]})";
    const auto scene = read_scene_json(text, "s.json");
    EXPECT_EQ(scene.ok(), std::string(degrees) == "59.9999") << degrees;
  }
}

TEST(SceneJson, ReportsWrongTypesMissingAndUnknownKeys) {
  const std::string text = R"({"segments": [
  {"type": "flat", "length": "2"},
  {"type": "slope", "length": 3, "grade": 5},
  {"type": "hill", "length": 3},
  {"length": 3},
  {"type": 7},
  [1, 2],
  {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 2.5}
], "name": "x"})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(
      messages(scene.errors()),
      "s.json:2:30: segments[0].length: expected a number (the horizontal length in metres), got string\n"
      "s.json:3:3: segments[1]: missing key \"degrees\" (the inclination in degrees, + up, - down)\n"
      "s.json:3:34: segments[1].grade: unknown key \"grade\" for a slope segment; expected type, degrees, "
      "length\n"
      "s.json:4:12: segments[2].type: unknown segment type \"hill\"; expected flat, slope or stairs\n"
      "s.json:5:3: segments[3]: missing key \"type\" (flat, slope or stairs)\n"
      "s.json:6:12: segments[4].type: expected a string: flat, slope or stairs, got number\n"
      "s.json:7:3: segments[5]: expected a segment object such as {\"type\": \"flat\", \"length\": 2}, got "
      "array\n"
      "s.json:8:58: segments[6].count: expected a whole number of steps, got 2.5\n"
      "s.json:9:4: name: unknown key \"name\"; a scene has \"segments\" and \"cross_slope_deg\"\n");
}

TEST(SceneJson, ReadsACrossSlopeAndRefusesOneAWalkCannotTake) {
  const auto tilted = read_scene_json(R"({"segments": [], "cross_slope_deg": -7.5})", "c.json");
  ASSERT_TRUE(tilted.ok()) << messages(tilted.errors());
  EXPECT_EQ(tilted->cross_slope_deg, -7.5);
  const auto terrain = Terrain::build(*tilted);
  ASSERT_TRUE(terrain.ok());
  EXPECT_EQ(terrain->cross_slope_deg(), -7.5);
  EXPECT_EQ(read_scene_json(R"({"segments": []})", "c.json")->cross_slope_deg, 0.0);
  const auto steep = read_scene_json("{\"segments\": [],\n \"cross_slope_deg\": 35}", "c.json");
  ASSERT_FALSE(steep.ok());
  EXPECT_EQ(messages(steep.errors()),
            "c.json:2:21: cross_slope_deg: expected a cross slope of -20 to 20 degrees (+ falling to the right), "
            "got 35\n");
  const auto text = read_scene_json(R"({"segments": [], "cross_slope_deg": "steep"})", "c.json");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(messages(text.errors()),
            "c.json:1:37: cross_slope_deg: expected a number (the ground's tilt across the walk in degrees, + falling "
            "to the right), got string\n");
  SceneDescription nonsense;
  nonsense.cross_slope_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Terrain::build(nonsense).ok());
}

TEST(SceneJson, RejectsARootThatIsNotASceneObject) {
  const auto array = read_scene_json("[]", "a.json");
  ASSERT_FALSE(array.ok());
  EXPECT_EQ(messages(array.errors()), "a.json:1:1: expected an object {\"segments\": [...]}, got array\n");
  const auto missing = read_scene_json("{}", "a.json");
  EXPECT_EQ(messages(missing.errors()),
            "a.json:1:1: missing key \"segments\" (an array of flat, slope and stairs segments)\n");
  const auto not_array = read_scene_json("{\n  \"segments\": {\"type\": \"flat\"}}", "a.json");
  EXPECT_EQ(messages(not_array.errors()),
            "a.json:2:15: segments: expected an array of segments, got object\n");
}

TEST(SceneJson, RepeatedKeysAreReported) {
  const auto scene =
      read_scene_json(R"({"segments": [{"type": "flat", "length": 1, "length": 2}]})", "d.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()),
            "d.json:1:45: segments[0].length: repeated key; each key may appear once in an object\n");
}

TEST(SceneJson, HugeCountsAreOutOfRangeNotWrappedAround) {
  for (const char* count : {"4294967297", "-4294967295", "18446744073709551616", "1e300", "10001"}) {
    const std::string text =
        std::string(R"({"segments": [{"type": "stairs", "rise": 0.1, "run": 0.3, "count": )") + count + "}]}";
    const auto scene = read_scene_json(text, "c.json");
    ASSERT_FALSE(scene.ok()) << count;
    EXPECT_NE(scene.errors()[0].message.find("segments[0].count: expected 1 to 10000 steps, got"),
              std::string::npos)
        << scene.errors()[0].message;
  }
}

TEST(SceneJson, NumberOverflowIsReportedWhereTheNumberIs) {
  const auto scene =
      read_scene_json("{\"segments\": [\n {\"type\": \"flat\", \"length\": 1e999}]}", "o.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()), "o.json:2:29: number out of range: number overflow parsing '1e999'\n");
}

}  // namespace
}  // namespace fuzzygait::world
