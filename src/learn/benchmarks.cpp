// Jang's benchmark data, from the recipes in ../shared/reference/anfis_benchmarks.md.
#include "fuzzygait/learn/benchmarks.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fuzzygait::learn {
namespace {

double sinc(double u) { return u == 0.0 ? 1.0 : std::sin(u) / u; }

double three_input_function(double x, double y, double z) {
  const double v = 1.0 + std::sqrt(x) + 1.0 / y + std::pow(z, -1.5);
  return v * v;
}

Dataset three_input_grid(double first, std::size_t count) {
  Dataset data;
  data.names = {"x", "y", "z", "output"};
  data.input_count = 3;
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < count; ++j)
      for (std::size_t k = 0; k < count; ++k) {
        const std::array<double, 3> x{first + static_cast<double>(i), first + static_cast<double>(j),
                                      first + static_cast<double>(k)};
        data.add_row(x, three_input_function(x[0], x[1], x[2]));
      }
  return data;
}

double mackey_glass_rate(double x, double x_delayed) {
  return 0.2 * x_delayed / (1.0 + std::pow(x_delayed, 10.0)) - 0.1 * x;
}

}  // namespace

TrainingData sinc_example() {
  TrainingData result;
  auto& data = result.training;
  data.names = {"x", "y", "z"};
  data.input_count = 2;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const std::array<double, 2> x{-10.0 + 2.0 * i, -10.0 + 2.0 * j};
      data.add_row(x, sinc(x[0]) * sinc(x[1]));
    }
  return result;
}

TrainingData three_input_example() { return {three_input_grid(1.0, 6), three_input_grid(1.5, 5)}; }

std::vector<double> mackey_glass_series(std::size_t count) {
  constexpr double kStep = 0.1;
  constexpr std::size_t kDelaySteps = 170;  // tau = 17 at dt = 0.1
  constexpr std::size_t kStepsPerSample = 10;
  std::vector<double> history(kDelaySteps, 0.0);  // x(t) = 0 for t < 0, a ring buffer of x(t - tau)
  std::vector<double> series;
  series.reserve(count);
  double x = 1.2;
  std::size_t head = 0;
  for (std::size_t step = 0; series.size() < count; ++step) {
    if (step % kStepsPerSample == 0) series.push_back(x);
    const double delayed = history[head];
    const double k1 = kStep * mackey_glass_rate(x, delayed);
    const double k2 = kStep * mackey_glass_rate(x + 0.5 * k1, delayed);
    const double k3 = kStep * mackey_glass_rate(x + 0.5 * k2, delayed);
    const double k4 = kStep * mackey_glass_rate(x + k3, delayed);
    x += (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    history[head] = x;
    head = (head + 1) % kDelaySteps;
  }
  return series;
}

TrainingData mackey_glass_example() {
  const auto x = mackey_glass_series(1124);
  TrainingData result;
  for (Dataset* data : {&result.training, &result.checking}) {
    data->names = {"x_t_minus_18", "x_t_minus_12", "x_t_minus_6", "x_t", "x_t_plus_6"};
    data->input_count = 4;
  }
  for (std::size_t t = 118; t <= 1117; ++t) {
    const std::array<double, 4> inputs{x[t - 18], x[t - 12], x[t - 6], x[t]};
    (t < 618 ? result.training : result.checking).add_row(inputs, x[t + 6]);
  }
  return result;
}

NetworkDescription grid_partition(const Dataset& data, std::size_t terms_per_input) {
  NetworkDescription d;
  const std::size_t n = data.input_count;
  for (std::size_t j = 0; j < n; ++j) {
    double low = data.inputs[j];
    double high = low;
    for (std::size_t r = 0; r < data.rows(); ++r) {
      low = std::min(low, data.inputs[r * n + j]);
      high = std::max(high, data.inputs[r * n + j]);
    }
    InputDescription input{low, high, {}};
    const double spacing = terms_per_input > 1 ? (high - low) / static_cast<double>(terms_per_input - 1) : 0.0;
    const double width = terms_per_input > 1 ? spacing / 2.0 : (high - low) / 2.0;
    for (std::size_t t = 0; t < terms_per_input; ++t) {
      const double centre = terms_per_input > 1 ? low + spacing * static_cast<double>(t) : 0.5 * (low + high);
      input.terms.push_back({TermType::Bell, {centre, width, 2.0}, 1.0});
    }
    d.inputs.push_back(std::move(input));
  }
  std::size_t rules = 1;
  for (std::size_t j = 0; j < n; ++j) rules *= terms_per_input;
  for (std::size_t i = 0; i < rules; ++i) {
    RuleDescription rule{std::vector<int>(n), i, 1.0};
    std::size_t code = i;
    for (std::size_t j = n; j-- > 0;) {
      rule.antecedent[j] = static_cast<int>(code % terms_per_input);
      code /= terms_per_input;
    }
    d.rules.push_back(std::move(rule));
    d.consequents.push_back({ConsequentKind::Linear, std::vector<double>(n + 1, 0.0), 1.0});
  }
  return d;
}

}  // namespace fuzzygait::learn
