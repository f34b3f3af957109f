// character_step/fuzzygait: one internal step of one walking character (all its controllers in the exact
// additive form, stance and swing kinematics, trailing-leg IK, contacts), the figure DESIGN.md budgets at
// well under a microsecond. The walk is the one bench_gait_setup.hpp shares with character_step/fuzzylite.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_gait_setup.hpp"

namespace {

void character_step_fuzzygait(benchmark::State& state) {
  const auto& walk = fuzzygait::bench::BenchWalk::get();
  auto workspace = walk.set->make_workspace();
  auto character = fuzzygait::bench::warmed_state(*walk.gait, workspace);
  const auto steps_before = character.steps;
  for (auto _ : state) {
    walk.gait->step(character, workspace);
    benchmark::DoNotOptimize(character);
  }
  state.counters["heel_strikes"] = static_cast<double>(character.steps - steps_before);
  if (character.stalled || !std::isfinite(character.hip.x)) state.SkipWithError("the walk stalled");
}
BENCHMARK(character_step_fuzzygait)->Name("character_step/fuzzygait");

}  // namespace
