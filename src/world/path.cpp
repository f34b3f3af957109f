#include "fuzzygait/world/path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::world {
namespace {

// Points and directions of the ground plane as (x, z).
struct Leg {
  Vec2 from, direction;
  double length_m = 0.0;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string waypoint_name(std::size_t i) { return "path[" + std::to_string(i) + "]"; }

std::vector<Leg> legs_of(std::span<const PathWaypoint> w) {
  std::vector<Leg> legs;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Vec2 a{w[i].x_m, w[i].z_m}, b{w[i + 1].x_m, w[i + 1].z_m};
    const double length = distance(a, b);
    legs.push_back({a, length > 0 ? (b - a) * (1.0 / length) : Vec2{1, 0}, length});
  }
  return legs;
}

// The signed turn at the corner between two legs, + toward +z (right).
double turn_between(const Leg& in, const Leg& out) {
  return std::atan2(cross(in.direction, out.direction), dot(in.direction, out.direction));
}

// Each corner's radius and the length of each leg its arc takes (0 at the ends and where a path runs
// straight on). Defaulted radii take what the given ones leave, half a leg each where both are defaulted.
struct Corners {
  std::vector<double> radius, tangent, turn;
};

Corners resolve_corners(std::span<const PathWaypoint> w, const std::vector<Leg>& legs) {
  Corners c;
  c.radius.assign(w.size(), 0.0);
  c.tangent.assign(w.size(), 0.0);
  c.turn.assign(w.size(), 0.0);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) c.turn[i] = turn_between(legs[i - 1], legs[i]);
  const auto half_turn_tan = [&c](std::size_t i) { return std::tan(0.5 * std::abs(c.turn[i])); };
  const auto turning = [&c, &w](std::size_t i) { return i > 0 && i + 1 < w.size() && std::abs(c.turn[i]) > 1e-9; };
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    if (!turning(i) || w[i].radius_m <= 0) continue;
    c.radius[i] = w[i].radius_m;
    c.tangent[i] = w[i].radius_m * half_turn_tan(i);
  }
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    if (!turning(i) || w[i].radius_m > 0) continue;
    const auto available = [&](std::size_t leg, std::size_t other) {
      if (!turning(other)) return legs[leg].length_m;
      return w[other].radius_m > 0 ? legs[leg].length_m - c.tangent[other] : 0.5 * legs[leg].length_m;
    };
    const double room = std::max(0.0, std::min(available(i - 1, i - 1), available(i, i + 1)));
    c.radius[i] = std::min(kDefaultCornerRadiusM, room / half_turn_tan(i));
    c.tangent[i] = c.radius[i] * half_turn_tan(i);
  }
  return c;
}

void check_waypoint(const PathWaypoint& p, std::size_t i, std::vector<PathProblem>& problems) {
  for (const auto& [field, value] : {std::pair{"x", p.x_m}, {"z", p.z_m}}) {
    if (!std::isfinite(value) || std::abs(value) > kMaxPathCoordinateM)
      problems.push_back({i, field, "expected metres within +-" + number(kMaxPathCoordinateM) + ", got " + number(value)});
  }
  if (!std::isfinite(p.radius_m) || p.radius_m < 0 || p.radius_m > kMaxCornerRadiusM) {
    problems.push_back({i, "radius", "expected a corner radius of " + number(kMinCornerRadiusM) + " to " +
                                         number(kMaxCornerRadiusM) + " m, got " + number(p.radius_m)});
  } else if (p.radius_m > 0 && p.radius_m < kMinCornerRadiusM) {
    problems.push_back({i, "radius", "a corner radius of " + number(p.radius_m) + " m is below the " +
                                         number(kMinCornerRadiusM) +
                                         " m the walk turns at (sharper corners need turning steps)"});
  }
}

}  // namespace

std::vector<PathProblem> check_path(std::span<const PathWaypoint> w) {
  std::vector<PathProblem> problems;
  if (w.size() < 2) {
    problems.push_back({kWholePath, "", "expected at least two waypoints (where the walk starts, where it goes), got " +
                                            std::to_string(w.size())});
    return problems;
  }
  if (w.size() > kMaxPathWaypoints) {
    problems.push_back({kWholePath, "", "expected at most " + std::to_string(kMaxPathWaypoints) + " waypoints, got " +
                                            std::to_string(w.size())});
    return problems;
  }
  for (std::size_t i = 0; i < w.size(); ++i) check_waypoint(w[i], i, problems);
  if (!problems.empty()) return problems;
  const auto legs = legs_of(w);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (legs[i].length_m < kMinLegM)
      problems.push_back({i + 1, "", "is within " + number(kMinLegM) + " m of " + waypoint_name(i) +
                                         "; expected the next waypoint somewhere else"});
  }
  if (!problems.empty()) return problems;
  const Corners c = resolve_corners(w, legs);
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const double turn_deg = radians_to_degrees(std::abs(c.turn[i]));
    if (turn_deg > kMaxCornerTurnDeg) {
      problems.push_back({i, "", "turns by " + number(turn_deg) + " deg; expected at most " + number(kMaxCornerTurnDeg) +
                                     " (a sharper turn is two corners)"});
    } else if (std::abs(c.turn[i]) > 1e-9 && w[i].radius_m <= 0 && c.radius[i] < kMinCornerRadiusM) {
      problems.push_back({i, "", "no radius is given, and the widest corner its legs leave room for is " +
                                     number(c.radius[i]) + " m, below the " + number(kMinCornerRadiusM) +
                                     " m the walk turns at; expected the waypoints farther apart"});
    }
  }
  if (!problems.empty()) return problems;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const double needed = c.tangent[i] + c.tangent[i + 1];
    if (needed > legs[i].length_m + 1e-9) {
      const std::size_t at = c.tangent[i + 1] > 0 ? i + 1 : i;
      problems.push_back({at, "radius", "the corners' arcs need " + number(needed) + " m of the " +
                                            number(legs[i].length_m) + " m leg from " + waypoint_name(i) + " to " +
                                            waypoint_name(i + 1) + "; expected smaller radii or the waypoints farther apart"});
    }
  }
  return problems;
}

Result<Path> Path::build(std::span<const PathWaypoint> w) {
  if (const auto problems = check_path(w); !problems.empty()) {
    Diagnostics out;
    for (const auto& p : problems) {
      std::string where = p.waypoint == kWholePath ? "path" : waypoint_name(p.waypoint);
      if (!p.field.empty()) where += "." + p.field;
      out.push_back({"", 0, 0, where + ": " + p.message});
    }
    return out;
  }
  Path path;
  path.waypoints_.assign(w.begin(), w.end());
  const auto legs = legs_of(w);
  const Corners c = resolve_corners(w, legs);
  double s = 0.0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const double heading = std::atan2(leg.direction.y, leg.direction.x);
    const double straight = std::max(0.0, leg.length_m - c.tangent[i] - c.tangent[i + 1]);
    const Vec2 from = leg.from + leg.direction * c.tangent[i];
    path.pieces_.push_back({s, straight, from.x, from.y, heading, 0.0});
    s += straight;
    if (i + 1 < legs.size() && c.tangent[i + 1] > 0) {
      const Vec2 arc_from = leg.from + leg.direction * (leg.length_m - c.tangent[i + 1]);
      const double radius = c.radius[i + 1];
      const double arc = radius * std::abs(c.turn[i + 1]);
      path.pieces_.push_back({s, arc, arc_from.x, arc_from.y, heading, std::copysign(1.0 / radius, c.turn[i + 1])});
      s += arc;
      path.smallest_radius_m_ = path.smallest_radius_m_ > 0 ? std::min(path.smallest_radius_m_, radius) : radius;
    }
  }
  path.length_m_ = s;
  for (const auto& piece : path.pieces_) path.starts_.push_back(piece.s_begin);
  return path;
}

namespace {

PathPoint point_on(const PathPiece& piece, double u) {
  const double heading = piece.heading_rad + piece.curvature * u;
  PathPoint p;
  p.cos_heading = std::cos(heading);
  p.sin_heading = std::sin(heading);
  if (piece.curvature == 0.0) {
    p.x_m = piece.x_m + u * p.cos_heading;
    p.z_m = piece.z_m + u * p.sin_heading;
  } else {
    // The integral of (cos, sin) of a heading that grows at the curvature's rate.
    p.x_m = piece.x_m + (p.sin_heading - std::sin(piece.heading_rad)) / piece.curvature;
    p.z_m = piece.z_m - (p.cos_heading - std::cos(piece.heading_rad)) / piece.curvature;
  }
  return p;
}

double distance_to_piece(const PathPiece& piece, Vec2 q) {
  const PathPoint start = point_on(piece, 0.0);
  if (piece.curvature == 0.0) {
    const Vec2 a{start.x_m, start.z_m}, d{start.cos_heading, start.sin_heading};
    const double u = std::clamp(dot(q - a, d), 0.0, piece.length_m);
    return distance(q, a + d * u);
  }
  // The centre lies a radius to the side the arc turns toward; the arc's points are at the radius from it.
  const double radius = 1.0 / std::abs(piece.curvature);
  const Vec2 right{-start.sin_heading, start.cos_heading};
  const Vec2 centre = Vec2{start.x_m, start.z_m} + right * (1.0 / piece.curvature);
  const Vec2 v = q - centre;
  const double heading = piece.curvature > 0 ? std::atan2(v.x, -v.y) : std::atan2(-v.x, v.y);
  const double u = std::remainder(heading - piece.heading_rad, 2 * kPi) / piece.curvature;
  if (u >= 0 && u <= piece.length_m) return std::abs(v.length() - radius);
  const PathPoint end = point_on(piece, piece.length_m);
  return std::min(distance(q, {start.x_m, start.z_m}), distance(q, {end.x_m, end.z_m}));
}

}  // namespace

PathPoint Path::at(double s) const {
  if (s <= 0.0) return point_on(pieces_.front(), s);
  if (s >= length_m_) {
    const PathPiece& last = pieces_.back();
    PathPoint end = point_on(last, last.length_m);
    // Past the end the last heading runs on straight.
    const double beyond = s - length_m_;
    end.x_m += beyond * end.cos_heading;
    end.z_m += beyond * end.sin_heading;
    return end;
  }
  const auto after = std::upper_bound(starts_.begin(), starts_.end(), s);
  const PathPiece& piece = pieces_[static_cast<std::size_t>(after - starts_.begin()) - 1];
  return point_on(piece, s - piece.s_begin);
}

double Path::distance_to(double x_m, double z_m) const {
  const Vec2 q{x_m, z_m};
  // The run-on before the start and past the end, as rays.
  const PathPoint first = at(0.0), last = at(length_m_);
  const Vec2 back{-first.cos_heading, -first.sin_heading}, on{last.cos_heading, last.sin_heading};
  const Vec2 a{first.x_m, first.z_m}, b{last.x_m, last.z_m};
  double nearest = distance(q, a + back * std::max(0.0, dot(q - a, back)));
  nearest = std::min(nearest, distance(q, b + on * std::max(0.0, dot(q - b, on))));
  for (const PathPiece& piece : pieces_) nearest = std::min(nearest, distance_to_piece(piece, q));
  return nearest;
}

}  // namespace fuzzygait::world
