// character_step/fuzzylite: the walk of bench_gait_setup.hpp with every controller speed evaluated by a
// fuzzylite 6 engine imported from the same FLL files (fl::FllImporter), the paper's approach on the usual
// library, through the speed-source seam of ControllerSet::Workspace. Compare with
// character_step/fuzzygait (bench_gait_character.cpp), run side by side in the same binary.
//   character_step/fuzzylite          the library's usual calls: setInputValue(name), process,
//                                     getOutputValue(name)
//   character_step/fuzzylite_direct   fuzzylite at its fastest: the variables held by pointer, no lookup
#ifdef FUZZYGAIT_HAVE_FUZZYLITE
#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "bench_gait_setup.hpp"

namespace {

using namespace fuzzygait;

// The nine engines of the default set, with their variables' names and pointers.
struct FuzzyliteSet {
  std::array<std::unique_ptr<fl::Engine>, gait::kControllerCount> engines;
  std::array<fl::InputVariable*, gait::kControllerCount> inputs{};
  std::array<fl::OutputVariable*, gait::kControllerCount> outputs{};
  std::array<std::string, gait::kControllerCount> input_names;
  const std::string output_name = "velocity";

  FuzzyliteSet() {
    const std::string folder = std::string(FUZZYGAIT_CONTROLLERS_DIR) + "/default/";
    for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
      const auto& info = gait::controller_info(static_cast<gait::ControllerId>(k));
      engines[k].reset(fl::FllImporter().fromFile(folder + info.file + ".fll"));
      std::string status;
      if (!engines[k]->isReady(&status)) throw std::runtime_error(std::string(info.file) + ": " + status);
      input_names[k] = info.input;
      inputs[k] = engines[k]->getInputVariable(info.input);
      outputs[k] = engines[k]->getOutputVariable("velocity");
    }
  }

  static double speed_by_name(void* context, gait::ControllerId id, double metric) {
    auto& set = *static_cast<FuzzyliteSet*>(context);
    const auto k = static_cast<std::size_t>(id);
    set.engines[k]->setInputValue(set.input_names[k], metric);
    set.engines[k]->process();
    return set.engines[k]->getOutputValue(set.output_name);
  }

  static double speed_direct(void* context, gait::ControllerId id, double metric) {
    auto& set = *static_cast<FuzzyliteSet*>(context);
    const auto k = static_cast<std::size_t>(id);
    set.inputs[k]->setValue(metric);
    set.engines[k]->process();
    return set.outputs[k]->getValue();
  }
};

void character_step_fuzzylite(benchmark::State& state, gait::ControllerSet::Workspace::SpeedSource source) {
  const auto& walk = bench::BenchWalk::get();
  FuzzyliteSet fuzzylite;
  auto workspace = walk.set->make_workspace();
  workspace.set_speed_source(source, &fuzzylite);
  auto character = bench::warmed_state(*walk.gait, workspace);
  const auto steps_before = character.steps;
  for (auto _ : state) {
    walk.gait->step(character, workspace);
    benchmark::DoNotOptimize(character);
  }
  // Still walking on fuzzylite's speeds (sampled centroid, resolution 100, against the exact form).
  state.counters["heel_strikes"] = static_cast<double>(character.steps - steps_before);
  if (character.stalled || !std::isfinite(character.hip.x)) state.SkipWithError("the fuzzylite walk stalled");
}
BENCHMARK_CAPTURE(character_step_fuzzylite, by_name, &FuzzyliteSet::speed_by_name)
    ->Name("character_step/fuzzylite");
BENCHMARK_CAPTURE(character_step_fuzzylite, direct, &FuzzyliteSet::speed_direct)
    ->Name("character_step/fuzzylite_direct");

}  // namespace
#endif
