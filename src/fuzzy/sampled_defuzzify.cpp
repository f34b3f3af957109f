// Integral defuzzifiers follow fuzzylite 6: samples at min + (i + 0.5) dx; plateaus of the maximum are
// found with its comparison tolerance.
#include "sampled_defuzzify.hpp"

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::sampled {
namespace {

template <typename F>
void map(const double* row, double degree, double* out, std::uint32_t n, F f) {
  for (std::uint32_t i = 0; i < n; ++i) out[i] = f(row[i], degree);
}

template <typename F>
void fold(const double* implied, double* aggregate, std::uint32_t n, F f) {
  for (std::uint32_t i = 0; i < n; ++i) aggregate[i] = f(aggregate[i], implied[i]);
}

// Four partial sums per total hide the latency of the additions (the order differs from fuzzylite's by
// rounding only, ~1e-16 relative).
double centroid(const double* y, std::uint32_t n, double minimum, double dx) {
  double area[4] = {0, 0, 0, 0}, moment[4] = {0, 0, 0, 0};
  std::uint32_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (std::uint32_t k = 0; k < 4; ++k) {
      const double x = minimum + (static_cast<double>(i + k) + 0.5) * dx;
      moment[k] += y[i + k] * x;
      area[k] += y[i + k];
    }
  }
  for (; i < n; ++i) {
    moment[0] += y[i] * (minimum + (static_cast<double>(i) + 0.5) * dx);
    area[0] += y[i];
  }
  return ((moment[0] + moment[1]) + (moment[2] + moment[3])) / ((area[0] + area[1]) + (area[2] + area[3]));
}

double bisector(const double* y, std::uint32_t n, double minimum, double maximum, double dx) {
  std::uint32_t left = 0, right = 0;
  double left_area = 0.0, right_area = 0.0;
  double x_left = minimum, x_right = maximum;
  for (std::uint32_t counter = 0; counter < n; ++counter) {
    if (ops::is_le(left_area, right_area)) {
      x_left = minimum + (left + 0.5) * dx;
      left_area += y[left];
      ++left;
    } else {
      x_right = maximum - (right + 0.5) * dx;
      right_area += y[n - 1 - right];
      ++right;
    }
  }
  return (left_area * x_right + right_area * x_left) / (left_area + right_area);
}

double mean_of_maximum(const double* y, std::uint32_t n, double minimum, double maximum, double dx) {
  double y_max = -1.0, x_smallest = minimum, x_largest = maximum;
  bool same_plateau = false;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double x = minimum + (i + 0.5) * dx;
    if (ops::is_gt(y[i], y_max)) {
      y_max = y[i];
      x_smallest = x;
      x_largest = x;
      same_plateau = true;
    } else if (ops::is_eq(y[i], y_max) && same_plateau) {
      x_largest = x;
    } else if (ops::is_lt(y[i], y_max)) {
      same_plateau = false;
    }
  }
  return (x_largest + x_smallest) / 2.0;
}

double smallest_of_maximum(const double* y, std::uint32_t n, double minimum, double dx) {
  double y_max = -1.0, x_smallest = minimum;
  for (std::uint32_t i = 0; i < n; ++i)
    if (ops::is_gt(y[i], y_max)) {
      y_max = y[i];
      x_smallest = minimum + (i + 0.5) * dx;
    }
  return x_smallest;
}

double largest_of_maximum(const double* y, std::uint32_t n, double minimum, double maximum, double dx) {
  double y_max = -1.0, x_largest = maximum;
  for (std::uint32_t i = 0; i < n; ++i)
    if (ops::is_ge(y[i], y_max)) {
      y_max = y[i];
      x_largest = minimum + (i + 0.5) * dx;
    }
  return x_largest;
}

template <typename T, typename S>
void fused(const double* row, double degree, double* aggregate, std::uint32_t begin, std::uint32_t end, T t, S s) {
  for (std::uint32_t i = begin; i < end; ++i) aggregate[i] = s(aggregate[i], t(row[i], degree));
}

// fuzzylite's min and max ignore a NaN operand. The degree b may be NaN (a consequent hedge of a degree
// above 1) and the membership a is a number (implicate_aggregate's contract), so `b < a ? b : a` matches;
// the aggregate a is never NaN, so `b > a ? b : a` matches too.
constexpr auto kMin = [](double a, double b) { return b < a ? b : a; };
constexpr auto kProduct = [](double a, double b) { return a * b; };
constexpr auto kMax = [](double a, double b) { return b > a ? b : a; };
constexpr auto kSum = [](double a, double b) { return a + b; };
constexpr auto kAlgebraicSum = [](double a, double b) { return a + b - a * b; };

}  // namespace

void implicate_aggregate(TNorm implication, SNorm aggregation, const double* row, double degree, double* aggregate,
                         double* scratch, std::uint32_t begin, std::uint32_t end, bool numbers) noexcept {
  if (numbers && implication == TNorm::Minimum) {
    if (aggregation == SNorm::Maximum) return fused(row, degree, aggregate, begin, end, kMin, kMax);
    if (aggregation == SNorm::UnboundedSum) return fused(row, degree, aggregate, begin, end, kMin, kSum);
    if (aggregation == SNorm::AlgebraicSum) return fused(row, degree, aggregate, begin, end, kMin, kAlgebraicSum);
  } else if (numbers && implication == TNorm::AlgebraicProduct) {
    if (aggregation == SNorm::Maximum) return fused(row, degree, aggregate, begin, end, kProduct, kMax);
    if (aggregation == SNorm::UnboundedSum) return fused(row, degree, aggregate, begin, end, kProduct, kSum);
    if (aggregation == SNorm::AlgebraicSum) return fused(row, degree, aggregate, begin, end, kProduct, kAlgebraicSum);
  }
  implicate(implication, row + begin, degree, scratch + begin, end - begin);
  sampled::aggregate(aggregation, scratch + begin, aggregate + begin, end - begin);
}

double centroid(const double* y, const double* x, std::uint32_t begin, std::uint32_t end) noexcept {
  double area[4] = {0, 0, 0, 0}, moment[4] = {0, 0, 0, 0};
  std::uint32_t i = begin;
  for (; i + 4 <= end; i += 4)
    for (std::uint32_t k = 0; k < 4; ++k) {
      moment[k] += y[i + k] * x[i + k];
      area[k] += y[i + k];
    }
  for (; i < end; ++i) {
    moment[0] += y[i] * x[i];
    area[0] += y[i];
  }
  return ((moment[0] + moment[1]) + (moment[2] + moment[3])) / ((area[0] + area[1]) + (area[2] + area[3]));
}

void implicate(TNorm implication, const double* row, double degree, double* out, std::uint32_t n) noexcept {
  switch (implication) {
    case TNorm::Minimum: return map(row, degree, out, n, [](double a, double b) { return ops::min(a, b); });
    case TNorm::AlgebraicProduct: return map(row, degree, out, n, kProduct);
    default:
      return map(row, degree, out, n, [implication](double a, double b) { return t_norm(implication, a, b); });
  }
}

void aggregate(SNorm aggregation, const double* implied, double* aggregate, std::uint32_t n) noexcept {
  switch (aggregation) {
    case SNorm::Maximum: return fold(implied, aggregate, n, kMax);
    case SNorm::UnboundedSum: return fold(implied, aggregate, n, kSum);
    case SNorm::AlgebraicSum: return fold(implied, aggregate, n, kAlgebraicSum);
    case SNorm::EinsteinSum:
      return fold(implied, aggregate, n, [](double a, double b) { return (a + b) / (1.0 + a * b); });
    default:
      return fold(implied, aggregate, n, [aggregation](double a, double b) { return s_norm(aggregation, a, b); });
  }
}

double defuzzify(DefuzzifierType type, const double* samples, std::uint32_t n, double minimum,
                 double maximum) noexcept {
  const double dx = (maximum - minimum) / n;
  switch (type) {
    case DefuzzifierType::Centroid: return centroid(samples, n, minimum, dx);
    case DefuzzifierType::Bisector: return bisector(samples, n, minimum, maximum, dx);
    case DefuzzifierType::MeanOfMaximum: return mean_of_maximum(samples, n, minimum, maximum, dx);
    case DefuzzifierType::SmallestOfMaximum: return smallest_of_maximum(samples, n, minimum, dx);
    case DefuzzifierType::LargestOfMaximum: return largest_of_maximum(samples, n, minimum, maximum, dx);
    default: return kNaN;
  }
}

}  // namespace fuzzygait::fuzzy::sampled
