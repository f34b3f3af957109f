#pragma once
// ground.obj (DESIGN.md, "Beyond the sagittal plane"): the ground a walk stood on, as a Wavefront OBJ of
// triangles in DESIGN.md's frame (metres, x forward, y up, z to the character's right), which Blender and
// game engines import with their defaults onto the same world as motion.glb. The terrain profile (the
// polyline of terrain.csv, risers included) is extruded across the walking direction from z = -half_width
// to +half_width; every triangle faces out of the ground: up, or on a riser toward its lower side.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/motion/math3d.hpp"

namespace fuzzygait::motion {

// A triangle mesh ground.obj's (ground_mesh) or read from another tool's Wavefront OBJ.
struct GroundMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices, from 0
};

// Precondition (asserted): at least two vertices in non-decreasing x, half_width_m > 0. A cross slope
// (degrees, + falling to the right) tilts the ground across: the height at z is the profile's less z tan.
GroundMesh ground_mesh(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg = 0.0);
// Level ground over [x0, x1] x [z0, z1] at the given height, as two upward triangles (a path's ground).
GroundMesh level_ground_mesh(double x0, double x1, double z0, double z1, double height_m);
struct Motion3d;
// Level ground at the given height under every point the body reached, `margin_m` beyond them.
GroundMesh level_ground_under(const Motion3d& motion, double height_m, double margin_m = 1.0);
// The profile's mesh, or any mesh, as OBJ text; `what` says in the file's first comment what ground it is.
std::string format_ground_obj(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg = 0.0);
std::string format_ground_obj(const GroundMesh& mesh, std::string_view what);
// Empty on success, else a message naming the file and the reason.
std::string write_ground_obj(const std::filesystem::path& path, std::span<const Vec2> profile, double half_width_m,
                             double cross_slope_deg = 0.0);
std::string write_ground_obj(const std::filesystem::path& path, const GroundMesh& mesh, std::string_view what);

// `v x y z [w]` (further numbers, the colours some tools write, are ignored too) and `f a b c ...` lines: a
// face of more than 3 corners is fanned into triangles from its first; a corner is `a`, `a/t`, `a//n` or
// `a/t/n`, and a negative index counts back from the last vertex so far. Comments (#), blank lines and o, g,
// s, vn, vt, vp, usemtl, mtllib, l and p lines are ignored. Every problem is reported (file:line:column and
// what was expected): an unknown keyword, a vertex of fewer than 3 numbers, a coordinate that is not a finite
// number within 1e6 m, an index 0 or out of range, a face of fewer than 3 corners, no triangle at all, more
// than 4 million vertices or triangles.
Result<GroundMesh> parse_ground_obj(std::string_view text, std::string_view file_name);
Result<GroundMesh> read_ground_obj(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
