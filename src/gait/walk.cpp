// Running a walk and sampling it into a clip.
#include "fuzzygait/gait/walk.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzygait::gait {
namespace {

void widen(WalkResult& r, const motion::Frame& f) {
  for (const auto& leg : f.legs) {
    for (Vec2 p : {leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe}) {
      r.min_x = std::min(r.min_x, p.x);
      r.max_x = std::max(r.max_x, p.x);
    }
  }
}

}  // namespace

WalkResult simulate_walk(const Gait& gait, const WalkRun& run, const std::function<void(int, int)>& on_step) {
  WalkResult result;
  result.clip.fps = run.fps;
  result.clip.body = gait.body();
  auto workspace = gait.controllers().make_workspace();
  auto state = gait.start(run.start);
  // A walk that has not taken its steps in twice their time is stuck; stop it rather than hang.
  const double time_limit = 2.0 * gait.step_period_s() * (run.steps + 2) + 2.0;
  const double frame_period = 1.0 / run.fps;
  result.clip.frames.reserve(static_cast<std::size_t>(time_limit * run.fps) + 2);
  auto emit = [&](std::size_t k) {
    auto f = gait.frame(state);
    f.time_s = static_cast<double>(k) * frame_period;
    widen(result, f);
    result.clip.frames.push_back(f);
  };
  result.min_x = result.max_x = state.hip.x;
  std::size_t next_frame = 0;
  emit(next_frame++);
  bool finished = run.steps <= 0;
  while (!finished && state.time_s < time_limit) {
    gait.step(state, workspace);
    if (state.landed) {
      result.steps_taken = static_cast<int>(state.steps);
      if (on_step) on_step(result.steps_taken, run.steps);
    }
    while (state.time_s >= static_cast<double>(next_frame) * frame_period - kFrameTimeToleranceS) {
      emit(next_frame++);
      finished = result.steps_taken >= run.steps;
    }
    result.stalled = result.stalled || state.stalled != 0;
  }
  return result;
}

int steps_to_path_end(const Gait& gait, const world::Path& path, double start_x_m) {
  // Two more than the distance needs: the first step starts from standing and the last may land short.
  const double steps = std::ceil((path.length_m() - start_x_m) / gait.step_length_m()) + 2.0;
  return static_cast<int>(std::clamp(steps, 1.0, 1e7));
}

void end_at_path_end(const world::Path& path, motion::Clip& clip) {
  const auto past = std::find_if(clip.frames.begin(), clip.frames.end(),
                                 [&path](const motion::Frame& f) { return f.root.x >= path.length_m(); });
  if (past != clip.frames.end()) clip.frames.erase(past + 1, clip.frames.end());
}

}  // namespace fuzzygait::gait
