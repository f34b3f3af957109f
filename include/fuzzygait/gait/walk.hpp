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

}  // namespace fuzzygait::gait
