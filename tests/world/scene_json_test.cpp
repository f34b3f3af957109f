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
      "s.json:9:4: name: unknown key \"name\"; a scene has \"segments\", \"cross_slope_deg\" and \"path\"\n");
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

TEST(SceneJsonPath, ReadsTheWaypointsOfAPath) {
  const auto scene = read_scene_json(R"({"segments": [{"type": "flat", "length": 8}],
 "path": [
  {"x": 0, "z": 0},
  {"x": 5, "z": -0.25, "radius": 1.5},
  {"x": 5, "z": 5}
 ]})",
                                     "s.json");
  ASSERT_TRUE(scene.ok()) << messages(scene.errors());
  ASSERT_EQ(scene->path.size(), 3u);
  EXPECT_EQ(scene->path[0].x_m, 0.0);
  EXPECT_EQ(scene->path[0].z_m, 0.0);
  EXPECT_EQ(scene->path[0].radius_m, 0.0);  // none given: the default
  EXPECT_EQ(scene->path[1].x_m, 5.0);
  EXPECT_EQ(scene->path[1].z_m, -0.25);
  EXPECT_EQ(scene->path[1].radius_m, 1.5);
  EXPECT_EQ(scene->path[2].x_m, 5.0);
  EXPECT_EQ(scene->path[2].z_m, 5.0);
  const auto terrain = Terrain::build(*scene);
  ASSERT_TRUE(terrain.ok()) << messages(terrain.errors());
  ASSERT_NE(terrain->path(), nullptr);
  EXPECT_EQ(terrain->path()->waypoints().size(), 3u);
  EXPECT_TRUE(read_scene_json(R"({"segments": []})", "s.json")->path.empty());
}

TEST(SceneJsonPath, APathIsAnArrayOfWaypoints) {
  const auto object = read_scene_json("{\"segments\": [],\n \"path\": {\"x\": 0, \"z\": 0}}", "s.json");
  ASSERT_FALSE(object.ok());
  EXPECT_EQ(messages(object.errors()),
            "s.json:2:10: path: expected an array of waypoints such as [{\"x\": 0, \"z\": 0}, {\"x\": 5, "
            "\"z\": 2}], got object\n");
  const auto one = read_scene_json("{\"segments\": [],\n \"path\": [{\"x\": 0, \"z\": 0}]}", "s.json");
  ASSERT_FALSE(one.ok());
  EXPECT_EQ(
      messages(one.errors()),
      "s.json:2:10: path: expected at least two waypoints (where the walk starts, where it goes), got 1\n");
}

TEST(SceneJsonPath, ReportsEveryWaypointThatIsNotXZAndRadius) {
  const std::string text = R"({"segments": [],
 "path": [
  {"x": 0, "z": 0},
  [5, 0],
  {"z": 1},
  {"x": 5, "z": 2, "speed": 1.2},
  {"x": 6, "z": 2, "radius": "wide"},
  {"x": "7", "z": 2}
 ]})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()),
            "s.json:4:3: path[1]: expected a waypoint object such as {\"x\": 5, \"z\": 2, \"radius\": 1}, "
            "got array\n"
            "s.json:5:3: path[2]: missing key \"x\" (metres, world x)\n"
            "s.json:6:20: path[3].speed: unknown key \"speed\" for a waypoint; expected x, z and radius\n"
            "s.json:7:30: path[4].radius: expected a number (the corner's radius), got string\n"
            "s.json:8:9: path[5].x: expected a number (metres), got string\n");
}

TEST(SceneJsonPath, ReportsRadiiAndCoordinatesOutOfRangeWhereTheValueIs) {
  const std::string text = R"({"segments": [],
 "path": [
  {"x": 0, "z": 0},
  {"x": 5, "z": 0, "radius": 0.3},
  {"x": 2e5, "z": 5}
 ]})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(
      messages(scene.errors()),
      "s.json:4:30: path[1].radius: a corner radius of 0.3 m is below the 0.5 m the walk turns at (sharper "
      "corners need turning steps)\n"
      "s.json:5:9: path[2].x: expected metres within +-1e+05, got 2e+05\n");
}

TEST(SceneJsonPath, ReportsWaypointsTooCloseAtTheLaterWaypoint) {
  const std::string text = R"({"segments": [],
 "path": [
  {"x": 0, "z": 0},
  {"x": 5, "z": 0},
  {"x": 5.004, "z": 0}
 ]})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()),
            "s.json:5:3: path[2]: is within 0.01 m of path[1]; expected the next waypoint somewhere else\n");
}

TEST(SceneJsonPath, ReportsArcsThatDoNotFitAtTheRadius) {
  const std::string text = R"({"segments": [],
 "path": [
  {"x": 0, "z": 0},
  {"x": 5, "z": 0, "radius": 3},
  {"x": 5, "z": 4, "radius": 3},
  {"x": 0, "z": 4}
 ]})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()),
            "s.json:5:30: path[2].radius: the corners' arcs need 6 m of the 4 m leg from path[1] to path[2]; "
            "expected smaller radii or the waypoints farther apart\n");
}

TEST(SceneJsonPath, APathNeedsLevelGround) {
  const std::string text = R"({"segments": [
  {"type": "flat", "length": 2},
  {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 4}
 ],
 "cross_slope_deg": 5,
 "path": [{"x": 0, "z": 0}, {"x": 9, "z": 0}]})";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(
      messages(scene.errors()),
      "s.json:3:3: segments[1]: a scene with a path needs level ground, got stairs; expected flat segments "
      "(slopes and stairs are walked without a path, straight ahead)\n"
      "s.json:5:21: cross_slope_deg: a scene with a path needs level ground, got a cross slope of 5 "
      "deg; expected 0 or none\n");
  // The same ground without a path is a scene.
  const std::string no_path = text.substr(0, text.find(",\n \"path\"")) + "}";
  EXPECT_TRUE(read_scene_json(no_path, "s.json").ok()) << no_path;
}

TEST(SceneJsonPath, TheUnknownKeyMessageListsPath) {
  const auto scene = read_scene_json("{\"segments\": [],\n \"paths\": []}", "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(messages(scene.errors()),
            "s.json:2:2: paths: unknown key \"paths\"; a scene has \"segments\", \"cross_slope_deg\" and "
            "\"path\"\n");
}

}  // namespace
}  // namespace fuzzygait::world
