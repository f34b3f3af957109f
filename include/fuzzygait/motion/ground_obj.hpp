#pragma once
// ground.obj (DESIGN.md, "Beyond the sagittal plane"): the ground a walk stood on, as a Wavefront OBJ of
// triangles in DESIGN.md's frame (metres, x forward, y up, z to the character's right), which Blender and
// game engines import with their defaults onto the same world as motion.glb. The terrain profile (the
// polyline of terrain.csv, risers included) is extruded across the walking direction from z = -half_width
// to +half_width; every triangle faces out of the ground: up, or on a riser toward its lower side.
#include <filesystem>
#include <span>
#include <string>

#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::motion {

// Precondition (asserted): at least two vertices in non-decreasing x, half_width_m > 0. A cross slope
// (degrees, + falling to the right) tilts the ground across: the height at z is the profile's less z tan.
std::string format_ground_obj(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg = 0.0);
// Empty on success, else a message naming the file and the reason.
std::string write_ground_obj(const std::filesystem::path& path, std::span<const Vec2> profile, double half_width_m,
                             double cross_slope_deg = 0.0);

}  // namespace fuzzygait::motion
