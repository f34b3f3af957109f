#pragma once
// The editable description of a walking scene: terrain segments in walking order (DESIGN.md, world).
// The character starts at x = 0 on height 0; the ground before x = 0 is level (at least 5 m of it is
// written out), and after the last segment the ground continues level forever.
#include <string>
#include <vector>

#include "fuzzygait/world/path.hpp"

namespace fuzzygait::world {

enum class SegmentType { kFlat, kSlope, kStairs };

struct SceneSegment {
  SegmentType type = SegmentType::kFlat;
  double length_m = 0.0;   // flat, slope: horizontal extent (along x, not along the surface)
  double slope_deg = 0.0;  // slope: + uphill, - downhill; |slope_deg| < 60
  double rise_m = 0.0;     // stairs: height of each step, + up, - down; never 0
  double run_m = 0.0;      // stairs: tread depth, > 0
  int count = 0;           // stairs: number of steps, 1 .. kMaxStairCount
};

struct SceneDescription {
  std::vector<SceneSegment> segments;
  // The ground tilted across the walking direction, degrees, + falling to the right (DESIGN.md's z): the
  // height at (x, z) is the profile's at x less z tan(cross_slope). |cross_slope_deg| <= kMaxCrossSlopeDeg.
  double cross_slope_deg = 0.0;
  // The waypoints the pelvis follows in the ground plane (path.hpp); empty: straight ahead along +x. The
  // segments then lie along the path (its arc length is their x), and a path needs them level: flat only,
  // with no cross slope.
  std::vector<PathWaypoint> path{};
};

inline SceneSegment flat_segment(double length_m) {
  return {SegmentType::kFlat, length_m, 0, 0, 0, 0};
}
inline SceneSegment slope_segment(double slope_deg, double length_m) {
  return {SegmentType::kSlope, length_m, slope_deg, 0, 0, 0};
}
inline SceneSegment stairs_segment(double rise_m, double run_m, int count) {
  return {SegmentType::kStairs, 0, 0, rise_m, run_m, count};
}

// Limits of what a scene may ask for: beyond them a scene is a typo, not a terrain.
inline constexpr double kMaxSlopeDeg = 60.0;  // exclusive
inline constexpr double kMaxCrossSlopeDeg = 20.0;  // inclusive: steeper across, people side-step
inline constexpr int kMaxStairCount = 10000;
inline constexpr double kMaxSegmentLengthM = 1.0e5;  // one flat or slope, 100 km
inline constexpr double kMaxStairRiseM = 2.0;        // |rise|, enough for a giant's stairs
inline constexpr double kMaxStairRunM = 20.0;
inline constexpr long kMaxTerrainFeatures = 1000000;  // treads + flats + slopes in one scene

const char* to_string(SegmentType type);

// One problem with one field of one segment, before it is given a file position.
struct SegmentProblem {
  std::string field;    // "length", "degrees", "rise", "run", "count"
  std::string message;  // what was found and what was expected
};

// Every problem with one segment (empty when valid). The JSON reader and the terrain builder share it.
std::vector<SegmentProblem> check_segment(const SceneSegment& segment);

// How many pieces of ground (lead-in, flats, slopes, treads, run-out) the terrain of a scene has; a scene
// with more than kMaxTerrainFeatures is refused, so a small file cannot ask for gigabytes.
long terrain_feature_count(const SceneDescription& scene);
// Empty when the scene is small enough, else the message saying how large it is and what is allowed.
std::string check_scene_size(const SceneDescription& scene);
// Empty when the cross slope is one a walk can take, else what was found and what was expected.
std::string check_cross_slope(double degrees);
// With a path, every segment that is not flat and a cross slope other than 0, each a message naming it
// ("segments[1]: ..." or "cross_slope_deg: ..."); empty without a path or on level ground.
std::vector<std::string> check_level_for_path(const SceneDescription& scene);

}  // namespace fuzzygait::world
