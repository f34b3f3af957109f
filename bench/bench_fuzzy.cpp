// bench_fuzzy: nanoseconds per evaluation, fuzzylite 6 against fuzzygait, on the same FLL text (integral
// defuzzifiers set to resolution 100 in both), the same pseudo-random inputs over the input ranges.
//   fuzzylite/<stem>        fl::Engine::process on the file
//   fuzzygait/<stem>        Controller::evaluate, same semantics (sampled where fuzzylite samples)
//   fuzzygait_exact/<stem>  Controller built with exact = true, registered only where every output has
//                           a closed form (Takagi-Sugeno, the additive Mamdani form, the exact min/max
//                           centroid over piecewise linear terms)
//   fuzzygait_batch/<stem>  the same exact controller through Controller::evaluate_rows, registered where it
//                           evaluates in blocks (uses_batch_path: the flat Takagi-Sugeno engines and the
//                           additive fast path's, the walk's controllers among them). ONE ITERATION EVALUATES
//                           ALL kInputSets (1024) ROWS, in the order fuzzylite/<stem> sees them, so its Time
//                           and CPU columns are per 1024 rows. Read the per-row figure, comparable with the
//                           other rows' CPU column, in the counter `per_row` (CPU time per row:
//                           "per_row=12.3ns" is 12.3 ns per evaluation), or as 1 / items_per_second.
//                           Each row keeps its own previous outputs (the values it got one iteration
//                           before), as one character each in a crowd would.
//   handwritten/<stem>      C++ written by hand for that one file (bench_fuzzy_handwritten.hpp): the cost of
//                           the file's own arithmetic with no engine, registered for three Takagi-Sugeno
//                           files once it agrees with fuzzygait_exact on every row
//   compiled_c/<stem>       the C99 `fuzzygait fuzzy compile` writes for the file, generated and built by the
//                           build (bench_fuzzy_compiled.hpp): for the files handwritten/<stem> covers and the
//                           walk's controllers, once it agrees with Controller::evaluate on every row
#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_fuzzy_compiled.hpp"
#include "bench_fuzzy_handwritten.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace {

using namespace fuzzygait::fuzzy;

// A walk-style controller of our own in the additive form (product implication, unbounded sum, centroid):
// how fast the swinging hip flexes as a function of how far it still has to go (alpha, normalized).
constexpr const char* kAdditiveSwing = R"(Engine: additive_swing
InputVariable: alpha
  range: -1 1
  term: start Trapezoid -1.5 -1 -0.6 -0.2
  term: center Triangle -0.6 0 0.6
  term: end Triangle 0.2 0.8 1.4
InputVariable: delta
  range: -1 1
  term: behind Ramp 0 -1
  term: aligned Gaussian 0 0.3
  term: ahead Ramp 0 1
OutputVariable: velocity
  range: -50 400
  aggregation: UnboundedSum
  defuzzifier: Centroid 100
  term: stay Triangle -50 0 50
  term: slow Trapezoid 20 60 100 160
  term: fast Gaussian 260 50
  term: burst Rectangle 300 400
RuleBlock: timing
  conjunction: AlgebraicProduct
  disjunction: AlgebraicSum
  implication: AlgebraicProduct
  rule: if alpha is start then velocity is slow
  rule: if alpha is center and delta is not ahead then velocity is fast
  rule: if alpha is end then velocity is stay
  rule: if alpha is center and delta is behind then velocity is burst with 0.5
  rule: if alpha is very end or delta is ahead then velocity is stay with 0.7
)";

struct Subject {
  std::string stem;
  std::string fll;  // the exact text both libraries read
  Engine engine;
  std::vector<std::vector<double>> inputs;
};

constexpr int kResolution = 100;
constexpr std::size_t kInputSets = 1024;

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

std::unique_ptr<Subject> make_subject(std::string stem, const std::string& original, int resolution) {
  auto engine = read_fll(original, stem);
  if (!engine) {
    std::fprintf(stderr, "%s: %s", stem.c_str(), to_string(engine.errors()).c_str());
    return nullptr;
  }
  auto subject = std::make_unique<Subject>();
  subject->stem = std::move(stem);
  for (auto& output : engine->outputs)
    if (output.defuzzifier.is_integral()) output.defuzzifier.resolution = resolution;
  subject->engine = *engine;
  subject->fll = write_fll(subject->engine);
  std::mt19937 random(2012);
  for (std::size_t i = 0; i < kInputSets; ++i) {
    std::vector<double> row;
    for (const auto& input : subject->engine.inputs) {
      const double lo = std::isfinite(input.minimum) ? input.minimum : -1.0;
      const double hi = std::isfinite(input.maximum) ? input.maximum : 1.0;
      row.push_back(std::uniform_real_distribution<double>(lo, hi)(random));
    }
    subject->inputs.push_back(std::move(row));
  }
  return subject;
}

void run_fuzzylite(benchmark::State& state, const Subject* subject) {
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(subject->fll));
  std::vector<fl::InputVariable*> inputs;
  for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) inputs.push_back(engine->getInputVariable(i));
  std::size_t next = 0;
  double sink = 0.0;
  for (auto _ : state) {
    const auto& row = subject->inputs[next++ % kInputSets];
    for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i]->setValue(row[i]);
    engine->process();
    sink += engine->getOutputVariable(0)->getValue();
  }
  benchmark::DoNotOptimize(sink);
}

void run_fuzzygait(benchmark::State& state, const Subject* subject, bool exact) {
  auto controller = Controller::build(subject->engine, BuildOptions{exact});
  if (!controller) {
    state.SkipWithError(to_string(controller.errors()).c_str());
    return;
  }
  auto ws = controller->make_workspace();
  std::vector<double> outputs(controller->output_count(), kNaN);
  std::size_t next = 0;
  double sink = 0.0;
  for (auto _ : state) {
    controller->evaluate(subject->inputs[next++ % kInputSets], outputs, ws);
    sink += outputs[0];
  }
  benchmark::DoNotOptimize(sink);
}

void run_fuzzygait_batch(benchmark::State& state, const Subject* subject) {
  auto controller = Controller::build(subject->engine, BuildOptions{true});
  if (!controller) {
    state.SkipWithError(to_string(controller.errors()).c_str());
    return;
  }
  std::vector<double> inputs;  // kInputSets rows, row major
  for (const auto& row : subject->inputs) inputs.insert(inputs.end(), row.begin(), row.end());
  std::vector<double> outputs(kInputSets * controller->output_count(), kNaN);
  auto ws = controller->make_batch_workspace();
  for (auto _ : state) {
    controller->evaluate_rows(inputs, outputs, ws);
    benchmark::DoNotOptimize(outputs.data());
    benchmark::ClobberMemory();
  }
  const auto rows = static_cast<double>(kInputSets);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kInputSets));
  state.counters["per_row"] = benchmark::Counter(rows, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One evaluation of a function of no engine: f(inputs, outputs) for a row (handwritten/, compiled_c/).
template <class F>
void run_function(benchmark::State& state, const Subject* subject, F f) {
  std::vector<double> outputs(subject->engine.outputs.size(), kNaN);
  std::size_t next = 0;
  double sink = 0.0;
  for (auto _ : state) {
    f(subject->inputs[next++ % kInputSets], outputs);
    sink += outputs[0];
  }
  benchmark::DoNotOptimize(sink);
}

// f gives the controller's outputs on every row, in the benchmark's order (each with the previous row's
// outputs, as both see them while timed), to 1e-9 relative.
template <class F>
bool agrees(const std::string& name, const Subject& subject, const Controller& controller, F f) {
  auto ws = controller.make_workspace();
  std::vector<double> expected(controller.output_count(), kNaN), got(controller.output_count(), kNaN);
  for (const auto& row : subject.inputs) {
    controller.evaluate(row, expected, ws);
    f(row, got);
    for (std::size_t o = 0; o < got.size(); ++o) {
      const bool both_nan = std::isnan(expected[o]) && std::isnan(got[o]);
      if (!both_nan && !(std::abs(expected[o] - got[o]) <= 1e-9 * std::max(1.0, std::abs(expected[o])))) {
        std::fprintf(stderr, "%s: output %zu is %.17g, the controller gives %.17g\n", name.c_str(), o, got[o],
                     expected[o]);
        return false;
      }
    }
  }
  return true;
}

std::vector<std::unique_ptr<Subject>>& subjects() {
  static std::vector<std::unique_ptr<Subject>> all;
  return all;
}

void register_subject(std::unique_ptr<Subject> subject, const std::string& suffix = "") {
  if (!subject) return;
  const Subject* s = subject.get();
  const std::string name = s->stem + suffix;
  benchmark::RegisterBenchmark(("fuzzylite/" + name).c_str(), run_fuzzylite, s);
  benchmark::RegisterBenchmark(("fuzzygait/" + name).c_str(), run_fuzzygait, s, false);
  auto exact = Controller::build(s->engine, BuildOptions{true});
  if (exact && exact->exact()) benchmark::RegisterBenchmark(("fuzzygait_exact/" + name).c_str(), run_fuzzygait, s, true);
  if (exact && exact->uses_batch_path())
    benchmark::RegisterBenchmark(("fuzzygait_batch/" + name).c_str(), run_fuzzygait_batch, s);
  const auto handwritten = fuzzygait::bench::handwritten::for_stem(s->stem.c_str());
  if (handwritten && suffix.empty() && exact && exact->exact() && agrees("handwritten/" + name, *s, *exact, handwritten))
    benchmark::RegisterBenchmark(("handwritten/" + name).c_str(), run_function<decltype(handwritten)>, s, handwritten);
  subjects().push_back(std::move(subject));
}

// compiled_c/<stem> on the rows of the subject of that stem, checked against Controller::evaluate (default
// options, as `fuzzy compile` compiles) on the file it was compiled from.
void register_compiled(const fuzzygait::bench::compiled::CompiledC& c) {
  const std::string name = std::string("compiled_c/") + c.stem;
  const Subject* subject = nullptr;
  for (const auto& s : subjects())
    if (s->stem == c.stem && !subject) subject = s.get();
  auto engine = read_fll(read_file(c.path), c.path);
  auto controller = engine ? Controller::build(*engine) : fuzzygait::Result<Controller>(engine.errors());
  if (!subject || !controller) {
    std::fprintf(stderr, "%s: no subject or no controller for %s\n", name.c_str(), c.path);
    return;
  }
  const auto f = [evaluate = c.evaluate](std::span<const double> in, std::span<double> out) {
    evaluate(in.data(), out.data());
  };
  if (agrees(name, *subject, *controller, f))
    benchmark::RegisterBenchmark(name.c_str(), run_function<decltype(f)>, subject, f);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = FUZZYLITE_EXAMPLES;
  const std::vector<std::pair<std::string, std::string>> shipped{
      {"SimpleDimmer", "/mamdani/SimpleDimmer.fll"},
      {"approximation", "/takagi-sugeno/approximation.fll"},
      {"investment_portfolio", "/mamdani/octave/investment_portfolio.fll"},
      {"heart_disease_risk", "/takagi-sugeno/octave/heart_disease_risk.fll"},  // Takagi-Sugeno, constants
      {"tipper", "/hybrid/tipper.fll"},                                        // Mamdani + Takagi-Sugeno
      {"AllTerms", "/mamdani/AllTerms.fll"},
      {"Laundry", "/mamdani/Laundry.fll"},
      {"tsukamoto", "/tsukamoto/tsukamoto.fll"},
      // More Takagi-Sugeno engines: Linear consequents, consequent hedges, several outputs.
      {"linear_tip_calculator", "/takagi-sugeno/octave/linear_tip_calculator.fll"},
      {"sugeno_tip_calculator", "/takagi-sugeno/octave/sugeno_tip_calculator.fll"},
      {"cubic_approximator", "/takagi-sugeno/octave/cubic_approximator.fll"},
      {"ObstacleAvoidance", "/takagi-sugeno/ObstacleAvoidance.fll"},
  };
  for (const auto& [stem, path] : shipped) register_subject(make_subject(stem, read_file(examples + path), kResolution));
  register_subject(make_subject("SimpleDimmer", read_file(examples + "/mamdani/SimpleDimmer.fll"), 200), "@200");
  register_subject(make_subject("additive_swing", kAdditiveSwing, kResolution));
  // The walk's own controllers, when present (data/controllers/default, written by the gait layer).
  for (const char* stem : {"hip_swing", "knee_lift"}) {
    const std::string text = read_file(std::string(FUZZYGAIT_CONTROLLERS) + "/" + stem + ".fll");
    if (!text.empty()) register_subject(make_subject(stem, text, kResolution));
  }
  for (const auto& compiled : fuzzygait::bench::compiled::all()) register_compiled(compiled);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
