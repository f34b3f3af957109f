// ground.obj read back, and the Wavefront OBJ other tools write: faces fanned into triangles, every corner
// form, negative indices, the keywords a ground has no use for; every malformed file is an error that
// names file:line:column and what was expected.
#include "fuzzygait/motion/ground_obj.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

namespace fuzzygait::motion {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

// The messages of a rejected text.
std::string errors_of(const std::string& text) {
  const auto result = parse_ground_obj(text, "g.obj");
  EXPECT_FALSE(result.ok());
  return result.ok() ? std::string() : to_string(result.errors());
}

std::vector<Triangle> triangles_of(const std::string& text) {
  const auto result = parse_ground_obj(text, "g.obj");
  EXPECT_TRUE(result.ok()) << to_string(result.errors());
  return result.ok() ? result->triangles : std::vector<Triangle>{};
}

const std::string kFourVertices = "v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\n";

TEST(GroundObjReader, StairsTiltedAcrossRoundTripWithTheirFacingKept) {
  // Level, two risers up with their treads, a riser down, a repeated vertex (no triangle), then a slope.
  const std::vector<Vec2> profile = {{-1.0, 0.0},  {0.0, 0.0},  {0.0, 0.17}, {0.28, 0.17}, {0.28, 0.34},
                                     {0.56, 0.34}, {0.56, 0.2}, {1.0, 0.2},  {1.0, 0.2},   {2.0, 0.35}};
  const double half_width_m = 0.8, cross_slope_deg = 5.0;
  const auto mesh = parse_ground_obj(format_ground_obj(profile, half_width_m, cross_slope_deg), "ground.obj");
  ASSERT_TRUE(mesh.ok()) << to_string(mesh.errors());
  ASSERT_EQ(mesh->vertices.size(), 2 * profile.size());
  ASSERT_EQ(mesh->triangles.size(), 2 * (profile.size() - 2));  // every piece but the repeated vertex's
  const double across = half_width_m * std::tan(cross_slope_deg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    // The left edge (z = -half_width) higher: the ground falls to the right.
    const Vec3 left = mesh->vertices[2 * i], right = mesh->vertices[2 * i + 1];
    EXPECT_NEAR(left.x, profile[i].x, 5e-7);
    EXPECT_NEAR(left.y, profile[i].y + across, 5e-7);
    EXPECT_NEAR(left.z, -half_width_m, 5e-7);
    EXPECT_NEAR(right.x, profile[i].x, 5e-7);
    EXPECT_NEAR(right.y, profile[i].y - across, 5e-7);
    EXPECT_NEAR(right.z, half_width_m, 5e-7);
  }
  // Counter-clockwise seen from where the normal points: up on a tread or slope, on a riser toward its
  // lower side (the walker going up, the way ahead going down), as format_ground_obj says.
  int up = 0, toward_walker = 0, ahead = 0;
  for (const Triangle& t : mesh->triangles) {
    for (const std::uint32_t v : t) ASSERT_LT(v, mesh->vertices.size());
    const Vec3 a = mesh->vertices[t[0]], b = mesh->vertices[t[1]], c = mesh->vertices[t[2]];
    const Vec3 n = cross(b - a, c - a);
    const std::size_t piece = std::min({t[0], t[1], t[2]}) / 2;
    const Vec2 d = profile[piece + 1] - profile[piece];
    EXPECT_GT(dot(n, Vec3{-d.y, d.x, 0.0}), 0.0) << piece;
    if (d.x > 0) {
      EXPECT_GT(n.y, 0.0) << piece;
      ++up;
    } else {
      EXPECT_NEAR(n.y, 0.0, 1e-9) << piece;
      ++(d.y > 0 ? toward_walker : ahead);
      EXPECT_LT(d.y > 0 ? n.x : -n.x, 0.0) << piece;
    }
  }
  EXPECT_EQ(up, 10);  // the level start, three treads and the slope: two triangles each
  EXPECT_EQ(toward_walker, 4);
  EXPECT_EQ(ahead, 2);
}

TEST(GroundObjReader, ReadsTheWrittenFile) {
  const auto path = std::filesystem::temp_directory_path() / "fuzzygait_ground_obj_test" / "ground.obj";
  const std::vector<Vec2> profile = {{0.0, 0.0}, {1.0, 0.1}};
  ASSERT_EQ(write_ground_obj(path, profile, 1.0), "");
  const auto back = read_ground_obj(path);
  ASSERT_TRUE(back.ok()) << to_string(back.errors());
  EXPECT_EQ(back->vertices.size(), 4u);
  EXPECT_EQ(back->triangles.size(), 2u);
  std::filesystem::remove_all(path.parent_path());
  const auto missing = read_ground_obj("/nonexistent/ground.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.errors().front().to_string().find("/nonexistent/ground.obj: cannot read"),
            std::string::npos);
}

TEST(GroundObjReader, FansAFaceOfMoreThanThreeCornersFromItsFirst) {
  EXPECT_EQ(triangles_of(kFourVertices + "f 1 2 3 4\n"), (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(triangles_of(kFourVertices + "v 0 0 2\nf 1 2 3 4 5\n"),
            (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST(GroundObjReader, ANegativeIndexCountsBackFromTheLastVertexSoFar) {
  EXPECT_EQ(triangles_of(kFourVertices + "f -4 -3 -1\nv 5 5 5\nf -1 -2 -5\n"),
            (std::vector<Triangle>{{0, 1, 3}, {4, 3, 0}}));
}

TEST(GroundObjReader, ReadsEveryCornerForm) {
  const std::string uv_and_normals = "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 1 0\n";
  const std::vector<Triangle> first{{0, 1, 2}};
  EXPECT_EQ(triangles_of(kFourVertices + uv_and_normals + "f 1/1 2/2 3/3\n"), first);
  EXPECT_EQ(triangles_of(kFourVertices + uv_and_normals + "f 1//1 2//1 3//1\n"), first);
  EXPECT_EQ(triangles_of(kFourVertices + uv_and_normals + "f 1/1/1 2/2/1 3/3/1\n"), first);
  EXPECT_EQ(triangles_of(kFourVertices + uv_and_normals + "f -4/-3/-1 -3/-2/-1 -2/-1/-1\n"), first);
  EXPECT_EQ(triangles_of(kFourVertices + "f 1 2/2 3//1\n"), first);  // mixed, as some tools write
}

TEST(GroundObjReader, IgnoresCommentsBlankLinesAndWhatAGroundHasNoUseFor) {
  const std::string text =
      "# exported by a tool\r\n"
      "mtllib ground.mtl\r\n"
      "\r\n"
      "o Ground\n"
      "g terrain part\n"
      "   \t\n"
      "usemtl Grass\n"
      "s off\n"
      "v 0 0 0 1.0\n"          // with w
      "v 1 0 0 0.2 0.5 0.1\n"  // with the colours some tools write
      "\tv  1   0   1  # a comment after a vertex\n"
      "vt 0.5 0.5\n"
      "vn 0 1 0\n"
      "vp 0.5\n"
      "l 1 2\n"
      "p 3\n"
      "f 1 2 3 # a comment after a face\n"
      "#f 1 2 99\n";
  const auto mesh = parse_ground_obj(text, "g.obj");
  ASSERT_TRUE(mesh.ok()) << to_string(mesh.errors());
  ASSERT_EQ(mesh->vertices.size(), 3u);
  EXPECT_EQ(mesh->vertices[2].x, 1.0);
  EXPECT_EQ(mesh->vertices[2].z, 1.0);
  EXPECT_EQ(mesh->triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(GroundObjReader, AnUnknownKeywordIsAnError) {
  EXPECT_NE(errors_of(kFourVertices + "f 1 2 3\n  curv 0 1 2\n")
                .find("g.obj:6:3: expected a keyword v, f, o, g, s, vn, vt, vp, usemtl, mtllib, l or p, "
                      "found 'curv'"),
            std::string::npos)
      << errors_of(kFourVertices + "f 1 2 3\n  curv 0 1 2\n");
  EXPECT_NE(errors_of("V 0 0 0\n").find("g.obj:1:1: expected a keyword"), std::string::npos);  // case matters
}

TEST(GroundObjReader, AVertexOfTooFewNumbersIsAnError) {
  EXPECT_NE(errors_of("v 0 0 0\nv 1 0\nv 1 1 1\nf 1 2 3\n")
                .find("g.obj:2:6: expected 3 numbers x y z after 'v', found 2"),
            std::string::npos)
      << errors_of("v 0 0 0\nv 1 0\nv 1 1 1\nf 1 2 3\n");
  EXPECT_NE(errors_of("v\n").find("g.obj:1:2: expected 3 numbers x y z after 'v', found 0"),
            std::string::npos);
}

TEST(GroundObjReader, ACoordinateThatIsNotAFiniteNumberIsAnError) {
  const std::string faces = "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  EXPECT_NE(errors_of("v 0 abc 0\n" + faces).find("g.obj:1:5: expected a finite number for y, found 'abc'"),
            std::string::npos)
      << errors_of("v 0 abc 0\n" + faces);
  EXPECT_NE(errors_of("v nan 0 0\n" + faces).find("g.obj:1:3: expected a finite number for x, found 'nan'"),
            std::string::npos);
  EXPECT_NE(errors_of("v 0 0 -inf\n" + faces).find("g.obj:1:7: expected a finite number for z, found '-inf'"),
            std::string::npos);
  EXPECT_NE(errors_of("v 0 0 0 1,5\n" + faces).find("g.obj:1:9: expected a finite number for w, found '1,5'"),
            std::string::npos);
  EXPECT_NE(errors_of("v 0 0 1e400\n" + faces).find("g.obj:1:7: expected a finite number for z"),
            std::string::npos);
}

TEST(GroundObjReader, ACoordinateBeyondAMillionMetresIsAnError) {
  const std::string faces = "v 0 0 0\nv 1 0 0\nf 1 2 3\n";
  EXPECT_TRUE(parse_ground_obj("v 1e6 0 -1e6\n" + faces, "g.obj").ok());
  EXPECT_NE(errors_of("v 0 1000000.5 0\n" + faces)
                .find("g.obj:1:5: expected a coordinate within 1e6 m of the origin, found '1000000.5'"),
            std::string::npos)
      << errors_of("v 0 1000000.5 0\n" + faces);
}

TEST(GroundObjReader, AnIndexOfZeroOrOutOfRangeIsAnError) {
  EXPECT_NE(errors_of(kFourVertices + "f 1 0 2\n")
                .find("g.obj:5:5: expected a vertex index other than 0 (OBJ counts from 1), found '0'"),
            std::string::npos)
      << errors_of(kFourVertices + "f 1 0 2\n");
  EXPECT_NE(errors_of(kFourVertices + "f 1 2 5\n")
                .find("g.obj:5:7: expected a vertex index from 1 to 4 or from -4 to -1 (the vertices so "
                      "far), found '5'"),
            std::string::npos)
      << errors_of(kFourVertices + "f 1 2 5\n");
  EXPECT_NE(errors_of(kFourVertices + "f -5 1 2\n").find("g.obj:5:3: expected a vertex index from 1 to 4"),
            std::string::npos);
  EXPECT_NE(errors_of("f 1 2 3\n" + kFourVertices)
                .find("g.obj:1:3: expected a vertex ('v' line) before the first face"),
            std::string::npos);
  EXPECT_NE(
      errors_of(kFourVertices + "f 1 2 99999999999999999999\n").find("g.obj:5:7: expected a face corner"),
      std::string::npos);
  EXPECT_NE(errors_of(kFourVertices + "f 1 2 -9223372036854775808\n")
                .find("g.obj:5:7: expected a vertex index from 1 to 4"),
            std::string::npos);
}

TEST(GroundObjReader, ACornerOfAnotherFormIsAnError) {
  for (const char* corner : {"3/", "3/0", "3//", "3/1/1/1", "x", "/3", "3.0", "+3", "3/a"}) {
    EXPECT_NE(
        errors_of(kFourVertices + "f 1 2 " + corner + "\n")
            .find(std::string(
                      "g.obj:5:7: expected a face corner a, a/t, a//n or a/t/n of indices other than 0, "
                      "found '") +
                  corner + "'"),
        std::string::npos)
        << corner << ": " << errors_of(kFourVertices + "f 1 2 " + corner + "\n");
  }
}

TEST(GroundObjReader, AFaceOfFewerThanThreeCornersIsAnError) {
  EXPECT_NE(errors_of(kFourVertices + "f 1 2 3\nf 1 2\n")
                .find("g.obj:6:6: expected at least 3 vertices after 'f', found 2"),
            std::string::npos)
      << errors_of(kFourVertices + "f 1 2 3\nf 1 2\n");
  EXPECT_NE(errors_of(kFourVertices + "f 1 2 3\nf\n")
                .find("g.obj:6:2: expected at least 3 vertices after 'f', found 0"),
            std::string::npos);
}

TEST(GroundObjReader, AFileWithoutATriangleIsAnError) {
  EXPECT_NE(errors_of("").find("g.obj:1:1: expected at least one face ('f a b c'), found none"),
            std::string::npos);
  EXPECT_NE(errors_of(kFourVertices).find("g.obj:5:1: expected at least one face"), std::string::npos)
      << errors_of(kFourVertices);
  EXPECT_NE(errors_of("# nothing\nv 0 0 0").find("g.obj:2:8: expected at least one face"), std::string::npos)
      << errors_of("# nothing\nv 0 0 0");
}

TEST(GroundObjReader, ReportsEveryBadLineAtOnce) {
  const auto result = parse_ground_obj("v 0 0 x\nv 1 0 0\nv 1 1 1\nf 1 2 0\nq\nf 1 2 3\n", "g.obj");
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 3u) << to_string(result.errors());
  EXPECT_EQ(result.errors()[0].line, 1u);
  EXPECT_EQ(result.errors()[1].line, 4u);
  EXPECT_EQ(result.errors()[2].line, 5u);
}

TEST(GroundObjReader, MoreThanFourMillionVerticesOrTrianglesIsAnError) {
  std::string many_vertices;
  many_vertices.reserve(8 * 4'000'001);
  for (int i = 0; i < 4'000'001; ++i) many_vertices += "v 0 0 0\n";
  EXPECT_NE(errors_of(many_vertices).find("g.obj:4000001:1: too many vertices (at most 4000000 expected)"),
            std::string::npos);
  std::string big_face = "v 0 0 0\nv 1 0 0\nv 1 0 1\nf";
  big_face.reserve(big_face.size() + 2 * 4'000'003);
  for (int i = 0; i < 4'000'003; ++i) big_face += " 1";
  EXPECT_NE(errors_of(big_face).find("g.obj:4:1: too many triangles (at most 4000000 expected)"),
            std::string::npos);
  big_face.resize(big_face.size() - 2);  // 4000002 corners: exactly 4 million triangles
  const auto at_the_limit = parse_ground_obj(big_face, "g.obj");
  ASSERT_TRUE(at_the_limit.ok()) << to_string(at_the_limit.errors());
  EXPECT_EQ(at_the_limit->triangles.size(), 4'000'000u);
}

}  // namespace
}  // namespace fuzzygait::motion
