#include "fuzzygait/world/scene.hpp"

#include <cmath>
#include <sstream>

namespace fuzzygait::world {
namespace {

std::string number(double value) {
  if (!std::isfinite(value)) return "a non-finite number";
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

void check_length(std::vector<SegmentProblem>& problems, const SceneSegment& s) {
  if (std::isfinite(s.length_m) && s.length_m > 0.0 && s.length_m <= kMaxSegmentLengthM) return;
  problems.push_back({"length", "expected a length > 0 m and at most " + number(kMaxSegmentLengthM) +
                                    " m, got " + number(s.length_m)});
}

void check_slope(std::vector<SegmentProblem>& problems, const SceneSegment& s) {
  if (!(std::isfinite(s.slope_deg) && std::abs(s.slope_deg) < kMaxSlopeDeg)) {
    problems.push_back({"degrees",
                        "expected an inclination between -60 and 60 degrees (exclusive; + up, "
                        "- down), got " +
                            number(s.slope_deg)});
  }
  check_length(problems, s);
}

void check_stairs(std::vector<SegmentProblem>& problems, const SceneSegment& s) {
  if (!(std::isfinite(s.rise_m) && s.rise_m != 0.0 && std::abs(s.rise_m) <= kMaxStairRiseM)) {
    problems.push_back({"rise", "expected a step height other than 0 and at most " + number(kMaxStairRiseM) +
                                    " m either way (+ up, - down), got " + number(s.rise_m)});
  }
  if (!(std::isfinite(s.run_m) && s.run_m > 0.0 && s.run_m <= kMaxStairRunM)) {
    problems.push_back({"run", "expected a tread depth > 0 m and at most " + number(kMaxStairRunM) +
                                   " m, got " + number(s.run_m)});
  }
  if (s.count < 1 || s.count > kMaxStairCount) {
    problems.push_back({"count", "expected 1 to " + std::to_string(kMaxStairCount) + " steps, got " +
                                     std::to_string(s.count)});
  }
}

}  // namespace

const char* to_string(SegmentType type) {
  switch (type) {
    case SegmentType::kFlat:
      return "flat";
    case SegmentType::kSlope:
      return "slope";
    case SegmentType::kStairs:
      return "stairs";
  }
  return "unknown";
}

std::vector<SegmentProblem> check_segment(const SceneSegment& segment) {
  std::vector<SegmentProblem> problems;
  switch (segment.type) {
    case SegmentType::kFlat:
      check_length(problems, segment);
      break;
    case SegmentType::kSlope:
      check_slope(problems, segment);
      break;
    case SegmentType::kStairs:
      check_stairs(problems, segment);
      break;
  }
  return problems;
}

long terrain_feature_count(const SceneDescription& scene) {
  long count = 2;
  for (const auto& s : scene.segments)
    count += s.type == SegmentType::kStairs ? (s.count > 0 ? s.count : 0) : 1;
  return count;
}

std::string check_scene_size(const SceneDescription& scene) {
  const long count = terrain_feature_count(scene);
  if (count <= kMaxTerrainFeatures) return {};
  return "the scene has " + std::to_string(count) +
         " pieces of ground (flats, slopes, stair treads); at most " + std::to_string(kMaxTerrainFeatures) +
         " are allowed";
}

std::string check_cross_slope(double degrees) {
  if (std::isfinite(degrees) && std::abs(degrees) <= kMaxCrossSlopeDeg) return {};
  std::ostringstream text;
  text << "expected a cross slope of -" << kMaxCrossSlopeDeg << " to " << kMaxCrossSlopeDeg
       << " degrees (+ falling to the right), got " << degrees;
  return text.str();
}

}  // namespace fuzzygait::world

namespace fuzzygait::world {

std::vector<std::string> check_level_for_path(const SceneDescription& scene) {
  std::vector<std::string> problems;
  if (scene.path.empty()) return problems;
  for (std::size_t i = 0; i < scene.segments.size(); ++i) {
    if (scene.segments[i].type == SegmentType::kFlat) continue;
    problems.push_back("segments[" + std::to_string(i) + "]: a scene with a path needs level ground, got " +
                       to_string(scene.segments[i].type) +
                       "; expected flat segments (slopes and stairs are walked without a path, straight ahead)");
  }
  if (scene.cross_slope_deg != 0.0) {
    std::ostringstream text;
    text << "cross_slope_deg: a scene with a path needs level ground, got a cross slope of " << scene.cross_slope_deg
         << " deg; expected 0 or none";
    problems.push_back(text.str());
  }
  return problems;
}

}  // namespace fuzzygait::world
