// `fuzzygait train --bvh FILE.bvh [--bvh ...] [--from SET] --out DIR`: from captures to a controller set, by
// the training layer (training/capture_training.hpp: the style measured, the swing controllers fitted, the
// walk calibrated; several captures at different speeds give a style controller over their speeds).
// `--curves TABLE.csv` instead of a capture measures the style on a reference stride (Winter's).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/training/capture_training.hpp"
#include "fuzzygait/training/set_files.hpp"

namespace fuzzygait::cli {
namespace {

namespace fs = std::filesystem;

struct TrainArguments {
  std::vector<std::string> bvh;
  std::string curves, from = "default", out;
  std::size_t epochs = 50;
  double step_size = 0.01;
  training::StrideTiming timing;
};

void run_train(const TrainArguments& a) {
  std::error_code ec;
  if (a.bvh.empty() == a.curves.empty())
    throw UsageError("give --bvh (one capture or several) or --curves (a stride table)");
  std::vector<std::string> sources = a.bvh.empty() ? std::vector<std::string>{a.curves} : a.bvh;
  for (const auto& source : sources)
    if (!fs::is_regular_file(source, ec)) throw UsageError(source + ": no such file");
  if (!gait::ControllerSet::is_builtin(a.from) && !fs::is_directory(a.from, ec))
    throw UsageError("--from " + a.from + ": neither a shipped set (default, light, heavy) nor a folder");
  if (a.epochs == 0 || !(a.step_size > 0.0))
    throw UsageError("--epochs must be at least 1, --step-size positive");
  std::vector<motion::Clip> clips;
  for (const auto& source : a.bvh) {
    auto bvh = motion::read_bvh(source);
    if (!bvh) throw InputError(bvh.errors());
    auto capture = motion::extract_sagittal(*bvh);
    if (!capture) throw InputError(capture.errors());
    clips.push_back(std::move(capture->clip));
  }
  if (a.bvh.empty()) {
    auto table = training::clip_from_stride_table(a.curves, a.timing);
    if (!table) throw InputError(table.errors());
    clips.push_back(std::move(table).value());
  }
  auto from = training::read_set_files(a.from);
  if (!from) throw InputError(from.errors());
  // The starting set must load as a walk loads it.
  if (auto start = gait::ControllerSet::is_builtin(a.from) ? gait::ControllerSet::load_builtin(a.from)
                                                           : gait::ControllerSet::load(a.from);
      !start)
    throw InputError(start.errors());
  training::CaptureTrainingOptions options;
  options.epochs = a.epochs;
  options.step_size = a.step_size;
  options.calibrate = !a.bvh.empty();
  std::vector<training::NamedCapture> captures;
  for (std::size_t i = 0; i < clips.size(); ++i) captures.push_back({fs::path(sources[i]).stem().string(), &clips[i]});
  auto trained = training::train_from_clips(captures, *from, options);
  if (!trained) throw InputError(trained.errors());
  const std::string source = sources.size() == 1 ? sources.front() : std::to_string(sources.size()) + " captures";

  const fs::path out(a.out);
  const std::string report = source + ": " + std::to_string(trained->strides) + " steady strides\n" + trained->report;
  if (const auto problem = training::write_trained_set(*trained, out, report); !problem.empty())
    throw UsageError(problem);
  // The set must load as the walk loads it (positive, finite speeds over every metric).
  if (auto loaded = gait::ControllerSet::load(out); !loaded) throw InputError(loaded.errors());
  std::cout << report << "wrote " << out.string() << "\n";
  // Still written (it is the closest walk found), but the animator should know it is not a faithful one.
  if (trained->broken_limits > 0)
    std::cerr
        << "warning: no calibrated walk kept every limit (knee r, stance share, swing knee peak, physical "
           "checks, with margins): the written set breaks "
        << trained->broken_limits << "; see " << (out / "report.txt").string() << "\n";
}

}  // namespace

void add_train_commands(CLI::App& app) {
  auto args = std::make_shared<TrainArguments>();
  auto* train =
      app.add_subcommand("train", "Learn a controller set (style and swing knee timing) from a capture");
  train->add_option("--bvh", args->bvh,
                    "The capture (BVH) of a walk; several (--bvh A --bvh B ...) of one walker at different speeds "
                    "give a set whose style follows the speed");
  train->add_option(
      "--curves", args->curves,
      "Instead of a capture, a stride table (CSV: percent_stride, knee_flexion_deg), e.g. Winter's");
  train->add_option("--toe-off-percent", args->timing.toe_off_percent,
                    "With --curves: toe off (default 61, Winter)");
  train->add_option("--stride-s", args->timing.stride_s, "With --curves: stride duration (default 0.987 s, Winter)");
  train->add_option("--stride-length-m", args->timing.stride_length_m,
                    "With --curves: stride length (default 1.414 m)");
  train->add_option("--leg-length-m", args->timing.leg_length_m,
                    "With --curves: the subject's leg length (default 0.80 m)");
  train->add_option("--from", args->from,
                    "Starting set: default, light, heavy or a folder (default: default)");
  train->add_option("--epochs", args->epochs, "Epochs of hybrid learning per controller (default 50)");
  train->add_option("--step-size", args->step_size, "Initial step size of the term updates (default 0.01)");
  train->add_option("--out", args->out, "Folder for the controller set (FLL files, style.json, report.txt)")
      ->required();
  train->callback([args] { run_train(*args); });
}

}  // namespace fuzzygait::cli
