#include "fuzzygait/motion/ground_obj.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"

namespace fuzzygait::motion {
namespace {

void append_vertex(std::string& out, double x, double y, double z) {
  char buffer[112];
  const int n = std::snprintf(buffer, sizeof buffer, "v %.6f %.6f %.6f\n", x == 0.0 ? 0.0 : x, y == 0.0 ? 0.0 : y,
                              z == 0.0 ? 0.0 : z);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

std::string format_ground_obj(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg) {
  assert(profile.size() >= 2 && half_width_m > 0.0);
  std::string out = "# fuzzygait ground: the terrain profile extruded across the walk; metres, x forward, y up, "
                    "z to the right\no ground\n";
  // Vertex 2i + 1 is profile[i] on the left edge (z = -half_width), 2i + 2 on the right edge (OBJ counts
  // from 1).
  const double across = half_width_m * std::tan(degrees_to_radians(cross_slope_deg));
  for (const Vec2 v : profile) {
    append_vertex(out, v.x, v.y + across, -half_width_m);
    append_vertex(out, v.x, v.y - across, half_width_m);
  }
  // Each piece of the profile is a quad of two triangles, wound counter-clockwise seen from the side its
  // normal (-dy, dx, 0) points to: up on ground that runs forward, and out of the step on a riser (toward
  // the walker going up, ahead going down).
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    if (profile[i].x == profile[i + 1].x && profile[i].y == profile[i + 1].y) continue;  // no area
    const std::size_t left = 2 * i + 1, right = left + 1, next_left = left + 2, next_right = left + 3;
    out += "f " + std::to_string(left) + " " + std::to_string(right) + " " + std::to_string(next_right) + "\n";
    out += "f " + std::to_string(left) + " " + std::to_string(next_right) + " " + std::to_string(next_left) + "\n";
  }
  return out;
}

std::string write_ground_obj(const std::filesystem::path& path, std::span<const Vec2> profile, double half_width_m,
                             double cross_slope_deg) {
  return io::write_file_atomically(path, format_ground_obj(profile, half_width_m, cross_slope_deg));
}

}  // namespace fuzzygait::motion
