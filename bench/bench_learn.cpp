// Hybrid learning on Jang's benchmarks. learn/mackey_glass_500 is the figure of the issue: 1000 pairs
// (500 train, 500 check), 16 rules, 104 parameters, 500 epochs, each iteration from the untrained
// genfis1 grid partition. Counters give the RMSEs of the kept epoch, to set beside bench/anfis_numpy.py.
#include <benchmark/benchmark.h>

#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/training.hpp"

namespace {

using namespace fuzzygait::learn;

void train_benchmark(benchmark::State& state, const TrainingData& data, std::size_t terms, std::size_t epochs,
                     double step_size) {
  const auto initial = Network::build(grid_partition(data.training, terms)).value();
  TrainingOptions options;
  options.epochs = epochs;
  options.step_size = step_size;
  const Dataset* checking = data.checking.rows() ? &data.checking : nullptr;
  TrainingSummary summary;
  for (auto _ : state) {
    Network network = initial;
    summary = train(network, data.training, checking, options).value();
    benchmark::DoNotOptimize(network.parameters().data());
  }
  state.counters["training_rmse"] = summary.best_training_rmse;
  if (checking) state.counters["checking_rmse"] = summary.best_checking_rmse;
  state.counters["best_epoch"] = static_cast<double>(summary.best_epoch);
}

void BM_MackeyGlass500(benchmark::State& state) {
  static const auto data = mackey_glass_example();
  train_benchmark(state, data, 2, 500, 0.01);
}
BENCHMARK(BM_MackeyGlass500)->Name("learn/mackey_glass_500")->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ThreeInput200(benchmark::State& state) {
  static const auto data = three_input_example();
  train_benchmark(state, data, 2, 200, 1.0);
}
BENCHMARK(BM_ThreeInput200)->Name("learn/three_input_200")->Unit(benchmark::kMillisecond);

void BM_Sinc250(benchmark::State& state) {
  static const auto data = sinc_example();
  train_benchmark(state, data, 4, 250, 0.1);
}
BENCHMARK(BM_Sinc250)->Name("learn/sinc_250")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
