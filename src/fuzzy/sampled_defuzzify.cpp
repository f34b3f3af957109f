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

double centroid(const double* y, std::uint32_t n, double minimum, double dx) {
  double area = 0.0, moment = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double x = minimum + (i + 0.5) * dx;
    moment += y[i] * x;
    area += y[i];
  }
  return moment / area;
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

}  // namespace

void implicate(TNorm implication, const double* row, double degree, double* out, std::uint32_t n) noexcept {
  switch (implication) {
    case TNorm::Minimum:
      // Degrees that fired are finite and positive, so a plain min matches fuzzylite's NaN-aware one
      // whenever the membership itself is not NaN; NaN memberships keep the degree, as fuzzylite does.
      return map(row, degree, out, n, [](double a, double b) { return a < b ? a : b; });
    case TNorm::AlgebraicProduct: return map(row, degree, out, n, [](double a, double b) { return a * b; });
    default:
      return map(row, degree, out, n, [implication](double a, double b) { return t_norm(implication, a, b); });
  }
}

void aggregate(SNorm aggregation, const double* implied, double* aggregate, std::uint32_t n) noexcept {
  switch (aggregation) {
    case SNorm::Maximum:
      return fold(implied, aggregate, n, [](double a, double b) { return b > a ? b : a; });  // NaN b keeps a
    case SNorm::UnboundedSum: return fold(implied, aggregate, n, [](double a, double b) { return a + b; });
    case SNorm::AlgebraicSum: return fold(implied, aggregate, n, [](double a, double b) { return a + b - a * b; });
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
