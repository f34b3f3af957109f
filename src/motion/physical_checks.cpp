#include "fuzzygait/motion/physical_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzygait::motion {
namespace {

double height_above(const TerrainPolyline& terrain, Vec2 point) {
  return point.y - terrain.height_at(point.x);
}

std::array<Vec2, 3> contact_points(const LegFrame& leg) {
  return {leg.heel, leg.ball, leg.toe};
}

std::array<double, 5> segment_lengths(const LegFrame& leg) {
  return {distance(leg.hip, leg.knee), distance(leg.knee, leg.ankle), distance(leg.ankle, leg.heel),
          distance(leg.ankle, leg.ball), distance(leg.ball, leg.toe)};
}

double lowest_foot_height(const TerrainPolyline& terrain, const LegFrame& leg) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec2 p : contact_points(leg)) lowest = std::min(lowest, height_above(terrain, p));
  return lowest;
}

void check_rigidity(const Clip& clip, PhysicalChecks& out) {
  for (int side = 0; side < 2; ++side) {
    const auto first = segment_lengths(clip.frames.front().legs[side]);
    for (const Frame& frame : clip.frames) {
      const auto now = segment_lengths(frame.legs[side]);
      for (std::size_t s = 0; s < now.size(); ++s) {
        out.max_segment_deviation_m = std::max(out.max_segment_deviation_m, std::abs(now[s] - first[s]));
      }
    }
  }
}

void check_ground_contact(const Clip& clip, const TerrainPolyline& terrain, PhysicalChecks& out) {
  out.max_support_float_m = 0.0;
  bool any_support = false;
  for (const Frame& frame : clip.frames) {
    for (const LegFrame& leg : frame.legs) {
      for (const Vec2 p : {leg.ankle, leg.heel, leg.ball, leg.toe}) {
        out.max_penetration_m = std::max(out.max_penetration_m, -height_above(terrain, p));
      }
      if (!leg.contact) continue;
      const double lowest = lowest_foot_height(terrain, leg);
      out.max_support_float_m = any_support ? std::max(out.max_support_float_m, lowest) : lowest;
      any_support = true;
    }
  }
}

void check_sliding(const Clip& clip, const TerrainPolyline& terrain, const PhysicalCheckSettings& settings,
                   PhysicalChecks& out) {
  for (int side = 0; side < 2; ++side) {
    for (std::size_t point = 0; point < 3; ++point) {
      bool grounded = false;
      Vec2 anchor;
      for (const Frame& frame : clip.frames) {
        const LegFrame& leg = frame.legs[side];
        const Vec2 p = contact_points(leg)[point];
        const bool now = leg.contact && height_above(terrain, p) <= settings.grounded_tolerance_m;
        if (now && !grounded) anchor = p;
        if (now) {
          out.max_contact_slide_m = std::max(out.max_contact_slide_m, distance(p, anchor));
          out.max_contact_slide_horizontal_m =
              std::max(out.max_contact_slide_horizontal_m, std::abs(p.x - anchor.x));
        }
        grounded = now;
      }
    }
  }
}

void check_swing_clearance(const Clip& clip, const TerrainPolyline& terrain,
                           const PhysicalCheckSettings& settings, PhysicalChecks& out) {
  out.min_swing_toe_clearance_m = std::numeric_limits<double>::infinity();
  const std::size_t n = clip.frames.size();
  for (int side = 0; side < 2; ++side) {
    std::size_t i = 1;
    while (i < n) {
      const bool toe_off = clip.frames[i - 1].legs[side].contact && !clip.frames[i].legs[side].contact;
      if (!toe_off) {
        ++i;
        continue;
      }
      std::size_t end = i;  // first frame back in contact
      while (end < n && !clip.frames[end].legs[side].contact) ++end;
      if (end == n) break;
      const double length = static_cast<double>(end - i);
      const auto margin = static_cast<std::size_t>(std::floor(settings.swing_margin_fraction * length));
      const std::size_t first = i + margin;
      const std::size_t last = end - margin;  // exclusive
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t f = first; f < last; ++f) {
        lowest = std::min(lowest, lowest_foot_height(terrain, clip.frames[f].legs[side]));
      }
      if (first < last) {
        out.min_swing_toe_clearance_m = std::min(out.min_swing_toe_clearance_m, lowest);
        ++out.swings_judged;
      }
      i = end;
    }
  }
}

}  // namespace

PhysicalChecks check_physics(const Clip& clip, const TerrainPolyline& terrain,
                             const PhysicalCheckSettings& settings) {
  PhysicalChecks out;
  if (clip.frames.empty()) {
    out.min_swing_toe_clearance_m = std::numeric_limits<double>::infinity();
    return out;
  }
  check_rigidity(clip, out);
  check_ground_contact(clip, terrain, out);
  check_sliding(clip, terrain, settings, out);
  check_swing_clearance(clip, terrain, settings, out);
  return out;
}

}  // namespace fuzzygait::motion
