// character_step/fuzzygait: one internal step of one walking character (all its controllers in the exact
// additive form, stance and swing kinematics, trailing-leg IK, contacts), the figure DESIGN.md budgets at
// well under a microsecond. The walk is the one bench_gait_setup.hpp shares with character_step/fuzzylite.
// Every controller of the default set is evaluated through its SpeedCurve (the exact closed form of a
// one-input additive controller); character_step/fuzzygait_controllers asks the compiled controllers.
// character_step/fuzzygait3d is the same step followed by the pose in 3D (Gait::frame, then Body3d: the
// frontal controller at both sides' phases, both legs solved in 3D, every joint's rotation as a quaternion
// and the skeleton's forward kinematics to motion3d.csv's points), as if every internal step were an
// output frame: the most a 3D character can cost per step.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "bench_gait_setup.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"

namespace {

// Steps one warmed character for the whole benchmark, whatever feeds the workspace its speeds.
void step_warmed_character(benchmark::State& state, const fuzzygait::bench::BenchWalk& walk,
                           fuzzygait::gait::ControllerSet::Workspace& workspace) {
  auto character = fuzzygait::bench::warmed_state(*walk.gait, workspace);
  const auto steps_before = character.steps;
  for (auto _ : state) {
    walk.gait->step(character, workspace);
    benchmark::DoNotOptimize(character);
  }
  state.counters["heel_strikes"] = static_cast<double>(character.steps - steps_before);
  if (character.stalled || !std::isfinite(character.hip.x)) state.SkipWithError("the walk stalled");
}

void character_step_fuzzygait(benchmark::State& state) {
  const auto& walk = fuzzygait::bench::BenchWalk::get();
  auto workspace = walk.set->make_workspace();
  step_warmed_character(state, walk, workspace);
}
BENCHMARK(character_step_fuzzygait)->Name("character_step/fuzzygait");

void character_step_fuzzygait3d(benchmark::State& state) {
  using namespace fuzzygait;
  const auto& walk = bench::BenchWalk::get();
  auto workspace = walk.set->make_workspace();
  const gait::Body3d body3d(walk.gait->body(), walk.set->frontal(), gait::body3d_settings_for(*walk.gait));
  auto character = bench::warmed_state(*walk.gait, workspace);
  gait::Body3dState state3d;
  gait::StepPoints points;
  motion::SkeletonPose pose;
  motion::SkeletonWorld world;
  const auto steps_before = character.steps;
  for (auto _ : state) {
    walk.gait->step(character, workspace, points);
    body3d.pose(state3d, walk.gait->frame(character, points), pose);
    motion::skeleton_world(body3d.skeleton(), pose, world);
    auto body_points = motion::body_points_3d(body3d.skeleton(), world);
    benchmark::DoNotOptimize(body_points);
  }
  state.counters["heel_strikes"] = static_cast<double>(character.steps - steps_before);
  if (character.stalled || !std::isfinite(pose.root_m.z)) state.SkipWithError("the walk stalled");
}
BENCHMARK(character_step_fuzzygait3d)->Name("character_step/fuzzygait3d");

// The 3D pose alone (Body3d::pose, forward kinematics, motion3d.csv's points) over a recorded second of the
// walk's frames at the internal step's rate, replayed in order: what character_step/fuzzygait3d adds.
void replay_body3d_pose(benchmark::State& state, const fuzzygait::world::Path* path) {
  using namespace fuzzygait;
  const auto& walk = bench::BenchWalk::get();
  auto workspace = walk.set->make_workspace();
  gait::Body3dSettings settings = gait::body3d_settings_for(*walk.gait);
  settings.path = path;
  const gait::Body3d body3d(walk.gait->body(), walk.set->frontal(), settings);
  auto character = bench::warmed_state(*walk.gait, workspace);
  std::vector<motion::Frame> frames;
  for (int k = 0; k < 480; ++k) {
    walk.gait->step(character, workspace);
    frames.push_back(walk.gait->frame(character));
  }
  gait::Body3dState state3d;
  motion::SkeletonPose pose;
  motion::SkeletonWorld world;
  std::size_t k = 0;
  for (auto _ : state) {
    body3d.pose(state3d, frames[k], pose);
    motion::skeleton_world(body3d.skeleton(), pose, world);
    auto body_points = motion::body_points_3d(body3d.skeleton(), world);
    benchmark::DoNotOptimize(body_points);
    if (++k == frames.size()) {
      k = 0;
      state3d = {};  // the replay starts the walk again
    }
  }
}
void body3d_pose(benchmark::State& state) { replay_body3d_pose(state, nullptr); }
BENCHMARK(body3d_pose)->Name("character_step/body3d_pose");

// The same pose bent onto a path that zigzags with 2 m corners (a scene's "path"): what following it adds.
void body3d_pose_path(benchmark::State& state) {
  std::vector<fuzzygait::world::PathWaypoint> zigzag{{0.0, 0.0, 0.0}};
  for (int k = 1; k <= 40; ++k) zigzag.push_back({4.0 * k, k % 2 ? 3.0 : 0.0, 2.0});
  const auto path = fuzzygait::world::Path::build(zigzag);
  if (!path) {
    state.SkipWithError("the zigzag path did not build");
    return;
  }
  replay_body3d_pose(state, &path.value());
}
BENCHMARK(body3d_pose_path)->Name("character_step/body3d_pose_path");

// The same step with every speed from the compiled fuzzy::Controller itself, not its SpeedCurve (through
// the speed-source seam, as character_step/fuzzylite): what the closed form of the curves saves.
struct CompiledControllers {
  const fuzzygait::gait::ControllerSet* set = nullptr;
  std::vector<fuzzygait::fuzzy::Controller::Workspace> workspaces;
  static double speed(void* context, fuzzygait::gait::ControllerId id, double metric) {
    auto& self = *static_cast<CompiledControllers*>(context);
    const auto k = static_cast<std::size_t>(id);
    std::array<double, 1> in{metric}, out{0.0};
    self.set->controller(id).evaluate(in, out, self.workspaces[k]);
    return out[0];
  }
};

void character_step_fuzzygait_controllers(benchmark::State& state) {
  const auto& walk = fuzzygait::bench::BenchWalk::get();
  CompiledControllers controllers{walk.set.get(), {}};
  for (std::size_t k = 0; k < fuzzygait::gait::kControllerCount; ++k)
    controllers.workspaces.push_back(walk.set->controller(static_cast<fuzzygait::gait::ControllerId>(k)).make_workspace());
  auto workspace = walk.set->make_workspace();
  workspace.set_speed_source(&CompiledControllers::speed, &controllers);
  step_warmed_character(state, walk, workspace);
}
BENCHMARK(character_step_fuzzygait_controllers)->Name("character_step/fuzzygait_controllers");

}  // namespace
