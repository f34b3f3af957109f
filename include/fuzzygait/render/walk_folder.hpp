#pragma once
// What the artist's tools read from a walk's output folder (`fuzzygait walk --out DIR` or
// `fuzzygait analyze --out DIR`): motion.csv, and terrain.csv and body.json where they are present.
#include <filesystem>
#include <optional>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"

namespace fuzzygait::render {

struct WalkFolder {
  motion::Clip clip;           // body from body.json, else measured from the first frame's points
  std::vector<Vec2> terrain;   // terrain.csv, else level ground under the lowest foot point
};

// Every problem of every file, each naming file:line:column. The folder must hold motion.csv.
Result<WalkFolder> read_walk_folder(const std::filesystem::path& folder);

struct WalkFolder3d {
  motion::Motion3d motion;    // motion3d.csv
  motion::GroundMesh ground;  // ground.obj, else level ground under the lowest point (flat_ground_under)
  bool ground_from_file = false;
};

// The 3D files `fuzzygait walk --out` writes: motion3d.csv (required) and ground.obj where present. Every
// problem of both files, each naming file:line:column.
Result<WalkFolder3d> read_walk_folder_3d(const std::filesystem::path& folder);

// Segment lengths measured from a frame's points (for a folder without body.json).
body::SegmentLengths measured_body(const motion::Frame& frame);

struct StrideCurves {
  std::optional<motion::JointCurves> left, right;  // nullopt: that leg has no complete stride
  std::size_t left_strides = 0, right_strides = 0;
};

// Each leg's cycle-normalized mean curves over its strides (after the first, as motion::mean_cycle says).
StrideCurves stride_curves(const motion::Clip& clip);

}  // namespace fuzzygait::render
