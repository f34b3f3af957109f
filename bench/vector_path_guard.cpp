// vector_path_guard: fails (exit 1) when a path built to evaluate many rows at once is not at least twice as
// fast per row as the one-row path beside it, in this build. A whole-build change (link-time optimization,
// compiler options) can silently undo what per-file options and target clones give those paths; the test
// command runs this in the default build, where benchmarks are not looked at.
//   fuzzy: Controller::evaluate_rows against Controller::evaluate on the Takagi-Sugeno engines among
//          fuzzylite's examples and the walk's controllers (the additive fast path), 4096 rows;
//   learn: training's all-rows evaluation (BatchEvaluation: memberships, strengths, outputs) against
//          Network::evaluate row by row on Jang's three-input example.
// Each side is timed alternately, the fastest of 15 rounds kept: a ratio in one process, so the machine's
// load moves both. No Google Benchmark: a plain program, so it builds wherever the tests do.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "batch.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/engine_network.hpp"
#include "fuzzygait/learn/network.hpp"

namespace {

using namespace fuzzygait;

constexpr double kLeastSpeedup = 2.0;
constexpr int kRounds = 15;
constexpr std::size_t kRows = 4096;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

double seconds(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The fastest of kRounds for each side, timed alternately; returns one-row time / batch time.
double speedup(const std::function<void()>& one_row, const std::function<void()>& batch) {
  double best_one = 1e300, best_batch = 1e300;
  for (int r = 0; r < kRounds; ++r) {
    best_one = std::min(best_one, seconds(one_row));
    best_batch = std::min(best_batch, seconds(batch));
  }
  return best_one / best_batch;
}

volatile double g_sink = 0.0;  // keeps the timed work from being optimized away

bool guard(const std::string& name, double ratio) {
  const bool ok = ratio >= kLeastSpeedup;
  std::printf("%-32s %6.2fx %s\n", name.c_str(), ratio, ok ? "ok" : "FAILED: below 2x");
  return ok;
}

// Returns false when the engine's batch path is not fast enough; true when it is or the engine has none.
bool guard_controller(const std::string& name, const std::string& text, bool& measured) {
  auto engine = fuzzy::read_fll(text, name);
  if (!engine) {
    std::fprintf(stderr, "%s: %s\n", name.c_str(), to_string(engine.errors()).c_str());
    return false;
  }
  auto controller = fuzzy::Controller::build(*engine, fuzzy::BuildOptions{true});
  if (!controller || !controller->uses_batch_path()) return true;
  measured = true;
  std::mt19937_64 random(11);
  std::vector<double> inputs(kRows * controller->input_count());
  for (std::size_t r = 0; r < kRows; ++r)
    for (std::size_t i = 0; i < controller->input_count(); ++i) {
      const auto& v = engine->inputs[i];
      inputs[r * controller->input_count() + i] = std::uniform_real_distribution<double>(v.minimum, v.maximum)(random);
    }
  const std::size_t outs = controller->output_count();
  std::vector<double> outputs(kRows * outs, 0.0);
  auto ws = controller->make_workspace();
  auto batch_ws = controller->make_batch_workspace();
  const std::size_t in = controller->input_count();
  const auto one_row = [&] {
    for (std::size_t r = 0; r < kRows; ++r)
      controller->evaluate(std::span<const double>(&inputs[r * in], in), std::span<double>(&outputs[r * outs], outs), ws);
    g_sink = g_sink + outputs[0];
  };
  const auto batch = [&] {
    controller->evaluate_rows(inputs, outputs, batch_ws);
    g_sink = g_sink + outputs[0];
  };
  return guard("fuzzy/" + name, speedup(one_row, batch));
}

bool guard_learn(const std::string& fll_path) {
  const auto example = learn::three_input_example();
  auto engine = fuzzy::read_fll(read_file(fll_path), fll_path);
  if (!engine) {
    std::fprintf(stderr, "%s\n", to_string(engine.errors()).c_str());
    return false;
  }
  auto description = learn::network_from_engine(*engine, fll_path);
  if (!description) {
    std::fprintf(stderr, "%s\n", to_string(description.errors()).c_str());
    return false;
  }
  auto network = learn::Network::build(*description).value();
  learn::BatchEvaluation rows(network, example.training, false);
  std::vector<double> outputs(example.training.rows());
  auto ws = network.make_workspace();
  // The example's 216 rows are few for a timer: each side evaluates them 20 times.
  const auto one_row = [&] {
    for (int k = 0; k < 20; ++k)
      for (std::size_t r = 0; r < example.training.rows(); ++r) outputs[r] = network.evaluate(example.training.input_row(r), ws);
    g_sink = g_sink + outputs[0];
  };
  const auto batch = [&] {
    for (int k = 0; k < 20; ++k) {
      rows.fuzzify(network);
      rows.evaluate(network, outputs);
    }
    g_sink = g_sink + outputs[0];
  };
  return guard("learn/three-input", speedup(one_row, batch));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: vector_path_guard FUZZYLITE_EXAMPLES SOURCE_DIR\n");
    return 2;
  }
  const std::string examples = argv[1], source = argv[2], controllers = source + "/data/controllers/default";
  bool ok = true, measured = false;
  for (const char* path : {"/takagi-sugeno/approximation.fll", "/takagi-sugeno/octave/heart_disease_risk.fll",
                           "/takagi-sugeno/octave/linear_tip_calculator.fll",
                           "/takagi-sugeno/octave/sugeno_tip_calculator.fll", "/takagi-sugeno/ObstacleAvoidance.fll"}) {
    const std::string text = read_file(examples + path);
    if (text.empty()) continue;  // fuzzylite's examples not installed: the walk's controllers still count
    ok = guard_controller(std::string(path).substr(std::string(path).rfind('/') + 1), text, measured) && ok;
  }
  for (const char* stem : {"hip_swing", "knee_lift", "knee_reach"}) {
    const std::string text = read_file(controllers + "/" + stem + ".fll");
    if (text.empty()) {
      std::fprintf(stderr, "%s/%s.fll: missing\n", controllers.c_str(), stem);
      return 1;
    }
    ok = guard_controller(std::string(stem) + ".fll", text, measured) && ok;
  }
  if (!measured) {
    std::fprintf(stderr, "no engine evaluates in blocks: nothing was guarded\n");
    return 1;
  }
  ok = guard_learn(source + "/data/learn/three-input.fll") && ok;
  return ok ? 0 : 1;
}
