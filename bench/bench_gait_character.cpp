// character_step/fuzzygait: one internal step of one walking character (all its controllers in the exact
// additive form, stance and swing kinematics, trailing-leg IK, contacts), the figure DESIGN.md budgets at
// well under a microsecond. The walk is the one bench_gait_setup.hpp shares with character_step/fuzzylite.
// Every controller of the default set is evaluated through its SpeedCurve (the exact closed form of a
// one-input additive controller); character_step/fuzzygait_controllers asks the compiled controllers.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "bench_gait_setup.hpp"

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
