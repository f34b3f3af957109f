#pragma once
// The datasets and initial networks of Jang's ANFIS benchmarks (../shared/reference/anfis_benchmarks.md),
// generated exactly from their recipes, and MATLAB genfis1's grid partition that starts them.
#include <cstddef>
#include <vector>

#include "fuzzygait/learn/dataset.hpp"
#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {

struct TrainingData {
  Dataset training;
  Dataset checking;  // empty when the benchmark has none
};

// Example 1: z = sinc(x) sinc(y) on the 11 x 11 grid of [-10, 10]^2 (121 pairs), no checking data.
TrainingData sinc_example();
// Example 2: (1 + x^0.5 + y^-1 + z^-1.5)^2; training on {1..6}^3 (216), checking on {1.5..5.5}^3 (125).
TrainingData three_input_example();
// The Mackey-Glass series dx/dt = 0.2 x(t-17) / (1 + x(t-17)^10) - 0.1 x(t), x(0) = 1.2, x(t<0) = 0,
// by 4th-order Runge-Kutta with time step 0.1 (the delayed value held over a step, as MATLAB's mgdata),
// sampled at t = 0, 1, ..., count - 1.
std::vector<double> mackey_glass_series(std::size_t count);
// Example 4: [x(t-18), x(t-12), x(t-6), x(t)] -> x(t+6) for t = 118..1117; the first 500 pairs train,
// the last 500 check.
TrainingData mackey_glass_example();

// MATLAB genfis1: per input, terms_per_input Bell terms with centres evenly spaced from the data's
// minimum to its maximum (the input's range), width (max - min) / (2 (terms - 1)), slope 2; one rule
// per combination of terms (the first input varying slowest), each with its own zero first-order
// Takagi-Sugeno consequent.
NetworkDescription grid_partition(const Dataset& data, std::size_t terms_per_input);

}  // namespace fuzzygait::learn
