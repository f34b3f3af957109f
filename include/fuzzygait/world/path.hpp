#pragma once
// A path in the ground plane (DESIGN.md, "Beyond the sagittal plane"): waypoints the pelvis follows, joined
// by straight legs and, at each corner, an arc of the corner's radius tangent to both legs. Built once,
// immutable; `at(s)` gives the point and heading at arc length s, allocation-free and O(log n).
//
// The walk is made along a straight line and bent onto the path: the sagittal walk's x is the arc length
// from the first waypoint, its z the distance to the path's right. A foot standing on the ground is carried
// rigidly by the heading at its own pivot, so it neither slides nor turns while it bears weight.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::world {

struct PathWaypoint {
  double x_m = 0.0;       // world x (forward at the start of a straight walk)
  double z_m = 0.0;       // world z (to the right)
  double radius_m = 0.0;  // the corner's radius here; 0: kDefaultCornerRadiusM, or the largest that fits
};

inline constexpr double kMinCornerRadiusM = 0.5;      // sharper corners need turning steps
inline constexpr double kDefaultCornerRadiusM = 1.0;
inline constexpr double kMaxCornerRadiusM = 1.0e4;
inline constexpr double kMaxPathCoordinateM = 1.0e5;  // as a scene's segment lengths
inline constexpr double kMinLegM = 0.01;               // waypoints closer than this are one point
inline constexpr std::size_t kMaxPathWaypoints = 100000;
inline constexpr double kMaxCornerTurnDeg = 150.0;     // a sharper turn is two corners

// One problem with one waypoint (or the whole path, waypoint == npos), before it is given a file position.
struct PathProblem {
  std::size_t waypoint = 0;
  std::string field;    // "x", "z", "radius", or "" for the waypoint as a whole
  std::string message;  // what was found and what was expected
};
inline constexpr std::size_t kWholePath = static_cast<std::size_t>(-1);

// Every problem of a path's waypoints: fewer than two, coordinates or radii out of range, waypoints that
// coincide, a corner sharper than kMaxCornerTurnDeg, a radius below kMinCornerRadiusM, and corners whose
// arcs do not fit on the legs between them. The scene reader and Path::build share it.
std::vector<PathProblem> check_path(std::span<const PathWaypoint> waypoints);

// A point of the path: where it is and which way it runs (heading from +x toward +z).
struct PathPoint {
  double x_m = 0.0, z_m = 0.0;
  double cos_heading = 1.0, sin_heading = 0.0;
};

// A straight leg or a corner's arc: a piece of constant curvature (1/m, + turning right, toward +z).
struct PathPiece {
  double s_begin = 0.0, length_m = 0.0;
  double x_m = 0.0, z_m = 0.0;  // where it starts
  double heading_rad = 0.0;     // its heading there
  double curvature = 0.0;
};

class Path {
 public:
  // Every problem (check_path), each message naming the waypoint: "path[2].radius: ...".
  static Result<Path> build(std::span<const PathWaypoint> waypoints);

  double length_m() const { return length_m_; }
  // The point at arc length s from the first waypoint; before 0 and past the end the first and last legs
  // run on straight.
  PathPoint at(double s) const;
  std::span<const PathPiece> pieces() const { return pieces_; }
  std::span<const PathWaypoint> waypoints() const { return waypoints_; }
  // The distance from (x, z) to the nearest point of the path (its straight run-on before and after
  // included): how far the pelvis strays from it.
  double distance_to(double x_m, double z_m) const;
  // The smallest corner radius used (0 for a path without corners).
  double smallest_radius_m() const { return smallest_radius_m_; }

 private:
  Path() = default;
  std::vector<PathWaypoint> waypoints_;
  std::vector<PathPiece> pieces_;
  std::vector<double> starts_;  // pieces_[i].s_begin, searched by at()
  double length_m_ = 0.0;
  double smallest_radius_m_ = 0.0;
};

}  // namespace fuzzygait::world
