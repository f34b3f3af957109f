#pragma once
// terrain.csv (DESIGN.md): header "x,y", the terrain profile's polyline vertices in increasing x; a stair
// riser is two vertices with the same x. The reader gives back a profile the physical checks can query.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::motion {

// The terrain as a piecewise-linear profile y = h(x), as read back from terrain.csv.
class TerrainPolyline {
 public:
  TerrainPolyline() = default;
  // Vertices in non-decreasing x, at least one (checked by the reader; asserted here).
  explicit TerrainPolyline(std::vector<Vec2> vertices);
  static TerrainPolyline flat(double height_m = 0.0);

  // Surface height at x; at a riser the higher side (a point on the riser's x is in the ground when below
  // its top); beyond the ends the end heights continue level.
  double height_at(double x) const;
  const std::vector<Vec2>& vertices() const { return vertices_; }

 private:
  std::vector<Vec2> vertices_{{0.0, 0.0}};
};

std::string format_terrain_csv(std::span<const Vec2> vertices);
std::string write_terrain_csv(const std::filesystem::path& path, std::span<const Vec2> vertices);

Result<TerrainPolyline> parse_terrain_csv(std::string_view text, const std::string& file_name);
Result<TerrainPolyline> read_terrain_csv(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
