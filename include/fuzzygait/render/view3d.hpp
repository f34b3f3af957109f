#pragma once
// A walk seen in 3D through a pinhole camera that orbits the character and follows it: the ground mesh
// (ground.obj) shaded and gridded, the body's points (motion3d.csv) joined as a stick figure. A view is
// built as flat shapes in drawing order (the ground far to near, each piece with its grid lines, then the
// figure far to near), which cairo (render_filmstrip_3d, render_video_3d) and Dear ImGui (the viewer's 3D
// view) both draw, so every tool shows the same picture. The ground is cut into pieces of about 20 cm and
// drawn far to near (a painter's order, not a depth buffer), and the figure over it: a riser never hides a
// foot behind it.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/math3d.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/render/canvas.hpp"

namespace fuzzygait::render {

// Where the camera stands, relative to the point it follows (follow_target).
struct CameraSpec {
  double azimuth_deg = 40.0;    // about the vertical, from the character's front (0) toward its right (90)
  double elevation_deg = 15.0;  // above the ground plane
  double distance_m = 0.0;      // 0: far enough that the body fills most of the picture's height
  double fov_deg = 30.0;        // the vertical field of view
};

inline constexpr double kMinElevationDeg = -60.0, kMaxElevationDeg = 89.0;
inline constexpr double kMinDistanceM = 0.3, kMaxDistanceM = 100.0;

// "front", "back", "left", "right" (also "side", the side view `render` draws without a camera), "top",
// "three-quarter", or "AZ,EL" or "AZ,EL,DIST" (degrees, degrees, metres). Anything else: nullopt, with
// `error` saying what was expected.
std::optional<CameraSpec> parse_camera_spec(std::string_view text, std::string& error);

class Camera3d {
 public:
  // Looks at `target` from the spec's direction and distance (which must be > 0 here: see framing_distance)
  // onto the pixel rectangle at (left, top) of the given size; the azimuth counts from `heading_rad` (the
  // character's front, from +x toward +z).
  Camera3d(const CameraSpec& spec, motion::Vec3 target, double left_px, double top_px, double width_px,
           double height_px, double heading_rad = 0.0);

  motion::Vec3 eye() const { return eye_; }
  // Camera coordinates: x to the picture's right, y up, z the depth in front of the eye.
  motion::Vec3 to_camera(motion::Vec3 world) const;
  // Pixels of a point in camera coordinates with z >= near_m().
  Vec2 to_pixels(motion::Vec3 camera) const;
  double pixels_per_metre_at(double depth_m) const { return focal_px_ / depth_m; }
  static constexpr double near_m() { return 0.05; }

 private:
  motion::Vec3 eye_, right_, up_, forward_;
  double focal_px_, centre_x_px_, centre_y_px_;
};

// What the camera follows at a frame: the pelvis and the way it faces, each averaged over the frames within
// 0.6 s either side (fewer near the ends), so that the picture neither rocks with the sway nor swings with
// the pelvis's turn; the point lowered a little to the middle of the body, so that the feet and head show.
struct Follow {
  motion::Vec3 target;
  double heading_rad = 0.0;  // from +x toward +z
};
Follow follow(const motion::Motion3d& motion, std::size_t frame);
// The leg length measured on the first frame (hip to knee to ankle, the longer side).
double measured_leg_m(const motion::Motion3d& motion);
// spec.distance_m, or where it is 0 the distance at which 2.6 leg lengths fill the field of view.
double framing_distance(const CameraSpec& spec, const motion::Motion3d& motion);

// Level ground at the body's lowest point, a metre beyond every point it reached: what is drawn for a folder
// without ground.obj.
motion::GroundMesh flat_ground_under(const motion::Motion3d& motion);

struct Shape {
  enum class Kind : std::uint8_t { kPolygon, kLine, kDisc };
  Kind kind = Kind::kLine;
  std::uint8_t count = 0;      // polygon: 3 or 4 points; line: 2; disc: 1 (its centre)
  std::array<Vec2, 4> points{};
  double size_px = 1.0;        // a line's width, a disc's radius
  Rgb colour;
};

struct View3dSettings {
  double grid_spacing_m = 0.5;  // grid lines draped over the ground's walkable faces; 0: none
  // A line drawn on the ground through these points (a scene's path, sampled), sorted with the ground.
  std::span<const motion::Vec3> path_line{};
};

// One frame's shapes in drawing order. Precondition: frame < motion.points.size().
std::vector<Shape> view3d_shapes(const motion::Motion3d& motion, std::size_t frame, const motion::GroundMesh& ground,
                                 const Camera3d& camera, const View3dSettings& settings = {});

// Draws the shapes with round caps and joins, in order.
void draw_shapes(cairo_t* cr, std::span<const Shape> shapes);

}  // namespace fuzzygait::render
