// The hand-written engines (bench_fuzzy_handwritten.hpp). fuzzylite 6's semantics for these files: a rule
// fires when its degree is at least 1e-6 (fl::Op::isGt(degree, 0)); the weighted average of the fired rules'
// consequents; NaN (the default) or the previous value (lock-previous) when none fires.
#include "bench_fuzzy_handwritten.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fuzzygait::bench::handwritten {
namespace {

constexpr double kFires = 1e-6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline double trapezoid(double x, double a, double b, double c, double d) {
  if (x < a || x > d) return 0.0;
  if (x < b) return std::min(1.0, (x - a) / (b - a));
  if (x <= c) return 1.0;
  return x < d ? (d - x) / (d - c) : 0.0;
}

inline double triangle(double x, double a, double b, double c) {
  if (x <= a || x >= c) return 0.0;
  return x < b ? (x - a) / (b - a) : (c - x) / (c - b);
}

inline double ramp(double x, double start, double end) {  // rising when end > start
  if (start < end) return x <= start ? 0.0 : x >= end ? 1.0 : (x - start) / (end - start);
  return x >= start ? 0.0 : x <= end ? 1.0 : (start - x) / (start - end);
}

struct Average {
  double weighted = 0.0, weights = 0.0;
  void add(double w, double z) {
    if (w < kFires) return;
    weighted += w * z;
    weights += w;
  }
  double value(double otherwise) const { return weights > 0.0 ? weighted / weights : otherwise; }
};

// takagi-sugeno/octave/linear_tip_calculator.fll: two inputs, two trapezoids each, four rules with Minimum,
// Linear consequents 0 0 z.
void linear_tip_calculator(std::span<const double> in, std::span<double> out) noexcept {
  const double food = in[0], service = in[1];
  const double food_bad = trapezoid(food, 0, 1, 3, 7), food_good = trapezoid(food, 3, 7, 10, 11);
  const double service_bad = trapezoid(service, 0, 1, 3, 7), service_good = trapezoid(service, 3, 7, 10, 11);
  const auto linear = [&](double z) { return 0.0 * food + 0.0 * service + z; };
  Average tip;
  tip.add(std::min(food_bad, service_bad), linear(10));
  tip.add(std::min(food_bad, service_good), linear(15));
  tip.add(std::min(food_good, service_bad), linear(15));
  tip.add(std::min(food_good, service_good), linear(20));
  out[0] = tip.value(kNaN);
}

// takagi-sugeno/ObstacleAvoidance.fll: one input, two ramps, two rules, constant consequents.
void obstacle_avoidance(std::span<const double> in, std::span<double> out) noexcept {
  Average steer;
  steer.add(ramp(in[0], 1, 0), 0.666);
  steer.add(ramp(in[0], 0, 1), 0.333);
  out[0] = steer.value(kNaN);
}

// takagi-sugeno/approximation.fll: nine triangles, constant consequents (outputFx, lock-previous), and the
// function it approximates, sin(x)/x (trueFx, lock-previous), with their difference (diffFx).
void approximation(std::span<const double> in, std::span<double> out) noexcept {
  static constexpr double kZ[9] = {0.84, 0.45, 0.04, -0.18, -0.19, -0.04, 0.09, 0.12, 0.04};
  const double x = in[0];
  Average fx;
  for (int i = 0; i < 9; ++i) fx.add(triangle(x, i, i + 1, i + 2), kZ[i]);
  out[0] = fx.value(std::isfinite(out[0]) ? out[0] : kNaN);
  out[1] = std::sin(x) / x;  // `any` always fires with degree 1
  out[2] = std::fabs(out[0] - out[1]);
}

}  // namespace

Function for_stem(const char* stem) {
  if (std::strcmp(stem, "linear_tip_calculator") == 0) return linear_tip_calculator;
  if (std::strcmp(stem, "ObstacleAvoidance") == 0) return obstacle_avoidance;
  if (std::strcmp(stem, "approximation") == 0) return approximation;
  return nullptr;
}

}  // namespace fuzzygait::bench::handwritten
