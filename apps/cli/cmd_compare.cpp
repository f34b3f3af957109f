// `fuzzygait compare --bvh FILE.bvh [--controllers SET]`: how closely a set walks like a capture
// (training/capture_comparison.hpp): the set walked with the capture's body at its step and cadence, its hip,
// knee and ankle over the cycle against the capture's, with the stance share and the swing knee peak.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "controller_sets.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/training/capture_comparison.hpp"

namespace fuzzygait::cli {
namespace {

struct CompareArguments {
  std::string bvh, controllers = "default";
};

void run_compare(const CompareArguments& a) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(a.bvh, ec)) throw UsageError(a.bvh + ": no such file");
  const auto set = controllers_from(a.controllers);
  auto bvh = motion::read_bvh(a.bvh);
  if (!bvh) throw InputError(bvh.errors());
  auto capture = motion::extract_sagittal(*bvh);
  if (!capture) throw InputError(capture.errors());
  auto c = training::compare_with_capture(set, capture->clip);
  if (!c) {
    auto errors = c.errors();
    for (auto& e : errors)
      if (e.file.empty()) e.file = a.bvh;
    throw InputError(errors);
  }
  std::printf("%s: %zu steady strides, step %.3f m at %.1f steps/min (v / sqrt(g L) %.3f, leg %.3f m)\n",
              a.bvh.c_str(), c->pace.strides, c->pace.step_m, c->pace.tempo_steps_per_min, c->pace.speed,
              capture->clip.body.leg_length_m());
  std::printf("%s walked at that pace with the capture's body on level ground, against the capture:\n",
              a.controllers.c_str());
  std::printf("  hip    RMSE %5.1f deg  r %.3f  (mean offset removed)\n", c->hip.rmse_deg, c->hip.r);
  std::printf("  knee   RMSE %5.1f deg  r %.3f\n", c->knee.rmse_deg, c->knee.r);
  std::printf("  ankle  RMSE %5.1f deg  r %.3f\n", c->ankle.rmse_deg, c->ankle.r);
  std::printf("  stance %.1f %% (capture %.1f), swing knee peak %.1f deg (capture %.1f)\n", c->stance_percent,
              c->capture_stance_percent, c->swing_peak_deg, c->capture_swing_peak_deg);
}

}  // namespace

void add_compare_commands(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  auto* compare = app.add_subcommand(
      "compare", "How closely a controller set walks like a capture, at the capture's step and cadence");
  compare->add_option("--bvh", args->bvh, "The capture (BVH) of a level walk")->required();
  compare->add_option("--controllers", args->controllers,
                      "controller set: a folder, or default | light | heavy (default: default)");
  compare->callback([args] { run_compare(*args); });
}

}  // namespace fuzzygait::cli
