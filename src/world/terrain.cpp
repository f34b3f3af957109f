#include "fuzzygait/world/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fuzzygait::world {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Feature level(double x_begin, double x_end, double y) {
  return {FeatureType::kFlat, x_begin, x_end, y, y, 0.0};
}

// Appends the features of one valid segment that starts at (x, y).
void append_segment(std::vector<Feature>& out, const SceneSegment& s, int index, double x, double y) {
  if (s.type == SegmentType::kStairs) {
    for (int k = 0; k < s.count; ++k) {
      // From the segment's start, not accumulated, so a long flight ends where count * run says.
      const double x_begin = x + k * s.run_m;
      const double x_end = x + (k + 1) * s.run_m;
      const double tread_y = y + (k + 1) * s.rise_m;
      out.push_back({FeatureType::kTread, x_begin, x_end, tread_y, tread_y, 0.0, index, k});
    }
    return;
  }
  Feature f = level(x, x + s.length_m, y);
  f.segment_index = index;
  if (s.type == SegmentType::kSlope) {
    f.type = FeatureType::kSlope;
    f.angle_rad = degrees_to_radians(s.slope_deg);
    f.y_end = y + s.length_m * std::tan(f.angle_rad);
  }
  out.push_back(f);
}

// Distance from p to the segment a-b (a may equal b).
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length_sq = dot(ab, ab);
  const double t = length_sq > 0.0 ? std::clamp(dot(p - a, ab) / length_sq, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

// Distance from p to the horizontal ray from `from` toward -x (toward_left) or +x.
double distance_to_ray(Vec2 p, Vec2 from, bool toward_left) {
  const bool beside = toward_left ? p.x <= from.x : p.x >= from.x;
  return beside ? std::abs(p.y - from.y) : distance(p, from);
}

}  // namespace

Terrain::Terrain() : Terrain(std::vector<Feature>{level(-kInfinity, 0.0, 0.0), level(0.0, kInfinity, 0.0)}) {}

Terrain::Terrain(std::vector<Feature> features) : features_(std::move(features)) {
  starts_.reserve(features_.size());
  for (const auto& f : features_) starts_.push_back(f.x_begin);
  vertices_.reserve(features_.size() * 2);
  vertices_.push_back({-kLeadInM, 0.0});
  for (std::size_t i = 0; i + 1 < features_.size(); ++i) {
    const Feature& f = features_[i];
    if (i > 0 && f.y_begin != vertices_.back().y) vertices_.push_back({f.x_begin, f.y_begin});  // a riser
    vertices_.push_back({f.x_end, f.y_end});
  }
}

Result<Terrain> Terrain::build(const SceneDescription& scene) {
  Diagnostics problems;
  for (std::size_t i = 0; i < scene.segments.size(); ++i) {
    for (const auto& p : check_segment(scene.segments[i])) {
      problems.push_back({"", 0, 0, "segments[" + std::to_string(i) + "]." + p.field + ": " + p.message});
    }
  }
  if (const std::string size = check_scene_size(scene); problems.empty() && !size.empty()) {
    problems.push_back({"", 0, 0, size});
  }
  if (const std::string wrong = check_cross_slope(scene.cross_slope_deg); !wrong.empty())
    problems.push_back({"", 0, 0, "cross_slope_deg: " + wrong});
  std::optional<Path> path;
  if (!scene.path.empty()) {
    auto built = Path::build(scene.path);
    if (built) {
      path.emplace(std::move(built).value());
    } else {
      problems.insert(problems.end(), built.errors().begin(), built.errors().end());
    }
    for (const std::string& wrong : check_level_for_path(scene)) problems.push_back({"", 0, 0, wrong});
  }
  if (!problems.empty()) return problems;
  std::vector<Feature> features;
  features.reserve(static_cast<std::size_t>(terrain_feature_count(scene)));
  features.push_back(level(-kInfinity, 0.0, 0.0));
  for (std::size_t i = 0; i < scene.segments.size(); ++i) {
    const Feature& last = features.back();
    append_segment(features, scene.segments[i], static_cast<int>(i), last.x_end, last.y_end);
  }
  features.push_back(level(features.back().x_end, kInfinity, features.back().y_end));
  Terrain terrain(std::move(features));
  terrain.cross_slope_deg_ = scene.cross_slope_deg;
  terrain.path_ = std::move(path);
  return terrain;
}

double Terrain::signed_distance(Vec2 p) const {
  const double vertical = height_at(p.x) - p.y;
  // The vertical distance bounds the nearest one, so only vertices within it horizontally can be nearer.
  const double reach = std::abs(vertical);
  double nearest = reach;
  const auto by_x = [](const Vec2& v, double x) { return v.x < x; };
  const auto first = std::lower_bound(vertices_.begin(), vertices_.end(), p.x - reach, by_x);
  std::size_t i = first == vertices_.begin() ? 0 : static_cast<std::size_t>(first - vertices_.begin()) - 1;
  if (i == 0) nearest = std::min(nearest, distance_to_ray(p, vertices_.front(), true));
  for (; i + 1 < vertices_.size() && vertices_[i].x <= p.x + reach; ++i) {
    nearest = std::min(nearest, distance_to_segment(p, vertices_[i], vertices_[i + 1]));
  }
  if (i + 1 >= vertices_.size()) nearest = std::min(nearest, distance_to_ray(p, vertices_.back(), false));
  return vertical > 0.0 ? -nearest : nearest;
}

std::vector<Vec2> Terrain::vertices_between(double x0, double x1) const {
  std::vector<Vec2> out{{x0, height_at(x0)}};
  if (!(x1 > x0)) return out;
  const auto by_x = [](const Vec2& v, double x) { return v.x < x; };
  auto i = static_cast<std::size_t>(std::lower_bound(vertices_.begin(), vertices_.end(), x0, by_x) -
                                    vertices_.begin());
  // At a riser on x0 the polyline starts on the higher tread: skip the riser's lower end if it comes first.
  std::size_t highest = i;
  for (std::size_t j = i; j < vertices_.size() && vertices_[j].x == x0; ++j) {
    if (vertices_[j].y > vertices_[highest].y) highest = j;
  }
  if (i < vertices_.size() && vertices_[i].x == x0) i = highest + 1;
  for (; i < vertices_.size() && vertices_[i].x < x1; ++i) out.push_back(vertices_[i]);
  // At a riser on x1 the polyline ends on the higher tread: climb it, or stop before dropping.
  const std::size_t first_at_end = i;
  std::size_t end_highest = i;
  for (std::size_t j = i; j < vertices_.size() && vertices_[j].x == x1; ++j) {
    if (vertices_[j].y > vertices_[end_highest].y) end_highest = j;
  }
  if (first_at_end < vertices_.size() && vertices_[first_at_end].x == x1) {
    for (std::size_t j = first_at_end; j <= end_highest; ++j) out.push_back(vertices_[j]);
  } else {
    out.push_back({x1, height_at(x1)});
  }
  return out;
}

}  // namespace fuzzygait::world
