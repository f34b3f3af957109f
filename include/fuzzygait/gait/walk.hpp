#pragma once
// A whole walk: a character stepped at the gait's fixed internal step and sampled at the output frame
// rate into the motion::Clip that motion.csv, motion.bvh and metrics.json are made from.
#include <cstdint>
#include <functional>

#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::gait {

struct WalkRun {
  int steps = 8;          // heel strikes to walk; the clip ends at the last one
  double fps = 60.0;      // output frames per second
  StartPose start;
};

struct WalkResult {
  motion::Clip clip;
  int steps_taken = 0;
  bool stalled = false;   // a swing foot never found the ground and was put down (a bug or an impossible scene)
  double min_x = 0.0, max_x = 0.0;  // every x a foot point reached (for terrain.csv)
};

// `on_step` (may be empty) is told each heel strike, e.g. to show progress.
WalkResult simulate_walk(const Gait& gait, const WalkRun& run, const std::function<void(int, int)>& on_step = {});

// Along a path (world::Terrain::path): the steps that carry the walk from start_x to the path's end, and the
// clip cut at the frame where the pelvis reaches it (the walk ends at the last waypoint).
int steps_to_path_end(const Gait& gait, const world::Path& path, double start_x_m);
void end_at_path_end(const world::Path& path, motion::Clip& clip);

}  // namespace fuzzygait::gait
