#include "fuzzygait/render/view3d.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>

#include "fuzzygait/render/plot.hpp"

namespace fuzzygait::render {
namespace {

using motion::Vec3;

Vec3 normalized(Vec3 v) {
  const double n = v.length();
  return n > 0 ? v * (1.0 / n) : v;
}

struct NamedCamera {
  std::string_view name;
  double azimuth_deg, elevation_deg;
};

constexpr NamedCamera kNamedCameras[] = {
    {"front", 0, 8},  {"back", 180, 8},  {"left", -90, 5},         {"right", 90, 5},
    {"side", 90, 5},  {"top", 90, 89},   {"three-quarter", 40, 15},
};

bool parse_number(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}

std::string expected_camera() {
  return "expected front, back, left, right, side, top, three-quarter, or AZ,EL[,DIST] (degrees about the "
         "vertical from the front toward the right, degrees above the ground, metres)";
}

// Sutherland-Hodgman against the near plane: the part of a convex polygon in front of the eye.
std::vector<Vec3> clip_to_near(std::span<const Vec3> polygon) {
  std::vector<Vec3> out;
  const double near = Camera3d::near_m();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec3 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const bool a_in = a.z >= near, b_in = b.z >= near;
    if (a_in) out.push_back(a);
    if (a_in != b_in) out.push_back(a + (b - a) * ((near - a.z) / (b.z - a.z)));
  }
  return out;
}

struct Layered {
  double depth;
  Shape shape;
};

// A line between two camera-space points, cut at the near plane; false where it lies wholly behind.
bool line_shape(const Camera3d& camera, Vec3 a, Vec3 b, double width_m, Rgb colour, Shape& shape) {
  const double near = Camera3d::near_m();
  if (a.z < near && b.z < near) return false;
  if (a.z < near) a = a + (b - a) * ((near - a.z) / (b.z - a.z));
  if (b.z < near) b = b + (a - b) * ((near - b.z) / (a.z - b.z));
  shape.kind = Shape::Kind::kLine;
  shape.count = 2;
  shape.points[0] = camera.to_pixels(a);
  shape.points[1] = camera.to_pixels(b);
  const double depth = 0.5 * (a.z + b.z);
  shape.size_px = std::clamp(width_m * camera.pixels_per_metre_at(depth), 1.0, 12.0);
  shape.colour = colour;
  return true;
}

Rgb shaded(Rgb base, double light) { return {base.r * light, base.g * light, base.b * light}; }

// Where the plane `axis` = c cuts the triangle: false where it misses or only touches a corner.
bool cut_triangle(const std::array<Vec3, 3>& t, int axis, double c, Vec3& from, Vec3& to) {
  const auto coordinate = [axis](Vec3 v) { return axis == 0 ? v.x : v.z; };
  Vec3 hits[2];
  int count = 0;
  for (int i = 0; i < 3 && count < 2; ++i) {
    const Vec3 a = t[static_cast<std::size_t>(i)], b = t[static_cast<std::size_t>((i + 1) % 3)];
    const double da = coordinate(a) - c, db = coordinate(b) - c;
    if ((da < 0) == (db < 0) || da == db) continue;
    hits[count++] = a + (b - a) * (da / (da - db));
  }
  if (count < 2) return false;
  from = hits[0];
  to = hits[1];
  return true;
}

// The ground is cut into pieces no longer than this before the painter's sort: a tread two metres long sorted
// as one triangle would cover the riser beside it in half the views, where small pieces sort as they hide.
constexpr double kPieceM = 0.2;
// Pieces at most, so that a mesh far larger than the view keeps the picture quick (its pieces grow).
constexpr double kMaxPieces = 60000;

void add_piece(std::vector<Layered>& out, const std::array<Vec3, 3>& world, Vec3 normal, const Camera3d& camera,
               const View3dSettings& settings) {
  const Vec3 light = normalized({0.35, 1.0, 0.55});
  constexpr Rgb kGround{0.80, 0.72, 0.58}, kGrid{0.55, 0.47, 0.35};
  const std::array<Vec3, 3> in_camera{camera.to_camera(world[0]), camera.to_camera(world[1]),
                                      camera.to_camera(world[2])};
  const auto polygon = clip_to_near(in_camera);
  if (polygon.size() < 3) return;
  const double depth = (in_camera[0].z + in_camera[1].z + in_camera[2].z) / 3.0;
  // Lit from above (both faces alike, so the underside of a mesh wound either way still reads).
  const double light_share = 0.55 + 0.45 * std::abs(dot(normal, light));
  Shape face;
  face.kind = Shape::Kind::kPolygon;
  face.colour = shaded(kGround, light_share);
  // A clipped triangle has at most 4 corners.
  face.count = static_cast<std::uint8_t>(polygon.size());
  for (std::size_t k = 0; k < polygon.size(); ++k) face.points[k] = camera.to_pixels(polygon[k]);
  out.push_back({depth, face});
  if (settings.grid_spacing_m <= 0 || std::abs(normal.y) < 0.5) return;  // no grid on risers
  for (int axis : {0, 2}) {
    const auto along = [axis](Vec3 v) { return axis == 0 ? v.x : v.z; };
    const double low = std::min({along(world[0]), along(world[1]), along(world[2])});
    const double high = std::max({along(world[0]), along(world[1]), along(world[2])});
    for (double k = std::ceil(low / settings.grid_spacing_m); k * settings.grid_spacing_m <= high; ++k) {
      Vec3 a, b;
      if (!cut_triangle(world, axis, k * settings.grid_spacing_m, a, b)) continue;
      Shape line;
      // The same depth as its face, after it: the stable sort keeps a line on its own piece.
      if (line_shape(camera, camera.to_camera(a), camera.to_camera(b), 0.006, kGrid, line))
        out.push_back({depth, line});
    }
  }
}

// The mesh's creases (an edge between faces more than 20 deg apart: a stair's nosing, the foot of a riser)
// and its outline (an edge of one face), in pieces, drawn dark so that steps read from any side.
void add_creases(std::vector<Layered>& out, const motion::GroundMesh& ground, const Camera3d& camera, double piece_m) {
  // Beyond this many faces the edges cost more than they show (the pieces are large then anyway).
  if (ground.triangles.size() > 100000) return;
  constexpr Rgb kCrease{0.35, 0.28, 0.18};
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Vec3>> faces_of_edge;
  for (const auto& t : ground.triangles) {
    const Vec3 normal = normalized(
        cross(ground.vertices[t[1]] - ground.vertices[t[0]], ground.vertices[t[2]] - ground.vertices[t[0]]));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(normal);
    }
  }
  const double cos_crease = std::cos(degrees_to_radians(20.0));
  for (const auto& [edge, normals] : faces_of_edge) {
    if (normals.size() == 2 && std::abs(dot(normals[0], normals[1])) > cos_crease) continue;
    const Vec3 from = ground.vertices[edge.first], to = ground.vertices[edge.second];
    const int pieces = static_cast<int>(std::clamp(std::ceil((to - from).length() / piece_m), 1.0, 256.0));
    for (int i = 0; i < pieces; ++i) {
      const Vec3 a = camera.to_camera(from + (to - from) * (static_cast<double>(i) / pieces));
      const Vec3 b = camera.to_camera(from + (to - from) * (static_cast<double>(i + 1) / pieces));
      Shape line;
      // Sorted as if most of a piece nearer, so that it is drawn over the pieces it borders (whose middles
      // lie up to that much nearer) and under what stands in front of it.
      if (line_shape(camera, a, b, 0.01, kCrease, line)) out.push_back({0.5 * (a.z + b.z) - 0.75 * piece_m, line});
    }
  }
}

void add_ground(std::vector<Layered>& out, const motion::GroundMesh& ground, const Camera3d& camera,
                const View3dSettings& settings) {
  const auto corners = [&ground](std::size_t i) {
    const auto& t = ground.triangles[i];
    return std::array<Vec3, 3>{ground.vertices[t[0]], ground.vertices[t[1]], ground.vertices[t[2]]};
  };
  const auto cuts_of = [](const std::array<Vec3, 3>& w, double piece_m) {
    const double longest =
        std::max({(w[1] - w[0]).length(), (w[2] - w[1]).length(), (w[0] - w[2]).length()});
    return std::clamp(std::ceil(longest / piece_m), 1.0, 64.0);
  };
  double pieces = 0;
  for (std::size_t i = 0; i < ground.triangles.size(); ++i) pieces += std::pow(cuts_of(corners(i), kPieceM), 2);
  const double piece_m = kPieceM * std::max(1.0, std::sqrt(pieces / kMaxPieces));
  for (std::size_t i = 0; i < ground.triangles.size(); ++i) {
    const auto w = corners(i);
    const Vec3 normal = normalized(cross(w[1] - w[0], w[2] - w[0]));
    // n x n pieces on the barycentric grid: i + j <= n gives the upright ones, the rest the inverted.
    const int n = static_cast<int>(cuts_of(w, piece_m));
    const auto at = [&w, n](int a, int b) {
      const double u = static_cast<double>(a) / n, v = static_cast<double>(b) / n;
      return w[0] + (w[1] - w[0]) * u + (w[2] - w[0]) * v;
    };
    for (int a = 0; a < n; ++a) {
      for (int b = 0; a + b < n; ++b) {
        add_piece(out, {at(a, b), at(a + 1, b), at(a, b + 1)}, normal, camera, settings);
        if (a + b + 1 < n) add_piece(out, {at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)}, normal, camera, settings);
      }
    }
  }
  add_creases(out, ground, camera, piece_m);
  // The path, in the footstep target's magenta, sorted as the creases are (a hair above the ground).
  constexpr Rgb kPath{0.78, 0.12, 0.63};
  for (std::size_t i = 1; i < settings.path_line.size(); ++i) {
    const Vec3 a = camera.to_camera(settings.path_line[i - 1] + Vec3{0, 0.002, 0});
    const Vec3 b = camera.to_camera(settings.path_line[i] + Vec3{0, 0.002, 0});
    Shape line;
    if (line_shape(camera, a, b, 0.015, kPath, line)) out.push_back({0.5 * (a.z + b.z) - 0.75 * piece_m, line});
  }
  // Far to near, so that nearer pieces (a tread's edge, the riser before it) cover the ones behind.
  std::stable_sort(out.begin(), out.end(), [](const Layered& a, const Layered& b) { return a.depth > b.depth; });
}

struct Bone {
  std::size_t from, to;
  int side;  // 0 left, 1 right, 2 trunk and head
};

// motion3d.csv's points: 0 pelvis, 1-6 left hip to toe, 7-12 right, 13 chest, 14 neck, 15 head,
// 16-18 left shoulder to wrist, 19-21 right.
constexpr Bone kBones[] = {
    {0, 1, 0},   {1, 2, 0},   {2, 3, 0},   {3, 4, 0},   {4, 5, 0},   {5, 6, 0},   {3, 5, 0},
    {0, 7, 1},   {7, 8, 1},   {8, 9, 1},   {9, 10, 1},  {10, 11, 1}, {11, 12, 1}, {9, 11, 1},
    {0, 13, 2},  {13, 14, 2}, {14, 15, 2}, {14, 16, 2}, {16, 17, 0}, {17, 18, 0}, {14, 19, 2},
    {19, 20, 1}, {20, 21, 1},
};

void add_figure(std::vector<Layered>& out, const motion::Motion3d& motion, std::size_t frame, const Camera3d& camera) {
  const auto& points = motion.points[frame];
  const double leg = measured_leg_m(motion);
  constexpr Rgb kTrunk{0.22, 0.22, 0.25}, kContact{0.08, 0.63, 0.24};
  const Rgb side_colour[] = {palette::kLeft, palette::kRight, kTrunk};
  std::array<Vec3, motion::kBodyPoints3d> c{};
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = camera.to_camera(points[i]);
  for (const Bone& bone : kBones) {
    Shape line;
    if (line_shape(camera, c[bone.from], c[bone.to], 0.028 * leg, side_colour[bone.side], line))
      out.push_back({0.5 * (c[bone.from].z + c[bone.to].z), line});
  }
  // A planted foot's sole (heel to ball) in the contact colour, as the side view marks it.
  for (int side = 0; side < 2; ++side) {
    if (!motion.contacts[frame][static_cast<std::size_t>(side)]) continue;
    const std::size_t heel = 4 + 6 * static_cast<std::size_t>(side);
    Shape sole;
    if (line_shape(camera, c[heel], c[heel + 1], 0.034 * leg, kContact, sole))
      out.push_back({0.5 * (c[heel].z + c[heel + 1].z) - 1e-3, sole});
  }
  if (c[15].z >= Camera3d::near_m()) {
    Shape head;
    head.kind = Shape::Kind::kDisc;
    head.count = 1;
    head.points[0] = camera.to_pixels(c[15]);
    // Winter's head radius, 0.065 of the body height, with the height 1/0.53 leg lengths.
    head.size_px = 0.065 / 0.53 * leg * camera.pixels_per_metre_at(c[15].z);
    head.colour = kTrunk;
    out.push_back({c[15].z, head});
  }
}

}  // namespace

std::optional<CameraSpec> parse_camera_spec(std::string_view text, std::string& error) {
  for (const NamedCamera& named : kNamedCameras) {
    if (text == named.name) {
      CameraSpec spec;
      spec.azimuth_deg = named.azimuth_deg;
      spec.elevation_deg = named.elevation_deg;
      return spec;
    }
  }
  const auto parts = split_commas(text);
  if (parts.size() < 2 || parts.size() > 3) {
    error = "'" + std::string(text) + "': " + expected_camera();
    return std::nullopt;
  }
  CameraSpec spec;
  double* fields[] = {&spec.azimuth_deg, &spec.elevation_deg, &spec.distance_m};
  const char* names[] = {"azimuth", "elevation", "distance"};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parse_number(parts[i], *fields[i])) {
      error = "'" + std::string(text) + "': the " + names[i] + " '" + std::string(parts[i]) + "' is not a number; " +
              expected_camera();
      return std::nullopt;
    }
  }
  char range[160];
  if (std::abs(spec.azimuth_deg) > 360.0) {
    std::snprintf(range, sizeof range, "the azimuth %g is outside -360..360 deg", spec.azimuth_deg);
  } else if (spec.elevation_deg < kMinElevationDeg || spec.elevation_deg > kMaxElevationDeg) {
    std::snprintf(range, sizeof range, "the elevation %g is outside %g..%g deg", spec.elevation_deg, kMinElevationDeg,
                  kMaxElevationDeg);
  } else if (parts.size() == 3 && (spec.distance_m < kMinDistanceM || spec.distance_m > kMaxDistanceM)) {
    std::snprintf(range, sizeof range, "the distance %g is outside %g..%g m", spec.distance_m, kMinDistanceM,
                  kMaxDistanceM);
  } else {
    return spec;
  }
  error = "'" + std::string(text) + "': " + range;
  return std::nullopt;
}

Camera3d::Camera3d(const CameraSpec& spec, Vec3 target, double left_px, double top_px, double width_px,
                   double height_px, double heading_rad) {
  const double azimuth = degrees_to_radians(spec.azimuth_deg) + heading_rad;
  const double elevation = degrees_to_radians(std::clamp(spec.elevation_deg, kMinElevationDeg, kMaxElevationDeg));
  // Azimuth 0 puts the eye ahead of the character (+x), 90 on its right (+z).
  const Vec3 toward_eye{std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                        std::cos(elevation) * std::sin(azimuth)};
  eye_ = target + toward_eye * spec.distance_m;
  forward_ = toward_eye * -1.0;
  right_ = normalized(cross(forward_, {0, 1, 0}));
  up_ = cross(right_, forward_);
  focal_px_ = 0.5 * height_px / std::tan(0.5 * degrees_to_radians(spec.fov_deg));
  centre_x_px_ = left_px + 0.5 * width_px;
  centre_y_px_ = top_px + 0.5 * height_px;
}

Vec3 Camera3d::to_camera(Vec3 world) const {
  const Vec3 d = world - eye_;
  return {dot(d, right_), dot(d, up_), dot(d, forward_)};
}

Vec2 Camera3d::to_pixels(Vec3 camera) const {
  return {centre_x_px_ + focal_px_ * camera.x / camera.z, centre_y_px_ - focal_px_ * camera.y / camera.z};
}

double measured_leg_m(const motion::Motion3d& motion) {
  if (motion.points.empty()) return 0.9;
  const auto& p = motion.points.front();
  const auto leg = [&p](std::size_t hip) {
    return (p[hip] - p[hip + 1]).length() + (p[hip + 1] - p[hip + 2]).length();
  };
  const double measured = std::max(leg(1), leg(7));
  return measured > 1e-3 ? measured : 0.9;
}

Follow follow(const motion::Motion3d& motion, std::size_t frame) {
  constexpr double kWindowS = 0.6;
  const auto& times = motion.time_s;
  const double t = times[frame];
  // Symmetric about the frame, so that the average lies on the path rather than ahead of or behind it.
  const double half = std::min({kWindowS, t - times.front(), times.back() - t});
  Vec3 pelvis, right;
  double count = 0;
  for (std::size_t i = frame; i < times.size() && times[i] - t <= half + 1e-9; ++i) {
    pelvis = pelvis + motion.points[i][0];
    right = right + (motion.points[i][7] - motion.points[i][1]);
    ++count;
  }
  for (std::size_t i = frame; i-- > 0 && t - times[i] <= half + 1e-9;) {
    pelvis = pelvis + motion.points[i][0];
    right = right + (motion.points[i][7] - motion.points[i][1]);
    ++count;
  }
  pelvis = pelvis * (1.0 / count);
  // The right hip lies to the right of the left: the front is the right turned a quarter to the left.
  return {{pelvis.x, pelvis.y - 0.05 * measured_leg_m(motion), pelvis.z}, std::atan2(-right.x, right.z)};
}

double framing_distance(const CameraSpec& spec, const motion::Motion3d& motion) {
  if (spec.distance_m > 0) return spec.distance_m;
  return 1.3 * measured_leg_m(motion) / std::tan(0.5 * degrees_to_radians(spec.fov_deg));
}

motion::GroundMesh flat_ground_under(const motion::Motion3d& motion) {
  double low = 0;
  bool any = false;
  for (const auto& points : motion.points) {
    for (const Vec3& p : points) {
      low = any ? std::min(low, p.y) : p.y;
      any = true;
    }
  }
  return motion::level_ground_under(motion, low);
}

std::vector<Shape> view3d_shapes(const motion::Motion3d& motion, std::size_t frame, const motion::GroundMesh& ground,
                                 const Camera3d& camera, const View3dSettings& settings) {
  std::vector<Layered> ground_layer, figure_layer;
  add_ground(ground_layer, ground, camera, settings);
  add_figure(figure_layer, motion, frame, camera);
  std::stable_sort(figure_layer.begin(), figure_layer.end(),
                   [](const Layered& a, const Layered& b) { return a.depth > b.depth; });
  std::vector<Shape> shapes;
  shapes.reserve(ground_layer.size() + figure_layer.size());
  for (const auto& layered : ground_layer) shapes.push_back(layered.shape);
  for (const auto& layered : figure_layer) shapes.push_back(layered.shape);
  return shapes;
}

void draw_shapes(cairo_t* cr, std::span<const Shape> shapes) {
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Shape& shape : shapes) {
    cairo_set_source_rgb(cr, shape.colour.r, shape.colour.g, shape.colour.b);
    if (shape.kind == Shape::Kind::kDisc) {
      cairo_new_path(cr);
      cairo_arc(cr, shape.points[0].x, shape.points[0].y, shape.size_px, 0, 2 * kPi);
      cairo_fill(cr);
      continue;
    }
    cairo_move_to(cr, shape.points[0].x, shape.points[0].y);
    for (std::size_t k = 1; k < shape.count; ++k) cairo_line_to(cr, shape.points[k].x, shape.points[k].y);
    if (shape.kind == Shape::Kind::kPolygon) {
      cairo_close_path(cr);
      // A hairline of the same colour closes the seams between neighbouring faces.
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, 0.8);
    } else {
      cairo_set_line_width(cr, shape.size_px);
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

}  // namespace fuzzygait::render
