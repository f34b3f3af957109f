// world::Path: its geometry against points worked out by hand, its checks with their messages, and the
// path a Terrain carries.
#include "fuzzygait/world/path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::world {
namespace {

const double kSqrtHalf = std::sqrt(0.5);  // sin 45 deg = cos 45 deg
const double kSqrt3 = std::sqrt(3.0);
constexpr double kClose = 1e-9;

Path build(const std::vector<PathWaypoint>& waypoints) {
  auto path = Path::build(waypoints);
  EXPECT_TRUE(path.ok()) << (path.ok() ? "" : to_string(path.errors()));
  // A straight two-waypoint path stands in so that a failed build fails the test, not the process.
  return path.ok() ? *path : *Path::build(std::vector<PathWaypoint>{{0, 0}, {1, 0}});
}

std::string errors_of(const std::vector<PathWaypoint>& waypoints) {
  const auto path = Path::build(waypoints);
  if (path.ok()) return "(built)";
  std::string text;
  for (const Diagnostic& d : path.errors()) text += d.message + "\n";
  return text;
}

void expect_point(const PathPoint& p, double x, double z, double cos_heading, double sin_heading,
                  const std::string& what) {
  EXPECT_NEAR(p.x_m, x, kClose) << what;
  EXPECT_NEAR(p.z_m, z, kClose) << what;
  EXPECT_NEAR(p.cos_heading, cos_heading, kClose) << what;
  EXPECT_NEAR(p.sin_heading, sin_heading, kClose) << what;
}

// Walks the path in 1 mm steps of arc length: each step moves 1 mm (a chord of a 1 mm arc is shorter by
// far less than 0.1 um at these radii) and turns the heading by no more than the sharpest curvature allows.
void expect_continuous(const Path& path) {
  constexpr double kStepM = 1e-3;
  const double max_turn = kStepM / path.smallest_radius_m() + 1e-12;
  const auto steps = static_cast<long>(std::floor(path.length_m() / kStepM));
  PathPoint before = path.at(0.0);
  for (long i = 1; i <= steps + 1; ++i) {
    const double s = std::min(static_cast<double>(i) * kStepM, path.length_m());
    const double step = s - static_cast<double>(i - 1) * kStepM;
    if (step < 1e-6) break;  // the length a whole number of millimetres: no last, partial step
    const PathPoint p = path.at(s);
    const double moved = std::hypot(p.x_m - before.x_m, p.z_m - before.z_m);
    ASSERT_LE(moved, step * 1.0001) << "s = " << s;
    ASSERT_GE(moved, step * 0.9999) << "s = " << s;
    const double turned = std::atan2(before.cos_heading * p.sin_heading - before.sin_heading * p.cos_heading,
                                     before.cos_heading * p.cos_heading + before.sin_heading * p.sin_heading);
    ASSERT_LE(std::abs(turned), max_turn * (step / kStepM) + 1e-12) << "s = " << s;
    before = p;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Geometry

TEST(Path, AStraightPathAlongXIsTheLineBetweenItsWaypoints) {
  const Path path = build({{0, 0}, {10, 0}});
  EXPECT_NEAR(path.length_m(), 10.0, kClose);
  expect_point(path.at(0.0), 0, 0, 1, 0, "start");
  expect_point(path.at(3.0), 3, 0, 1, 0, "s = 3");
  expect_point(path.at(10.0), 10, 0, 1, 0, "end");
  EXPECT_EQ(path.smallest_radius_m(), 0.0);
}

TEST(Path, AStraightPathAtThirtyDegreesRunsAtThirtyDegrees) {
  // 10 m at 30 deg from +x toward +z: (10 cos 30, 10 sin 30) = (5 sqrt 3, 5).
  const Path path = build({{1, 2}, {1 + 5 * kSqrt3, 2 + 5}});
  EXPECT_NEAR(path.length_m(), 10.0, kClose);
  expect_point(path.at(4.0), 1 + 2 * kSqrt3, 2 + 2, kSqrt3 / 2, 0.5, "s = 4");
  expect_point(path.at(10.0), 1 + 5 * kSqrt3, 7, kSqrt3 / 2, 0.5, "end");
}

// Right (toward +z) round (5, 0) with a 1 m radius: the arc takes 1 m of each leg (tan 45 deg = 1).
const std::vector<PathWaypoint> kRightCorner{{0, 0}, {5, 0, 1.0}, {5, 5}};
const std::vector<PathWaypoint> kLeftCorner{{0, 0}, {5, 0, 1.0}, {5, -5}};

TEST(Path, ARightCornerIsAQuarterCircleTangentToBothLegs) {
  const Path path = build(kRightCorner);
  EXPECT_NEAR(path.length_m(), 4 + kPi / 2 + 4, kClose);
  expect_point(path.at(2.0), 2, 0, 1, 0, "first leg");
  expect_point(path.at(4.0), 4, 0, 1, 0, "where the arc begins");
  // The arc's centre is 1 m to the right of (4, 0): (4, 1). Half-way round it has turned 45 deg.
  expect_point(path.at(4 + kPi / 4), 4 + kSqrtHalf, 1 - kSqrtHalf, kSqrtHalf, kSqrtHalf, "half-way round");
  expect_point(path.at(4 + kPi / 2), 5, 1, 0, 1, "where the arc ends");
  expect_point(path.at(4 + kPi / 2 + 1.5), 5, 2.5, 0, 1, "second leg");
  expect_point(path.at(path.length_m()), 5, 5, 0, 1, "end");
  EXPECT_EQ(path.smallest_radius_m(), 1.0);
  expect_continuous(path);
}

TEST(Path, BeforeTheStartAndPastTheEndThePathRunsOnStraight) {
  const Path path = build(kRightCorner);
  expect_point(path.at(-1.0), -1, 0, 1, 0, "1 m before the start");
  expect_point(path.at(-20.0), -20, 0, 1, 0, "20 m before the start");
  expect_point(path.at(path.length_m() + 1.0), 5, 6, 0, 1, "1 m past the end");
  expect_point(path.at(path.length_m() + 20.0), 5, 25, 0, 1, "20 m past the end");
}

TEST(Path, ALeftCornerIsTheMirrorImage) {
  const Path path = build(kLeftCorner);
  EXPECT_NEAR(path.length_m(), 4 + kPi / 2 + 4, kClose);
  expect_point(path.at(4.0), 4, 0, 1, 0, "where the arc begins");
  // Centre (4, -1); the heading turns toward -z.
  expect_point(path.at(4 + kPi / 4), 4 + kSqrtHalf, -(1 - kSqrtHalf), kSqrtHalf, -kSqrtHalf,
               "half-way round");
  expect_point(path.at(path.length_m()), 5, -5, 0, -1, "end");
  expect_point(path.at(path.length_m() + 1.0), 5, -6, 0, -1, "1 m past the end");
  EXPECT_EQ(path.smallest_radius_m(), 1.0);
  expect_continuous(path);
}

TEST(Path, TheSmallestRadiusIsTheSharpestCorner) {
  // Right round (5, 0) at 2 m, then right round (5, 5) at 0.7 m: the 5 m leg between has room for 2 + 0.7.
  const Path path = build({{0, 0}, {5, 0, 2.0}, {5, 5, 0.7}, {0, 5}});
  EXPECT_EQ(path.smallest_radius_m(), 0.7);
  EXPECT_NEAR(path.length_m(), 3 + 2 * kPi / 2 + 2.3 + 0.7 * kPi / 2 + 4.3, kClose);
  expect_continuous(path);
}

TEST(Path, FourQuarterCornersMakeAFullCircle) {
  // Each leg is exactly what its corners' 2 m arcs need: nothing straight is left, and the path is the
  // circle of radius 2 round (0, 2).
  const Path path = build({{0, 0}, {2, 0, 2.0}, {2, 4, 2.0}, {-2, 4, 2.0}, {-2, 0, 2.0}, {0, 0}});
  EXPECT_NEAR(path.length_m(), 4 * kPi, kClose);
  EXPECT_EQ(path.smallest_radius_m(), 2.0);
  for (int i = 0; i <= 1000; ++i) {
    const double s = path.length_m() * i / 1000.0;
    const PathPoint p = path.at(s);
    ASSERT_NEAR(std::hypot(p.x_m - 0.0, p.z_m - 2.0), 2.0, kClose) << "s = " << s;
  }
  expect_point(path.at(kPi), 2, 2, 0, 1, "a quarter round");
  expect_point(path.at(2 * kPi), 0, 4, -1, 0, "half-way round");
  expect_point(path.at(path.length_m()), 0, 0, 1, 0, "back at the start");
  expect_continuous(path);
}

TEST(Path, ACornerWithoutARadiusBetweenLongLegsTurnsAtOneMetre) {
  // Right by 60 deg round (10, 0): the arc is 1 m x 60 deg = pi / 3 long and takes tan 30 deg of each leg.
  const Path path = build({{0, 0}, {10, 0}, {10 + 5, 5 * kSqrt3}});
  EXPECT_EQ(path.smallest_radius_m(), 1.0);
  ASSERT_EQ(path.pieces().size(), 3u);
  EXPECT_NEAR(path.pieces()[1].length_m, kPi / 3, kClose);
  EXPECT_NEAR(path.pieces()[1].curvature, 1.0, kClose);
  EXPECT_NEAR(path.length_m(), 10 + 10 - 2 / kSqrt3 + kPi / 3, kClose);
  expect_point(path.at(path.length_m()), 15, 5 * kSqrt3, 0.5, kSqrt3 / 2, "end");
  expect_continuous(path);
}

TEST(Path, TwoDefaultedCornersCloseTogetherShareTheLegBetweenThem) {
  // Right round (5, 0) and right again round (5, 1.5): each corner may take half of the 1.5 m leg, so each
  // turns at 0.75 m (tan 45 deg = 1), and the two arcs meet at the leg's middle, (5, 0.75).
  const Path path = build({{0, 0}, {5, 0}, {5, 1.5}, {0, 1.5}});
  EXPECT_NEAR(path.smallest_radius_m(), 0.75, kClose);
  EXPECT_NEAR(path.length_m(), 4.25 + 0.75 * kPi / 2 + 0.75 * kPi / 2 + 4.25, kClose);
  expect_point(path.at(4.25 + 0.75 * kPi / 2), 5, 0.75, 0, 1, "between the corners");
  expect_point(path.at(path.length_m()), 0, 1.5, -1, 0, "end");
  expect_continuous(path);
}

TEST(Path, ADefaultedCornerTakesWhatAGivenNeighbourLeaves) {
  // The 1.6 m leg: 1 m for the given corner at (5, 0), 0.6 m left for the defaulted one at (5, 1.6).
  const Path path = build({{0, 0}, {5, 0, 1.0}, {5, 1.6}, {0, 1.6}});
  EXPECT_NEAR(path.smallest_radius_m(), 0.6, kClose);
  EXPECT_NEAR(path.length_m(), 4 + kPi / 2 + 0 + 0.6 * kPi / 2 + 4.4, kClose);
  expect_continuous(path);
}

// ---------------------------------------------------------------------------------------------------------
// distance_to

TEST(PathDistance, IsZeroOnThePathAndTheDistanceBesideIt) {
  const Path path = build(kRightCorner);
  EXPECT_NEAR(path.distance_to(2, 0), 0.0, kClose);
  EXPECT_NEAR(path.distance_to(4 + kSqrtHalf, 1 - kSqrtHalf), 0.0, kClose);  // on the arc
  EXPECT_NEAR(path.distance_to(5, 3), 0.0, kClose);
  EXPECT_NEAR(path.distance_to(2, 0.3), 0.3, kClose);
  EXPECT_NEAR(path.distance_to(2, -0.3), 0.3, kClose);
  EXPECT_NEAR(path.distance_to(5.3, 3), 0.3, kClose);
}

TEST(PathDistance, FromTheCornersCentreIsTheRadius) {
  const Path path = build(kRightCorner);
  EXPECT_NEAR(path.distance_to(4, 1), 1.0, kClose);
  // 2 m out from the centre at 45 deg: 1 m outside the arc, farther from both legs' ends (about 1.47 m).
  EXPECT_NEAR(path.distance_to(4 + 2 * kSqrtHalf, 1 - 2 * kSqrtHalf), 1.0, kClose);
  const Path left = build(kLeftCorner);
  EXPECT_NEAR(left.distance_to(4, -1), 1.0, kClose);
  EXPECT_NEAR(left.distance_to(4 + 2 * kSqrtHalf, -(1 - 2 * kSqrtHalf)), 1.0, kClose);
}

TEST(PathDistance, TheRunOnBeforeAndAfterIsPartOfThePath) {
  const Path path = build(kRightCorner);
  EXPECT_NEAR(path.distance_to(5, 8), 0.0, kClose);   // past the end, along +z
  EXPECT_NEAR(path.distance_to(-3, 0), 0.0, kClose);  // behind the start, along -x
  EXPECT_NEAR(path.distance_to(-3, 0.5), 0.5, kClose);
  EXPECT_NEAR(path.distance_to(4.6, 8), 0.4, kClose);
}

// ---------------------------------------------------------------------------------------------------------
// check_path and Path::build

TEST(PathCheck, AValidPathHasNoProblem) {
  EXPECT_TRUE(check_path(kRightCorner).empty());
  EXPECT_TRUE(check_path(std::vector<PathWaypoint>{{0, 0}, {0.5, 0}}).empty());
}

TEST(PathCheck, FewerThanTwoWaypointsIsNotAPath) {
  const auto problems = check_path(std::vector<PathWaypoint>{{1, 2}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].waypoint, kWholePath);
  EXPECT_EQ(problems[0].field, "");
  EXPECT_EQ(errors_of({{1, 2}}),
            "path: expected at least two waypoints (where the walk starts, where it goes), got 1\n");
  EXPECT_EQ(errors_of({}),
            "path: expected at least two waypoints (where the walk starts, where it goes), got 0\n");
}

TEST(PathCheck, CoordinatesMustBeFiniteAndInRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto problems = check_path(std::vector<PathWaypoint>{{0, 0}, {nan, 0}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].waypoint, 1u);
  EXPECT_EQ(problems[0].field, "x");
  EXPECT_EQ(errors_of({{0, 0}, {nan, 0}}), "path[1].x: expected metres within +-1e+05, got nan\n");
  EXPECT_EQ(errors_of({{0, inf}, {5, 0}}), "path[0].z: expected metres within +-1e+05, got inf\n");
  EXPECT_EQ(errors_of({{0, 0}, {5, -2e5}}), "path[1].z: expected metres within +-1e+05, got -2e+05\n");
  EXPECT_EQ(errors_of({{0, 0}, {1e5, 0}}), "(built)");
}

TEST(PathCheck, RadiiMustBeZeroOrAtLeastHalfAMetre) {
  EXPECT_EQ(errors_of({{0, 0}, {5, 0, -1.0}, {5, 5}}),
            "path[1].radius: expected a corner radius of 0.5 to 1e+04 m, got -1\n");
  EXPECT_EQ(
      errors_of({{0, 0}, {5, 0, 0.3}, {5, 5}}),
      "path[1].radius: a corner radius of 0.3 m is below the 0.5 m the walk turns at (sharper corners need "
      "turning steps)\n");
  EXPECT_EQ(errors_of({{0, 0}, {5, 0, 0.5}, {5, 5}}), "(built)");
  EXPECT_EQ(errors_of({{0, 0}, {5, 0, 0.0}, {5, 5}}), "(built)");  // 0: the default
}

TEST(PathCheck, EveryProblemOfTheWaypointsIsReported) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errors_of({{0, nan}, {5, 0, -1.0}, {5, 2e5}}),
            "path[0].z: expected metres within +-1e+05, got nan\n"
            "path[1].radius: expected a corner radius of 0.5 to 1e+04 m, got -1\n"
            "path[2].z: expected metres within +-1e+05, got 2e+05\n");
}

TEST(PathCheck, CoincidentWaypointsAreOnePoint) {
  const auto problems = check_path(std::vector<PathWaypoint>{{0, 0}, {5, 0}, {5.004, 0}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].waypoint, 2u);
  EXPECT_EQ(problems[0].field, "");
  EXPECT_EQ(errors_of({{0, 0}, {5, 0}, {5.004, 0}}),
            "path[2]: is within 0.01 m of path[1]; expected the next waypoint somewhere else\n");
  EXPECT_EQ(errors_of({{3, 4}, {3, 4}}),
            "path[1]: is within 0.01 m of path[0]; expected the next waypoint somewhere else\n");
}

TEST(PathCheck, ATurnSharperThan150DegreesIsTwoCorners) {
  EXPECT_EQ(errors_of({{0, 0}, {5, 0}, {0, 0}}),
            "path[1]: turns by 180 deg; expected at most 150 (a sharper turn is two corners)\n");
  // 151 deg right: the second leg heads 151 deg from +x toward +z.
  const double rad151 = degrees_to_radians(151.0), rad149 = degrees_to_radians(149.0);
  EXPECT_EQ(errors_of({{0, 0}, {10, 0}, {10 + 10 * std::cos(rad151), 10 * std::sin(rad151)}}),
            "path[1]: turns by 151 deg; expected at most 150 (a sharper turn is two corners)\n");
  EXPECT_EQ(errors_of({{0, 0}, {10, 0}, {10 + 10 * std::cos(rad149), 10 * std::sin(rad149)}}), "(built)");
}

TEST(PathCheck, ArcsThatDoNotFitOnTheirLegAreRefused) {
  // The 4 m leg from (5, 0) to (5, 4) would need 3 m for each corner's arc.
  const auto problems = check_path(std::vector<PathWaypoint>{{0, 0}, {5, 0, 3.0}, {5, 4, 3.0}, {0, 4}});
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].waypoint, 2u);
  EXPECT_EQ(problems[0].field, "radius");
  EXPECT_EQ(
      errors_of({{0, 0}, {5, 0, 3.0}, {5, 4, 3.0}, {0, 4}}),
      "path[2].radius: the corners' arcs need 6 m of the 4 m leg from path[1] to path[2]; expected smaller "
      "radii or the waypoints farther apart\n");
  // One corner too wide for the first leg.
  EXPECT_EQ(
      errors_of({{0, 0}, {1, 0, 2.0}, {1, 5}}),
      "path[1].radius: the corners' arcs need 2 m of the 1 m leg from path[0] to path[1]; expected smaller "
      "radii or the waypoints farther apart\n");
}

TEST(PathCheck, ADefaultedCornerNeedsLegsLongEnoughForHalfAMetre) {
  EXPECT_EQ(
      errors_of({{0, 0}, {0.4, 0}, {0.4, 5}}),
      "path[1]: no radius is given, and the widest corner its legs leave room for is 0.4 m, below the 0.5 m "
      "the walk turns at; expected the waypoints farther apart\n");
  // Two defaulted right-angle corners 0.8 m apart: 0.4 m each.
  EXPECT_EQ(
      errors_of({{0, 0}, {5, 0}, {5, 0.8}, {0, 0.8}}),
      "path[1]: no radius is given, and the widest corner its legs leave room for is 0.4 m, below the 0.5 m "
      "the walk turns at; expected the waypoints farther apart\n"
      "path[2]: no radius is given, and the widest corner its legs leave room for is 0.4 m, below the 0.5 m "
      "the walk turns at; expected the waypoints farther apart\n");
  EXPECT_EQ(errors_of({{0, 0}, {5, 0}, {5, 1.0}, {0, 1.0}}), "(built)");  // 0.5 m each
}

// ---------------------------------------------------------------------------------------------------------
// The path a terrain carries

TEST(TerrainPath, ASceneWithoutAPathHasNone) {
  const auto terrain = Terrain::build({{flat_segment(3.0)}});
  ASSERT_TRUE(terrain.ok());
  EXPECT_EQ(terrain->path(), nullptr);
}

TEST(TerrainPath, APathOverLevelGroundIsBuiltWithTheTerrain) {
  SceneDescription scene{{flat_segment(3.0), flat_segment(5.0)}};
  scene.path = kRightCorner;
  const auto terrain = Terrain::build(scene);
  ASSERT_TRUE(terrain.ok()) << to_string(terrain.errors());
  ASSERT_NE(terrain->path(), nullptr);
  EXPECT_NEAR(terrain->path()->length_m(), 8 + kPi / 2, kClose);
  EXPECT_EQ(terrain->path()->waypoints().size(), 3u);
  // A copy carries its own path.
  const Terrain copy = *terrain;
  ASSERT_NE(copy.path(), nullptr);
  EXPECT_NE(copy.path(), terrain->path());
  EXPECT_NEAR(copy.path()->length_m(), 8 + kPi / 2, kClose);
}

TEST(TerrainPath, APathNeedsLevelGround) {
  SceneDescription stairs{{flat_segment(2.0), stairs_segment(0.17, 0.28, 3)}};
  stairs.path = kRightCorner;
  const auto with_stairs = Terrain::build(stairs);
  ASSERT_FALSE(with_stairs.ok());
  EXPECT_EQ(
      to_string(with_stairs.errors()),
      "<input>: segments[1]: a scene with a path needs level ground, got stairs; expected flat segments "
      "(slopes and stairs are walked without a path, straight ahead)\n");

  SceneDescription slope{{slope_segment(5.0, 2.0), flat_segment(2.0)}};
  slope.path = kRightCorner;
  slope.cross_slope_deg = 5.0;
  const auto with_slope = Terrain::build(slope);
  ASSERT_FALSE(with_slope.ok());
  EXPECT_EQ(
      to_string(with_slope.errors()),
      "<input>: segments[0]: a scene with a path needs level ground, got slope; expected flat segments "
      "(slopes and stairs are walked without a path, straight ahead)\n"
      "<input>: cross_slope_deg: a scene with a path needs level ground, got a cross slope of 5 deg; "
      "expected 0 or none\n");
}

TEST(TerrainPath, APathsProblemsAreTheTerrainsProblems) {
  SceneDescription scene{{flat_segment(2.0)}};
  scene.path = {{0, 0}, {5, 0, 0.3}, {5, 5}};
  const auto terrain = Terrain::build(scene);
  ASSERT_FALSE(terrain.ok());
  EXPECT_EQ(to_string(terrain.errors()),
            "<input>: path[1].radius: a corner radius of 0.3 m is below the 0.5 m the walk turns at (sharper "
            "corners need turning steps)\n");
}

// Known bug: check_level_for_path prints the cross slope with std::to_string (six decimals), so a slope of
// 1e-7 deg is refused as "got a cross slope of 0.000000 deg; expected 0 or none", a message that
// contradicts itself. The value named must be the one refused.
TEST(TerrainPath, ARefusedCrossSlopeIsNamedAsItIsNotAsZero) {
  SceneDescription scene{{flat_segment(2.0)}};
  scene.path = kRightCorner;
  scene.cross_slope_deg = 1e-7;
  const auto terrain = Terrain::build(scene);
  ASSERT_FALSE(terrain.ok());
  ASSERT_EQ(terrain.errors().size(), 1u);
  const std::string& message = terrain.errors()[0].message;
  const std::string lead = "cross_slope_deg: a scene with a path needs level ground, got a cross slope of ";
  ASSERT_EQ(message.rfind(lead, 0), 0u) << message;
  EXPECT_NE(std::strtod(message.c_str() + lead.size(), nullptr), 0.0) << message;
}

}  // namespace
}  // namespace fuzzygait::world
