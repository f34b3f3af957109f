// The 3D view: the camera's names and numbers, its projection, the shapes of a frame, and `render --camera`
// on a real walk's folder (motion3d.csv and ground.obj as `fuzzygait walk` writes them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzzygait/render/film3d.hpp"
#include "fuzzygait/render/view3d.hpp"
#include "fuzzygait/render/walk_folder.hpp"
#include "render/png_probe.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait {
namespace {

namespace fs = std::filesystem;
using motion::Vec3;
using render::Camera3d;
using render::CameraSpec;
using render::Shape;

CameraSpec camera(std::string_view text) {
  std::string error;
  auto spec = render::parse_camera_spec(text, error);
  EXPECT_TRUE(spec) << error;
  return spec.value_or(CameraSpec{});
}

std::string camera_error(std::string_view text) {
  std::string error;
  EXPECT_FALSE(render::parse_camera_spec(text, error)) << text;
  return error;
}

TEST(CameraSpec, NamesAndNumbers) {
  EXPECT_EQ(camera("front").azimuth_deg, 0);
  EXPECT_EQ(camera("right").azimuth_deg, 90);
  EXPECT_EQ(camera("side").azimuth_deg, 90);
  EXPECT_EQ(camera("left").azimuth_deg, -90);
  EXPECT_EQ(camera("back").azimuth_deg, 180);
  EXPECT_GT(camera("top").elevation_deg, 80);
  EXPECT_EQ(camera("three-quarter").azimuth_deg, CameraSpec{}.azimuth_deg);
  const auto numbers = camera("30,12.5");
  EXPECT_EQ(numbers.azimuth_deg, 30);
  EXPECT_EQ(numbers.elevation_deg, 12.5);
  EXPECT_EQ(numbers.distance_m, 0);  // framed from the body
  EXPECT_EQ(camera("-45,20,6").distance_m, 6);
}

TEST(CameraSpec, AnythingElseSaysWhatWasExpected) {
  EXPECT_NE(camera_error("sideways").find("expected front, back, left, right, side, top, three-quarter, or AZ,EL"),
            std::string::npos);
  EXPECT_NE(camera_error("30").find("expected"), std::string::npos);
  EXPECT_NE(camera_error("1,2,3,4").find("expected"), std::string::npos);
  EXPECT_NE(camera_error("30,x").find("the elevation 'x' is not a number"), std::string::npos);
  EXPECT_NE(camera_error("30,10,nan").find("the distance 'nan' is not a number"), std::string::npos);
  EXPECT_NE(camera_error("30,95").find("the elevation 95 is outside -60..89 deg"), std::string::npos);
  EXPECT_NE(camera_error("400,10").find("the azimuth 400 is outside"), std::string::npos);
  EXPECT_NE(camera_error("30,10,0.1").find("the distance 0.1 is outside 0.3..100 m"), std::string::npos);
  EXPECT_NE(camera_error("").find("expected"), std::string::npos);
}

TEST(Camera3d, LooksAtItsTargetFromTheGivenSide) {
  CameraSpec spec;
  spec.distance_m = 4.0;
  spec.elevation_deg = 0.0;
  const Vec3 target{2.0, 0.5, 0.0};
  // From the character's right (the side view): forward is to the picture's right, up is up.
  spec.azimuth_deg = 90.0;
  const Camera3d side(spec, target, 0, 0, 400, 300);
  EXPECT_NEAR(side.eye().z, 4.0, 1e-12);
  const Vec3 at_target = side.to_camera(target);
  EXPECT_NEAR(at_target.z, 4.0, 1e-12);
  const Vec2 centre = side.to_pixels(at_target);
  EXPECT_NEAR(centre.x, 200.0, 1e-9);
  EXPECT_NEAR(centre.y, 150.0, 1e-9);
  const Vec2 ahead = side.to_pixels(side.to_camera({3.0, 0.5, 0.0}));
  EXPECT_NEAR(ahead.x - 200.0, side.pixels_per_metre_at(4.0), 1e-9);  // one metre at 4 m
  EXPECT_LT(side.to_pixels(side.to_camera({2.0, 1.5, 0.0})).y, 150.0);
  // 30 deg field of view: 300 px cover 2 tan(15 deg) x 4 m.
  EXPECT_NEAR(side.pixels_per_metre_at(4.0), 300.0 / (2 * std::tan(degrees_to_radians(15.0)) * 4.0), 1e-9);
  // From the front: the character's right (+z) is on the picture's left.
  spec.azimuth_deg = 0.0;
  const Camera3d front(spec, target, 0, 0, 400, 300);
  EXPECT_NEAR(front.eye().x, 6.0, 1e-12);
  EXPECT_LT(front.to_pixels(front.to_camera({2.0, 0.5, 0.5})).x, 200.0);
  // Elevated: the eye above the target, looking down at it.
  spec.elevation_deg = 30.0;
  const Camera3d above(spec, target, 0, 0, 400, 300);
  EXPECT_NEAR(above.eye().y, 0.5 + 4.0 * 0.5, 1e-12);
  EXPECT_NEAR(above.to_pixels(above.to_camera(target)).y, 150.0, 1e-9);
}

motion::Motion3d standing_figure() {
  motion::Motion3d m;
  m.time_s = {0.0, 1.0 / 60};
  std::array<Vec3, motion::kBodyPoints3d> p{};
  for (int side = 0; side < 2; ++side) {
    const double z = side ? 0.09 : -0.09;
    const std::size_t b = 1 + 6 * static_cast<std::size_t>(side);
    p[b] = {0, 0.92, z};
    p[b + 1] = {0, 0.48, z};
    p[b + 2] = {0, 0.08, z};
    p[b + 3] = {-0.06, 0, z};
    p[b + 4] = {0.14, 0, z};
    p[b + 5] = {0.2, 0, z};
    const std::size_t a = 16 + 3 * static_cast<std::size_t>(side);
    p[a] = {0, 1.45, z * 2};
    p[a + 1] = {0, 1.15, z * 2};
    p[a + 2] = {0, 0.9, z * 2};
  }
  p[0] = {0, 0.95, 0};
  p[13] = {0, 1.25, 0};
  p[14] = {0, 1.5, 0};
  p[15] = {0, 1.62, 0};
  m.points = {p, p};
  m.contacts = {{true, false}, {true, true}};
  return m;
}

TEST(View3d, GroundFirstThenTheFigureFarToNear) {
  const auto motion = standing_figure();
  EXPECT_NEAR(render::measured_leg_m(motion), 0.84, 1e-12);
  const auto ground = render::flat_ground_under(motion);
  ASSERT_EQ(ground.triangles.size(), 2u);
  EXPECT_EQ(ground.vertices[0].y, 0.0);
  CameraSpec spec = camera("three-quarter");
  spec.distance_m = render::framing_distance(spec, motion);
  EXPECT_GT(spec.distance_m, 3.0);
  const Camera3d cam(spec, render::follow(motion, 0).target, 0, 0, 320, 400);
  const auto shapes = render::view3d_shapes(motion, 0, ground, cam);
  // The figure last: every bone, the left sole in contact, the head.
  constexpr std::size_t kFigure = 23 + 1 + 1;
  ASSERT_GT(shapes.size(), kFigure);
  const std::size_t first_of_figure = shapes.size() - kFigure;
  std::size_t polygons = 0, discs = 0, ground_lines = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    for (std::size_t k = 0; k < s.count; ++k) EXPECT_TRUE(std::isfinite(s.points[k].x) && std::isfinite(s.points[k].y));
    if (i >= first_of_figure) {
      EXPECT_NE(s.kind, Shape::Kind::kPolygon) << "a ground face drawn over the figure";
      discs += s.kind == Shape::Kind::kDisc;
      continue;
    }
    EXPECT_NE(s.kind, Shape::Kind::kDisc);
    polygons += s.kind == Shape::Kind::kPolygon;
    ground_lines += s.kind == Shape::Kind::kLine;
  }
  // Two triangles (the figure's 0.26 m by 0.36 m and a metre beyond it all round), each cut into n x n
  // pieces, n = ceil(longest edge / 0.2 m).
  EXPECT_NEAR(ground.vertices[2].x - ground.vertices[0].x, 2.26, 1e-12);
  EXPECT_NEAR(ground.vertices[1].z - ground.vertices[0].z, 2.36, 1e-12);
  const std::size_t n = static_cast<std::size_t>(std::ceil(std::hypot(2.36, 2.26) / 0.2));
  EXPECT_EQ(polygons, 2 * n * n);
  EXPECT_EQ(discs, 1u);  // the head
  // The grid's lines every 0.5 m, cut by the pieces, and the outline of the quad (its diagonal is no crease).
  EXPECT_GT(ground_lines, 4u * 12u);
  // Two feet down at frame 1: one more sole; without the grid only the outline's pieces are lines: four
  // edges of 2.26 and 2.36 m in pieces of at most 0.2 m.
  const auto both = render::view3d_shapes(motion, 1, ground, cam, {.grid_spacing_m = 0});
  EXPECT_EQ(both.size(), 2 * n * n + 2u * (12u + 12u) + 1u + 23u + 2u);
}

TEST(View3d, GroundBehindTheEyeIsCutAtTheNearPlane) {
  // From the front at a low elevation the ground runs on under and behind the camera.
  const auto motion = standing_figure();
  motion::GroundMesh ground;
  ground.vertices = {{-50, 0, -2}, {-50, 0, 2}, {50, 0, 2}, {50, 0, -2}};
  ground.triangles = {{0, 1, 2}, {0, 2, 3}};
  CameraSpec spec = camera("front");
  spec.distance_m = 3.0;
  const Camera3d cam(spec, render::follow(motion, 0).target, 0, 0, 320, 400);
  const auto shapes = render::view3d_shapes(motion, 0, ground, cam, {.grid_spacing_m = 0});
  // The horizon lies above the picture's middle by the focal length times tan(elevation).
  const double focal = 0.5 * 400 / std::tan(degrees_to_radians(0.5 * spec.fov_deg));
  const double horizon = 200.0 - focal * std::tan(degrees_to_radians(spec.elevation_deg));
  std::size_t faces = 0;
  for (const Shape& s : shapes) {
    if (s.kind != Shape::Kind::kPolygon) continue;
    ++faces;
    EXPECT_GE(s.count, 3u);
    for (std::size_t k = 0; k < s.count; ++k) {
      // Every corner in front of the eye: finite, and below the horizon (the ground is under the eye).
      EXPECT_TRUE(std::isfinite(s.points[k].x));
      EXPECT_GT(s.points[k].y, horizon);
      EXPECT_LT(s.points[k].y, 1e5);
    }
  }
  // The two triangles, cut into pieces of about 20 cm for the painter's sort (the ones behind the eye gone).
  EXPECT_GT(faces, 1000u);
}

class Render3dCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = fs::temp_directory_path() / ("fuzzygait_test_render3d_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    const auto walk = testing::run_cli("walk --terrain stairs:0.16:0.3:4 --steps 6 --out " + folder_.string());
    ASSERT_EQ(walk.exit_code, 0) << walk.err;
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }
  static fs::path out(const std::string& name) { return folder_ / name; }
  static fs::path folder_;
};
fs::path Render3dCli::folder_;

TEST_F(Render3dCli, FolderReadsBackAsTheWalkWroteIt) {
  const auto walk = render::read_walk_folder_3d(folder_);
  ASSERT_TRUE(walk.ok()) << to_string(walk.errors());
  EXPECT_TRUE(walk->ground_from_file);
  EXPECT_GT(walk->motion.points.size(), 100u);
  // Stairs: treads and risers, two triangles a piece.
  EXPECT_GE(walk->ground.triangles.size(), 2u * 9u);
}

TEST_F(Render3dCli, FilmstripFromEveryNamedCamera) {
  std::string previous;
  for (const char* name : {"three-quarter", "front", "back", "left", "right", "top", "20,30,5"}) {
    const fs::path png = out(std::string("strip_") + name + ".png");
    const auto result =
        testing::run_cli("render " + folder_.string() + " --camera " + name + " --poses 6 --columns 3 --out " + png.string());
    ASSERT_EQ(result.exit_code, 0) << name << ": " << result.err;
    const std::string bytes = testing::read_text(png);
    EXPECT_NE(bytes, previous) << name << " draws the same picture as the camera before it";
    previous = bytes;
    const testing::PngImage image(bytes);
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image.width(), 3 * 264 + 4);
    EXPECT_EQ(image.height(), 2 * 344 + 4);
    // Every cell holds the ground and the figure: many colours in its middle.
    for (int cell = 0; cell < 6; ++cell) {
      const int left = 4 + cell % 3 * 264, top = 4 + cell / 3 * 344;
      EXPECT_GT(image.distinct_colours(left + 40, top + 40, left + 220, top + 300), 20u) << name << " cell " << cell;
    }
  }
  const auto svg = testing::run_cli("render " + folder_.string() + " --camera front --out " + out("strip.svg").string());
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_NE(testing::read_text(out("strip.svg")).find("<svg"), std::string::npos);
}

TEST_F(Render3dCli, VideoThroughACamera) {
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  const auto result = testing::run_cli("render " + folder_.string() + " --camera 60,20 --out " + out("walk.mp4").string() +
                                       " --fps 10 --width 320 --height 240");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto walk = render::read_walk_folder_3d(folder_);
  ASSERT_TRUE(walk.ok());
  const auto probe = testing::run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                          "stream=nb_read_frames,width,height -of csv=p=0 " + out("walk.mp4").string());
  EXPECT_EQ(probe.out, "320,240," + std::to_string(render::video_frame_count(walk->motion, 10.0)) + "\n");
}

TEST_F(Render3dCli, BadCameraOrFilesExitWithTheReason) {
  auto result = testing::run_cli("render " + folder_.string() + " --camera sideways --out " + out("x.png").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--camera 'sideways': expected front"), std::string::npos) << result.err;
  result = testing::run_cli("render " + folder_.string() + " --camera 10,99 --out " + out("x.png").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("elevation 99"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out("x.png")));

  // A copy of the folder with a broken ground.obj, then without motion3d.csv.
  const fs::path broken = folder_ / "broken";
  fs::create_directories(broken);
  fs::copy_file(folder_ / "motion3d.csv", broken / "motion3d.csv");
  std::ofstream(broken / "ground.obj") << "v 0 0 0\nv 1 0 0\nv 1 0 1\nf 1 2 9\n";
  result = testing::run_cli("render " + broken.string() + " --camera front --out " + out("y.png").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("ground.obj:4:"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out("y.png")));
  // Without ground.obj: level ground under the feet.
  fs::remove(broken / "ground.obj");
  result = testing::run_cli("render " + broken.string() + " --camera front --out " + out("y.png").string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  fs::remove(broken / "motion3d.csv");
  result = testing::run_cli("render " + broken.string() + " --camera front --out " + out("z.png").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no motion3d.csv"), std::string::npos) << result.err;
  // A motion3d.csv cut off in a row.
  std::ofstream(broken / "motion3d.csv") << testing::read_text(folder_ / "motion3d.csv").substr(0, 2000);
  result = testing::run_cli("render " + broken.string() + " --camera front --out " + out("z.png").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("motion3d.csv:"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out("z.png")));
}

}  // namespace
}  // namespace fuzzygait
