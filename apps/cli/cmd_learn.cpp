// `fuzzygait learn`: trains a Takagi-Sugeno or additive-Mamdani controller on a dataset by hybrid learning (Jang 1993) and
// writes the trained FLL; `fuzzygait learn-example` writes Jang's benchmarks (initial FLL + datasets).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/engine_network.hpp"
#include "fuzzygait/learn/training.hpp"
#include "fuzzygait/motion/text_file.hpp"

namespace fuzzygait::cli {
namespace {

struct LearnArguments {
  std::string fll, train, check, out;
  std::size_t epochs = 100;
  double step_size = 0.01;
  double error_goal = 0.0;
  std::size_t every = 1;
  bool free_terms = false;
};

// A missing file is a usage error (exit 2); motion::read_text_file does the bounded whole-file read.
std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw UsageError(path + ": no such file");
  auto text = motion::read_text_file(path);
  if (!text) throw UsageError(text.errors().front().to_string());
  return std::move(text).value();
}

learn::Dataset load_dataset(const std::string& path, std::size_t inputs) {
  auto data = learn::read_fld(read_text(path), path, inputs);
  if (!data) throw InputError(data.errors());
  return std::move(data).value();
}

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

void print_epoch(const learn::EpochReport& e, std::size_t epochs) {
  std::cerr << "epoch " << e.epoch << "/" << epochs << "  training RMSE " << format(e.training_rmse);
  if (!std::isnan(e.checking_rmse)) std::cerr << "  checking RMSE " << format(e.checking_rmse);
  std::cerr << "  step size " << format(e.step_size) << "\n";
}

void write(const std::filesystem::path& path, const std::string& text) {
  if (const auto problem = io::write_file_atomically(path, text); !problem.empty()) throw UsageError(problem);
}

void run_learn(const LearnArguments& a) {
  if (a.epochs == 0) throw UsageError("--epochs must be at least 1");
  if (!(a.step_size > 0.0)) throw UsageError("--step-size must be positive");
  if (a.every == 0) throw UsageError("--progress-every must be at least 1");
  auto engine = fuzzy::read_controller_text(read_text(a.fll), a.fll);
  if (!engine) throw InputError(engine.errors());
  auto description = learn::network_from_engine(*engine, a.fll);
  if (!description) throw InputError(description.errors());
  auto network = learn::Network::build(*description).value();  // network_from_engine built it once already
  const auto training = load_dataset(a.train, network.input_count());
  std::unique_ptr<learn::Dataset> checking;
  if (!a.check.empty()) checking = std::make_unique<learn::Dataset>(load_dataset(a.check, network.input_count()));

  learn::TrainingOptions options;
  options.epochs = a.epochs;
  options.step_size = a.step_size;
  options.error_goal = a.error_goal;
  options.term_bounds = a.free_terms ? learn::TermBounds::Free : learn::TermBounds::Range;
  const auto progress = [&](const learn::EpochReport& e) {
    if (e.epoch % a.every == 0 || e.epoch == 1 || e.epoch == a.epochs) print_epoch(e, a.epochs);
  };
  auto summary = learn::train(network, training, checking.get(), options, progress);
  if (!summary) throw InputError(summary.errors());

  learn::write_parameters(network, engine.value());
  write(a.out, fuzzy::write_fll(*engine));
  const auto fit = learn::predict(network, training);
  std::cout << "kept epoch " << summary->best_epoch << " of " << summary->epochs.size()
            << (summary->goal_reached ? " (error goal reached)" : "") << ": training RMSE "
            << format(summary->best_training_rmse) << ", APE " << format(learn::average_percentage_error(fit, training.targets))
            << " %";
  if (checking) {
    const auto check = learn::predict(network, *checking);
    std::cout << "; checking RMSE " << format(summary->best_checking_rmse) << ", APE "
              << format(learn::average_percentage_error(check, checking->targets)) << " %";
  }
  std::cout << "\nwrote " << a.out << "\n";
}

// The benchmarks of ../shared/reference/anfis_benchmarks.md as files: NAME.fll (genfis1's grid
// partition, untrained), NAME_training.fld and, where the benchmark has one, NAME_checking.fld.
void run_example(const std::string& name, const std::string& out) {
  learn::TrainingData data;
  std::size_t terms = 2;
  if (name == "sinc") {
    data = learn::sinc_example();
    terms = 4;
  } else if (name == "three-input") {
    data = learn::three_input_example();
  } else if (name == "mackey-glass") {
    data = learn::mackey_glass_example();
  } else {
    throw UsageError("unknown example `" + name + "`: expected sinc, three-input or mackey-glass");
  }
  const auto& names = data.training.names;
  const std::vector<std::string> inputs(names.begin(), names.end() - 1);
  double low = data.training.targets.front(), high = low;
  for (double t : data.training.targets) low = std::min(low, t), high = std::max(high, t);
  const std::filesystem::path dir(out);
  write(dir / (name + ".fll"),
        learn::takagi_sugeno_fll(learn::grid_partition(data.training, terms), name, inputs, names.back(), low, high));
  write(dir / (name + "_training.fld"), learn::write_fld(data.training));
  if (data.checking.rows() > 0) write(dir / (name + "_checking.fld"), learn::write_fld(data.checking));
  std::cout << "wrote " << (dir / name).string() << ".fll and its datasets\n";
}

}  // namespace

void add_learn_commands(CLI::App& app) {
  auto args = std::make_shared<LearnArguments>();
  auto* learn = app.add_subcommand("learn", "Train a Takagi-Sugeno or additive-Mamdani controller on a dataset (hybrid learning, Jang 1993)");
  learn->add_option("--fll", args->fll, "The controller to start from (FLL)")->required();
  learn->add_option("--train", args->train, "Training data (FLD: the inputs, then the output)")->required();
  learn->add_option("--check", args->check, "Checking data (FLD): the epoch with its lowest error is kept");
  learn->add_option("--epochs", args->epochs, "Epochs of training (default 100)");
  learn->add_option("--step-size", args->step_size, "Initial step size k of the input-term updates (default 0.01)");
  learn->add_option("--error-goal", args->error_goal, "Stop once the training RMSE is at most this (default 0)");
  learn->add_flag("--free-terms", args->free_terms,
                  "Let the input terms move past their variable's range, as MATLAB's anfis does (Jang's published "
                  "results need it); by default they stay inside it");
  learn->add_option("--progress-every", args->every, "Print progress every N epochs (default 1)");
  learn->add_option("--out", args->out, "Where to write the trained controller (FLL)")->required();
  learn->callback([args] { run_learn(*args); });

  auto name = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* example = app.add_subcommand("learn-example", "Write one of Jang's ANFIS benchmarks: initial FLL and datasets");
  example->add_option("name", *name, "sinc, three-input or mackey-glass")->required();
  example->add_option("--out", *out, "Folder for NAME.fll, NAME_training.fld, NAME_checking.fld")->required();
  example->callback([name, out] { run_example(*name, *out); });
}

}  // namespace fuzzygait::cli
