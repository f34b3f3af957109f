#pragma once
// Membership functions, hedges and norms, as plain inline functions over parameters (fuzzylite 6 formulas,
// from its documentation). The compiled controller and the learning layer both call these; the
// comparisons use fuzzylite's tolerance so that edges land where fuzzylite puts them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

namespace ops {
inline constexpr double kEpsilon = 1e-6;  // fuzzylite's "machine epsilon" for comparisons
// Bitwise rather than short-circuit operators, so that these compile to flags, not jumps.
inline bool is_eq(double a, double b) {
  return (a == b) | (std::abs(a - b) < kEpsilon) | ((a != a) & (b != b));
}
inline bool is_lt(double a, double b) { return !is_eq(a, b) & (a < b); }
inline bool is_gt(double a, double b) { return !is_eq(a, b) & (a > b); }
inline bool is_le(double a, double b) { return is_eq(a, b) | (a < b); }
inline bool is_ge(double a, double b) { return is_eq(a, b) | (a > b); }
// fuzzylite's min and max ignore a NaN operand.
inline double min(double a, double b) { return std::isnan(a) ? b : (std::isnan(b) ? a : (a < b ? a : b)); }
inline double max(double a, double b) { return std::isnan(a) ? b : (std::isnan(b) ? a : (a > b ? a : b)); }
inline double scale(double x, double from_min, double from_max, double to_min, double to_max) {
  return (to_max - to_min) / (from_max - from_min) * (x - from_min) + to_min;
}
}  // namespace ops

namespace shapes {
inline double sigmoid(double x, double inflection, double slope) {
  return 1.0 / (1.0 + std::exp(-slope * (x - inflection)));
}
inline double s_shape(double x, double start, double end) {
  if (ops::is_le(x, start)) return 0.0;
  const double d = end - start;
  if (ops::is_le(x, 0.5 * (start + end))) return 2.0 * ((x - start) / d) * ((x - start) / d);
  if (ops::is_lt(x, end)) return 1.0 - 2.0 * ((x - end) / d) * ((x - end) / d);
  return 1.0;
}
inline double z_shape(double x, double start, double end) {
  if (ops::is_le(x, start)) return 1.0;
  const double d = end - start;
  if (ops::is_le(x, 0.5 * (start + end))) return 1.0 - 2.0 * ((x - start) / d) * ((x - start) / d);
  if (ops::is_lt(x, end)) return 2.0 * ((x - end) / d) * ((x - end) / d);
  return 0.0;
}
// Triangle, trapezoid and ramp are written as selects over differences rather than branches: the same
// fuzzylite semantics (edges tolerant by kEpsilon, infinite vertices), but no unpredictable jumps. For a
// finite x, is_lt(x, b) is exactly b - x >= kEpsilon, is_le(x, b) is x - b < kEpsilon, and so on.
inline double select(bool condition, double if_true, double if_false) { return condition ? if_true : if_false; }
inline bool lt(double x, double b) { return b - x >= ops::kEpsilon; }
inline bool gt(double x, double b) { return x - b >= ops::kEpsilon; }
inline bool le(double x, double b) { return x - b < ops::kEpsilon; }
inline bool ge(double x, double b) { return b - x < ops::kEpsilon; }
inline bool eq(double x, double b) { return std::abs(x - b) < ops::kEpsilon; }
inline double triangle(double x, double a, double b, double c) {
  const double rise = select(a == -kInf, 1.0, (x - a) / (b - a));
  const double fall = select(c == kInf, 1.0, (c - x) / (c - b));
  double v = select(lt(x, b), rise, fall);
  v = select(eq(x, b), 1.0, v);
  return select(lt(x, a) | gt(x, c), 0.0, v);
}
inline double trapezoid(double x, double a, double b, double c, double d) {
  const double rise = select(a == -kInf, 1.0, std::min(1.0, (x - a) / (b - a)));
  const double fall = select(d == kInf, 1.0, (d - x) / (d - c));
  double v = select(d == kInf, 1.0, 0.0);
  v = select(lt(x, d), fall, v);
  v = select(le(x, c), 1.0, v);
  v = select(lt(x, b), rise, v);
  return select(lt(x, a) | gt(x, d), 0.0, v);
}
inline double ramp(double x, double start, double end) {
  const bool rising = lt(start, end);
  const double up = select(ge(x, end), 1.0, (x - start) / (end - start));
  const double down = select(le(x, end), 1.0, (start - x) / (start - end));
  const double v = rising ? select(le(x, start), 0.0, up) : select(ge(x, start), 0.0, down);
  return select(ops::is_eq(start, end), 0.0, v);
}
inline double concave(double x, double inflection, double end) {
  if (ops::is_le(inflection, end)) {
    if (ops::is_lt(x, end)) return (end - inflection) / (2.0 * end - inflection - x);
  } else if (ops::is_gt(x, end)) {
    return (inflection - end) / (inflection - 2.0 * end + x);
  }
  return 1.0;
}
inline double discrete(double x, std::span<const double> xy) {
  const std::size_t n = xy.size() / 2;
  if (n == 0) return kNaN;
  if (ops::is_le(x, xy[0])) return xy[1];
  if (ops::is_ge(x, xy[2 * (n - 1)])) return xy[2 * n - 1];
  std::size_t lower = 0;  // first pair with x_i >= x (binary search: the pairs are sorted by x)
  std::size_t count = n;
  while (count > 0) {
    const std::size_t step = count / 2;
    if (xy[2 * (lower + step)] < x) {
      lower += step + 1;
      count -= step + 1;
    } else {
      count = step;
    }
  }
  if (ops::is_eq(x, xy[2 * lower])) return xy[2 * lower + 1];
  std::size_t upper = lower;  // first pair with x_i > x
  while (upper < n && !(xy[2 * upper] > x)) ++upper;
  if (upper >= n || lower == 0) return kNaN;
  --lower;
  return ops::scale(x, xy[2 * lower], xy[2 * upper], xy[2 * lower + 1], xy[2 * upper + 1]);
}
}  // namespace shapes

// The membership of x in a term whose value depends on x alone (every type but Linear and Function,
// which read the engine's variables; they return NaN here). `p` holds the shape parameters.
// Inlined into the evaluator's loops on purpose (GCC would otherwise call it for every term).
#if defined(__GNUC__)
#define FUZZYGAIT_HOT_INLINE [[gnu::always_inline]] inline
#else
#define FUZZYGAIT_HOT_INLINE inline
#endif

FUZZYGAIT_HOT_INLINE double shape_membership(TermType type, std::span<const double> p, double height, double x) {
  if (std::isnan(x)) return kNaN;
  switch (type) {
    case TermType::Bell: return height / (1.0 + std::pow(std::abs((x - p[0]) / p[1]), 2.0 * p[2]));
    case TermType::Binary:
      if (p[1] > p[0] && ops::is_ge(x, p[0])) return height;
      if (p[1] < p[0] && ops::is_le(x, p[0])) return height;
      return height * 0.0;
    case TermType::Concave: return height * shapes::concave(x, p[0], p[1]);
    case TermType::Constant: return p[0];
    case TermType::Cosine:
      if (ops::is_lt(x, p[0] - 0.5 * p[1]) || ops::is_gt(x, p[0] + 0.5 * p[1])) return height * 0.0;
      return height * 0.5 * (1.0 + std::cos(2.0 / p[1] * std::numbers::pi * (x - p[0])));
    case TermType::Discrete: return height * shapes::discrete(x, p);
    case TermType::Gaussian: return height * std::exp(-(x - p[0]) * (x - p[0]) / (2.0 * p[1] * p[1]));
    case TermType::GaussianProduct: {
      const double a = x < p[0] ? std::exp(-(x - p[0]) * (x - p[0]) / (2.0 * p[1] * p[1])) : 1.0;
      const double b = x > p[2] ? std::exp(-(x - p[2]) * (x - p[2]) / (2.0 * p[3] * p[3])) : 1.0;
      return height * a * b;
    }
    case TermType::PiShape: return height * shapes::s_shape(x, p[0], p[1]) * shapes::z_shape(x, p[2], p[3]);
    case TermType::Ramp: return height * shapes::ramp(x, p[0], p[1]);
    case TermType::Rectangle: return height * ((ops::is_ge(x, p[0]) && ops::is_le(x, p[1])) ? 1.0 : 0.0);
    case TermType::SShape: return height * shapes::s_shape(x, p[0], p[1]);
    case TermType::Sigmoid: return height * shapes::sigmoid(x, p[0], p[1]);
    case TermType::SigmoidDifference:
      return height * std::abs(shapes::sigmoid(x, p[0], p[1]) - shapes::sigmoid(x, p[3], p[2]));
    case TermType::SigmoidProduct:
      return height * shapes::sigmoid(x, p[0], p[1]) * shapes::sigmoid(x, p[3], p[2]);
    case TermType::Spike: return height * std::exp(-std::abs(10.0 / p[1] * (x - p[0])));
    case TermType::Trapezoid: return height * shapes::trapezoid(x, p[0], p[1], p[2], p[3]);
    case TermType::Triangle: return height * shapes::triangle(x, p[0], p[1], p[2]);
    case TermType::ZShape: return height * shapes::z_shape(x, p[0], p[1]);
    case TermType::Function: case TermType::Linear: return kNaN;
  }
  return kNaN;
}

inline double shape_membership(const Term& term, double x) {
  return shape_membership(term.type, term.parameters, term.height, x);
}

// True when the term is monotonic, so that Tsukamoto's inverse exists.
inline bool is_monotonic(TermType type) {
  return type == TermType::Ramp || type == TermType::Sigmoid || type == TermType::SShape ||
         type == TermType::ZShape || type == TermType::Concave;
}

// Tsukamoto: the z where a monotonic term reaches the degree w. Non-monotonic terms give their
// membership of w, as fuzzylite does. `minimum`/`maximum` are the output range (saturated sigmoids).
double tsukamoto(TermType type, std::span<const double> p, double height, double w, double minimum,
                 double maximum);

FUZZYGAIT_HOT_INLINE double hedge(Hedge h, double x) {
  switch (h) {
    case Hedge::Any: return 1.0;
    case Hedge::Not: return 1.0 - x;
    case Hedge::Seldom: return x <= 0.5 ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
    case Hedge::Somewhat: return std::sqrt(x);
    case Hedge::Very: return x * x;
    case Hedge::Extremely: return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
  }
  return x;
}

FUZZYGAIT_HOT_INLINE double t_norm(TNorm norm, double a, double b) {
  switch (norm) {
    case TNorm::Minimum: return ops::min(a, b);
    case TNorm::AlgebraicProduct: return a * b;
    case TNorm::BoundedDifference: return ops::max(0.0, a + b - 1.0);
    case TNorm::DrasticProduct: return ops::is_eq(ops::max(a, b), 1.0) ? ops::min(a, b) : 0.0;
    case TNorm::EinsteinProduct: return (a * b) / (2.0 - (a + b - a * b));
    case TNorm::HamacherProduct: return ops::is_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b);
    case TNorm::NilpotentMinimum: return ops::is_gt(a + b, 1.0) ? ops::min(a, b) : 0.0;
    case TNorm::None: return kNaN;
  }
  return kNaN;
}

FUZZYGAIT_HOT_INLINE double s_norm(SNorm norm, double a, double b) {
  switch (norm) {
    case SNorm::Maximum: return ops::max(a, b);
    case SNorm::AlgebraicSum: return a + b - a * b;
    case SNorm::BoundedSum: return ops::min(1.0, a + b);
    case SNorm::DrasticSum: return ops::is_eq(ops::min(a, b), 0.0) ? ops::max(a, b) : 1.0;
    case SNorm::EinsteinSum: return (a + b) / (1.0 + a * b);
    case SNorm::HamacherSum: return ops::is_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
    case SNorm::NilpotentMaximum: return ops::is_lt(a + b, 1.0) ? ops::max(a, b) : 1.0;
    case SNorm::NormalizedSum: return (a + b) / ops::max(1.0, a + b);
    case SNorm::UnboundedSum: return a + b;
    case SNorm::None: return kNaN;
  }
  return kNaN;
}

}  // namespace fuzzygait::fuzzy
