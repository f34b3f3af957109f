#pragma once
// A walk output folder written from the synthetic walk with the motion layer's own writers, for tests of
// the commands that read one.
#include <filesystem>
#include <string>

#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "render/synthetic_walk.hpp"

namespace fuzzygait::testing {

inline std::filesystem::path write_synthetic_walk_folder(const std::string& name, double duration_s = 3.0) {
  const auto folder = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(folder);
  const auto clip = synthetic_walk(duration_s);
  const std::vector<Vec2> terrain{{-5, 0}, {2, 0}, {2, 0.17}, {2.3, 0.17}, {12, 0.17}};
  if (!motion::write_motion_csv(folder / "motion.csv", clip).empty() ||
      !motion::write_terrain_csv(folder / "terrain.csv", terrain).empty() ||
      !motion::write_body_json(folder / "body.json", clip.body).empty())
    return {};
  return folder;
}

}  // namespace fuzzygait::testing
