#pragma once
// The terrain as an immutable piecewise-linear profile y = h(x), built once from a SceneDescription.
// Queries are exact, allocation-free (except vertices_between, which makes a polyline for terrain.csv)
// and O(log n) in the number of features. Immutable after build: any number of characters and threads
// may query one Terrain at once.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/world/scene.hpp"

namespace fuzzygait::world {

enum class FeatureType { kFlat, kSlope, kTread };

// One linear piece of ground: a flat, a slope, or one tread of a flight of stairs. A riser is the jump
// between a tread and its neighbour at a shared x. The lead-in (before x = 0) starts at -infinity and the
// run-out (after the last segment) ends at +infinity.
struct Feature {
  FeatureType type = FeatureType::kFlat;
  double x_begin = 0.0;
  double x_end = 0.0;
  double y_begin = 0.0;    // height at x_begin (for the lead-in: its constant height)
  double y_end = 0.0;      // height at x_end
  double angle_rad = 0.0;  // inclination, + uphill; 0 for flats and treads
  int segment_index = -1;  // index into SceneDescription::segments; -1 for the lead-in and the run-out
  int step_index = -1;     // stairs: 0 for the first tread after the first riser; -1 otherwise
};

inline constexpr double kLeadInM = 5.0;  // level ground written out before x = 0

class Terrain {
 public:
  // Level ground everywhere (an empty scene).
  Terrain();
  // Checks every segment (check_segment), the scene's size and its path (check_path, and level ground
  // under it); every problem reported, the message naming the segment or waypoint: "segments[2].run:
  // expected a tread depth > 0 m, got 0".
  static Result<Terrain> build(const SceneDescription& scene);

  // The point queries below are inline: a character's step asks a dozen of them, and on the few
  // features of most scenes the call would cost more than the lookup.
  // Height of the ground under x. At a riser's x: the higher tread.
  double height_at(double x) const { return height_on(feature_at(x), x); }
  // The height at x of the line through piece f: height_at(x) when f is feature_at(x).
  static double height_on(const Feature& f, double x) {
    if (f.type != FeatureType::kSlope) return f.y_begin;
    // std::lerp is exact at both ends, so vertices written to terrain.csv are heights the queries return.
    return std::lerp(f.y_begin, f.y_end, (x - f.x_begin) / (f.x_end - f.x_begin));
  }
  // Inclination of the ground under x, radians, + uphill: 0 on treads and flats.
  double surface_angle_at(double x) const { return feature_at(x).angle_rad; }
  // The piece of ground under x (at a riser's x: the higher tread).
  const Feature& feature_at(double x) const { return features_[feature_index_at(x)]; }
  // Index of feature_at(x) in features(); never decreases as x grows (NaN aside), so equal indices at
  // both ends of a span hold for every x between.
  std::size_t feature_index_at(double x) const {
    // The number of starts not above x (as std::upper_bound counts them, NaN included): for the few
    // features of most scenes a branch-free count, which the walk's many queries per step favour over a
    // search with unpredictable jumps.
    constexpr std::size_t kCountUpTo = 16;
    std::size_t not_above;
    if (starts_.size() <= kCountUpTo) {
      not_above = 0;
      for (const double start : starts_) not_above += static_cast<std::size_t>(!(x < start));
    } else {
      not_above = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), x) - starts_.begin());
    }
    std::size_t i = not_above == 0 ? 0 : not_above - 1;
    // On a riser the higher tread counts: the step's edge supports a foot, the air beside it does not.
    if (i > 0 && x == starts_[i] && features_[i - 1].y_end > features_[i].y_begin) --i;
    return i;
  }

  // Vertical depth of p below the surface: h(p.x) - p.y, > 0 when the point is in the ground. A point just
  // behind a riser's top and below the upper tread is inside.
  double depth_below_surface(Vec2 p) const { return height_at(p.x) - p.y; }
  // Euclidean distance from p to the nearest point of the profile (risers included), negative when p is in
  // the ground: the exact signed distance to the polyline.
  double signed_distance(Vec2 p) const;

  // The profile over [x0, x1] as a polyline in order of increasing x: starts at (x0, h(x0)), ends at
  // (x1, h(x1)), a riser as two vertices with the same x. Requires x0 <= x1, both finite.
  std::vector<Vec2> vertices_between(double x0, double x1) const;
  // The scene's tilt across the walk, degrees, + falling to the right: the 3D ground's height at (x, z) is
  // height_at(x) - z tan(cross slope). The sagittal walk runs on the line z = 0, where it is height_at(x).
  double cross_slope_deg() const { return cross_slope_deg_; }
  // The path the walk follows (the scene's "path"), or null: straight ahead along +x. The profile above
  // then runs along the path's arc length.
  const Path* path() const { return path_ ? &*path_ : nullptr; }

  // Every vertex from the start of the lead-in (-kLeadInM, 0) to the end of the last segment.
  std::span<const Vec2> vertices() const { return vertices_; }
  std::span<const Feature> features() const { return features_; }
  // Where the last segment ends (0 for an empty scene): after it the ground is level forever.
  double scene_end_x() const { return features_.back().x_begin; }

 private:
  explicit Terrain(std::vector<Feature> features);

  std::vector<Feature> features_;  // contiguous, sorted by x; front() is the lead-in, back() the run-out
  std::vector<double> starts_;     // features_[i].x_begin, searched on every query
  std::vector<Vec2> vertices_;
  double cross_slope_deg_ = 0.0;
  std::optional<Path> path_;
};

}  // namespace fuzzygait::world
