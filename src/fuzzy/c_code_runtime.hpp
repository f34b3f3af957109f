#pragma once
// The C99 helpers every generated controller starts with (c_code.cpp): membership.hpp's comparisons, shapes,
// hedges and norms, and fast_shapes.hpp's triangle, ramp and trapezoid with reciprocal edge widths, written
// with the same operations in the same order. `static inline`: the ones a controller does not use cost
// nothing.
namespace fuzzygait::fuzzy::detail {

inline constexpr const char* kCRuntime = R"C(
static inline int fg_is_eq(double a, double b) { return (a == b) | (fabs(a - b) < 1e-6) | ((a != a) & (b != b)); }
static inline int fg_is_lt(double a, double b) { return !fg_is_eq(a, b) & (a < b); }
static inline int fg_is_gt(double a, double b) { return !fg_is_eq(a, b) & (a > b); }
static inline int fg_is_le(double a, double b) { return fg_is_eq(a, b) | (a < b); }
static inline int fg_is_ge(double a, double b) { return fg_is_eq(a, b) | (a > b); }
static inline double fg_min(double a, double b) { return isnan(a) ? b : (isnan(b) ? a : (a < b ? a : b)); }
static inline double fg_max(double a, double b) { return isnan(a) ? b : (isnan(b) ? a : (a > b ? a : b)); }
static inline double fg_bound(double x, double minimum, double maximum) {
  if (fg_is_gt(x, maximum)) return maximum;
  if (fg_is_lt(x, minimum)) return minimum;
  return x;
}
static inline int fg_lt(double x, double b) { return b - x >= 1e-6; }
static inline int fg_gt(double x, double b) { return x - b >= 1e-6; }
static inline int fg_le(double x, double b) { return x - b < 1e-6; }
static inline int fg_ge(double x, double b) { return b - x < 1e-6; }
static inline int fg_eq(double x, double b) { return fabs(x - b) < 1e-6; }
/* Function terms' logical operators, as fuzzylite's formulas: 1 or 0. */
static inline double fgx_not(double a) { return fg_is_eq(a, 0.0) ? 1.0 : 0.0; }
static inline double fgx_and(double a, double b) { return (fg_is_eq(a, 1.0) && fg_is_eq(b, 1.0)) ? 1.0 : 0.0; }
static inline double fgx_or(double a, double b) { return (fg_is_eq(a, 1.0) || fg_is_eq(b, 1.0)) ? 1.0 : 0.0; }
static inline double fg_gate(double degree) { return degree >= 1e-6 ? degree : 0.0; }

/* Finite outer vertices, edge widths as reciprocals. */
static inline double fg_triangle_k(double x, double a, double b, double c, double rise, double fall) {
  const double xa = x - a, cx = c - x;
  double v = fg_lt(x, b) ? xa * rise : cx * fall;
  v = fg_eq(x, b) ? 1.0 : v;
  return (cx < xa ? cx : xa) <= -1e-6 ? 0.0 : v;
}
static inline double fg_ramp_up_k(double x, double start, double end, double rise) {
  return fg_le(x, start) ? 0.0 : (fg_ge(x, end) ? 1.0 : (x - start) * rise);
}
static inline double fg_ramp_down_k(double x, double start, double end, double fall) {
  return fg_ge(x, start) ? 0.0 : (fg_le(x, end) ? 1.0 : (start - x) * fall);
}
static inline double fg_trapezoid_k(double x, double a, double b, double c, double d, double rise_k, double fall_k) {
  const double xa = x - a, dx = d - x;
  const double r = xa * rise_k;
  const double rise = r < 1.0 ? r : 1.0;
  double v = dx >= 1e-6 ? dx * fall_k : 0.0;
  v = fg_le(x, c) ? 1.0 : v;
  v = fg_lt(x, b) ? rise : v;
  return (dx < xa ? dx : xa) <= -1e-6 ? 0.0 : v;
}

/* The general shapes. */
static inline double fg_sigmoid(double x, double inflection, double slope) {
  return 1.0 / (1.0 + exp(-slope * (x - inflection)));
}
static inline double fg_s_shape(double x, double start, double end) {
  const double d = end - start;
  if (fg_is_le(x, start)) return 0.0;
  if (fg_is_le(x, 0.5 * (start + end))) return 2.0 * ((x - start) / d) * ((x - start) / d);
  if (fg_is_lt(x, end)) return 1.0 - 2.0 * ((x - end) / d) * ((x - end) / d);
  return 1.0;
}
static inline double fg_z_shape(double x, double start, double end) {
  const double d = end - start;
  if (fg_is_le(x, start)) return 1.0;
  if (fg_is_le(x, 0.5 * (start + end))) return 1.0 - 2.0 * ((x - start) / d) * ((x - start) / d);
  if (fg_is_lt(x, end)) return 2.0 * ((x - end) / d) * ((x - end) / d);
  return 0.0;
}
static inline double fg_triangle(double x, double a, double b, double c) {
  const double rise = a == -INFINITY ? 1.0 : (x - a) / (b - a);
  const double fall = c == INFINITY ? 1.0 : (c - x) / (c - b);
  double v = fg_lt(x, b) ? rise : fall;
  v = fg_eq(x, b) ? 1.0 : v;
  return (fg_lt(x, a) | fg_gt(x, c)) ? 0.0 : v;
}
static inline double fg_trapezoid(double x, double a, double b, double c, double d) {
  const double q = (x - a) / (b - a);
  const double rise = a == -INFINITY ? 1.0 : (q < 1.0 ? q : 1.0);
  const double fall = d == INFINITY ? 1.0 : (d - x) / (d - c);
  double v = d == INFINITY ? 1.0 : 0.0;
  v = fg_lt(x, d) ? fall : v;
  v = fg_le(x, c) ? 1.0 : v;
  v = fg_lt(x, b) ? rise : v;
  return (fg_lt(x, a) | fg_gt(x, d)) ? 0.0 : v;
}
static inline double fg_ramp(double x, double start, double end) {
  const int rising = fg_lt(start, end);
  const double up = fg_ge(x, end) ? 1.0 : (x - start) / (end - start);
  const double down = fg_le(x, end) ? 1.0 : (start - x) / (start - end);
  const double v = rising ? (fg_le(x, start) ? 0.0 : up) : (fg_ge(x, start) ? 0.0 : down);
  return fg_is_eq(start, end) ? 0.0 : v;
}
static inline double fg_concave(double x, double inflection, double end) {
  if (fg_is_le(inflection, end)) {
    if (fg_is_lt(x, end)) return (end - inflection) / (2.0 * end - inflection - x);
  } else if (fg_is_gt(x, end)) {
    return (inflection - end) / (inflection - 2.0 * end + x);
  }
  return 1.0;
}
static inline double fg_bell(double x, double c, double w, double s, double h) {
  return h / (1.0 + pow(fabs((x - c) / w), 2.0 * s));
}
static inline double fg_binary(double x, double start, double direction, double h) {
  if (direction > start && fg_is_ge(x, start)) return h;
  if (direction < start && fg_is_le(x, start)) return h;
  return h * 0.0;
}
static inline double fg_cosine(double x, double c, double w, double h) {
  if (fg_is_lt(x, c - 0.5 * w) || fg_is_gt(x, c + 0.5 * w)) return h * 0.0;
  return h * 0.5 * (1.0 + cos(2.0 / w * 3.141592653589793 * (x - c)));
}
static inline double fg_gaussian(double x, double m, double s, double h) {
  return h * exp(-(x - m) * (x - m) / (2.0 * s * s));
}
static inline double fg_gaussian_product(double x, double m1, double s1, double m2, double s2, double h) {
  const double a = x < m1 ? exp(-(x - m1) * (x - m1) / (2.0 * s1 * s1)) : 1.0;
  const double b = x > m2 ? exp(-(x - m2) * (x - m2) / (2.0 * s2 * s2)) : 1.0;
  return h * a * b;
}
static inline double fg_rectangle(double x, double start, double end, double h) {
  return h * ((fg_is_ge(x, start) && fg_is_le(x, end)) ? 1.0 : 0.0);
}
static inline double fg_spike(double x, double c, double w, double h) { return h * exp(-fabs(10.0 / w * (x - c))); }

/* Hedges. */
static inline double fg_not(double x) { return 1.0 - x; }
static inline double fg_seldom(double x) { return x <= 0.5 ? sqrt(0.5 * x) : 1.0 - sqrt(0.5 * (1.0 - x)); }
static inline double fg_somewhat(double x) { return sqrt(x); }
static inline double fg_very(double x) { return x * x; }
static inline double fg_extremely(double x) { return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x); }

/* T-norms. */
static inline double fg_minimum(double a, double b) { return fg_min(a, b); }
static inline double fg_algebraic_product(double a, double b) { return a * b; }
static inline double fg_bounded_difference(double a, double b) { return fg_max(0.0, a + b - 1.0); }
static inline double fg_drastic_product(double a, double b) { return fg_is_eq(fg_max(a, b), 1.0) ? fg_min(a, b) : 0.0; }
static inline double fg_einstein_product(double a, double b) { return (a * b) / (2.0 - (a + b - a * b)); }
static inline double fg_hamacher_product(double a, double b) { return fg_is_eq(a + b, 0.0) ? 0.0 : (a * b) / (a + b - a * b); }
static inline double fg_nilpotent_minimum(double a, double b) { return fg_is_gt(a + b, 1.0) ? fg_min(a, b) : 0.0; }

/* S-norms. */
static inline double fg_maximum(double a, double b) { return fg_max(a, b); }
static inline double fg_algebraic_sum(double a, double b) { return a + b - a * b; }
static inline double fg_bounded_sum(double a, double b) { return fg_min(1.0, a + b); }
static inline double fg_drastic_sum(double a, double b) { return fg_is_eq(fg_min(a, b), 0.0) ? fg_max(a, b) : 1.0; }
static inline double fg_einstein_sum(double a, double b) { return (a + b) / (1.0 + a * b); }
static inline double fg_hamacher_sum(double a, double b) {
  return fg_is_eq(a * b, 1.0) ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
}
static inline double fg_nilpotent_maximum(double a, double b) { return fg_is_lt(a + b, 1.0) ? fg_max(a, b) : 1.0; }
static inline double fg_normalized_sum(double a, double b) { return (a + b) / fg_max(1.0, a + b); }
static inline double fg_unbounded_sum(double a, double b) { return a + b; }
)C";

}  // namespace fuzzygait::fuzzy::detail
