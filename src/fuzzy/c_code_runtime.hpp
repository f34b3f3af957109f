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
/* min and max where neither operand is NaN. */
static inline double fg_min_n(double a, double b) { return a < b ? a : b; }
static inline double fg_max_n(double a, double b) { return a > b ? a : b; }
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

// For engines on the general path: Discrete terms (membership.hpp), Tsukamoto's inverses (tsukamoto.cpp,
// fuzzylite 6's arithmetic) and the integral defuzzifiers over samples (sampled_defuzzify.cpp), with the same
// operations in the same order, the centroid's four partial sums included.
inline constexpr const char* kCGeneralRuntime = R"C(
/* The exact centroid of a min/max output (minmax_centroid.cpp): implied terms in firing order. type: 0 Triangle,
 * 1 Trapezoid, 2 Rectangle, 3 Ramp; implication: 0 Minimum, 1 AlgebraicProduct. */
typedef struct {
  int type;
  const double* p;
  double height, degree;
  int implication;
} fg_implied;
static inline int fg_pl_count(int type) { return type == 0 ? 3 : (type == 1 ? 4 : 2); }
static inline double fg_pl_implied(const fg_implied* t, double x) {
  double mu;
  if (isnan(x)) {
    mu = NAN;
  } else if (t->type == 0) {
    mu = t->height * fg_triangle(x, t->p[0], t->p[1], t->p[2]);
  } else if (t->type == 1) {
    mu = t->height * fg_trapezoid(x, t->p[0], t->p[1], t->p[2], t->p[3]);
  } else if (t->type == 2) {
    mu = fg_rectangle(x, t->p[0], t->p[1], t->height);
  } else {
    mu = t->height * fg_ramp(x, t->p[0], t->p[1]);
  }
  return t->implication == 0 ? fg_min(mu, t->degree) : mu * t->degree;
}
static inline void fg_sort(double* v, int n) { /* ascending; the same order as std::sort for numbers */
  int i, j;
  for (i = 1; i < n; ++i) {
    const double x = v[i];
    for (j = i; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
    v[j] = x;
  }
}
static inline void fg_pl_breaks(const fg_implied* t, double* breaks, int* n) {
  const double* p = t->p;
  const int count = fg_pl_count(t->type);
  double share;
  int k;
  for (k = 0; k < count; ++k) breaks[(*n)++] = p[k];
  if (t->implication != 0 || !(t->height > 0.0)) return;
  share = t->degree / t->height;
  if (!(share > 0.0 && share < 1.0)) return;
  if (t->type == 0) {
    breaks[(*n)++] = p[0] + share * (p[1] - p[0]);
    breaks[(*n)++] = p[2] + share * (p[1] - p[2]);
  } else if (t->type == 1) {
    breaks[(*n)++] = p[0] + share * (p[1] - p[0]);
    breaks[(*n)++] = p[3] + share * (p[2] - p[3]);
  } else if (t->type == 3) {
    breaks[(*n)++] = p[0] + share * (p[1] - p[0]);
  }
}
static inline int fg_pl_may_be_positive(const fg_implied* t, double p, double q) {
  const int count = fg_pl_count(t->type);
  double lo = t->p[0], hi = t->p[0];
  int k;
  if (t->type == 3) {
    if (fg_is_eq(t->p[0], t->p[1])) return 0;
    lo = fg_lt(t->p[0], t->p[1]) ? t->p[0] : -INFINITY;
    hi = fg_lt(t->p[0], t->p[1]) ? INFINITY : t->p[0];
  } else {
    for (k = 1; k < count; ++k) {
      lo = t->p[k] < lo ? t->p[k] : lo;
      hi = hi < t->p[k] ? t->p[k] : hi;
    }
  }
  return q > lo && p < hi;
}
static inline void fg_pl_piece(const fg_implied* terms, int count, double p, double q, double* area, double* moment,
                               double* value, double* slope, double* cuts) {
  const double m = 0.5 * (p + q), h = 0.25 * (q - p);
  int n = 0, c = 0, i, j, k;
  value[n] = 0.0;
  slope[n++] = 0.0;
  for (i = 0; i < count; ++i) {
    double a, b;
    if (!fg_pl_may_be_positive(&terms[i], p, q)) continue;
    a = fg_pl_implied(&terms[i], m - h);
    b = fg_pl_implied(&terms[i], m + h);
    value[n] = 0.5 * (a + b);
    slope[n++] = (b - a) / (2.0 * h);
  }
  cuts[c++] = p;
  for (i = 0; i < n; ++i)
    for (j = i + 1; j < n; ++j) {
      const double ds = slope[i] - slope[j];
      double t;
      if (ds == 0.0) continue;
      t = m - (value[i] - value[j]) / ds;
      if (t > p && t < q) cuts[c++] = t;
    }
  cuts[c++] = q;
  fg_sort(cuts + 1, c - 2);
  for (k = 0; k + 1 < c; ++k) {
    const double u = cuts[k], v = cuts[k + 1];
    double mid, best_slope, best_value, length, middle;
    if (!(v > u)) continue;
    mid = 0.5 * (u + v);
    best_slope = slope[0];
    best_value = value[0] + slope[0] * (mid - m);
    for (i = 1; i < n; ++i) {
      const double y = value[i] + slope[i] * (mid - m);
      if (y > best_value) best_slope = slope[i], best_value = y;
    }
    length = v - u;
    middle = 0.5 * (u + v);
    *area += best_value * length;
    *moment += middle * best_value * length + best_slope * length * length * length / 12.0;
  }
}
/* breaks: 2 + 6 count; value, slope: count + 1; cuts: 2 + (count + 1) count / 2. */
static inline double fg_minmax_centroid(const fg_implied* terms, int count, double minimum, double maximum,
                                        double* breaks, double* value, double* slope, double* cuts) {
  double area = 0.0, moment = 0.0;
  int n = 0, i, k;
  breaks[n++] = minimum;
  breaks[n++] = maximum;
  for (i = 0; i < count; ++i) fg_pl_breaks(&terms[i], breaks, &n);
  for (k = 0; k < n; ++k) breaks[k] = breaks[k] < minimum ? minimum : (maximum < breaks[k] ? maximum : breaks[k]);
  fg_sort(breaks, n);
  for (k = 0; k + 1 < n; ++k)
    if (breaks[k + 1] > breaks[k]) fg_pl_piece(terms, count, breaks[k], breaks[k + 1], &area, &moment, value, slope, cuts);
  return moment / area;
}
static inline double fg_scale(double x, double from_min, double from_max, double to_min, double to_max) {
  return (to_max - to_min) / (from_max - from_min) * (x - from_min) + to_min;
}
/* xy: n (x, y) pairs sorted by x. */
static inline double fg_discrete(double x, const double* xy, int n) {
  int lower = 0, count = n, upper;
  if (n == 0) return NAN;
  if (fg_is_le(x, xy[0])) return xy[1];
  if (fg_is_ge(x, xy[2 * (n - 1)])) return xy[2 * n - 1];
  while (count > 0) {
    const int step = count / 2;
    if (xy[2 * (lower + step)] < x) {
      lower += step + 1;
      count -= step + 1;
    } else {
      count = step;
    }
  }
  if (fg_is_eq(x, xy[2 * lower])) return xy[2 * lower + 1];
  upper = lower;
  while (upper < n && !(xy[2 * upper] > x)) ++upper;
  if (upper >= n || lower == 0) return NAN;
  --lower;
  return fg_scale(x, xy[2 * lower], xy[2 * upper], xy[2 * lower + 1], xy[2 * upper + 1]);
}
static inline double fg_tsukamoto_ramp(double w, double start, double end) { return fg_scale(w, 0.0, 1.0, start, end); }
static inline double fg_tsukamoto_sigmoid(double w, double inflection, double slope, double minimum, double maximum) {
  if (fg_is_eq(w, 1.0)) return fg_is_ge(slope, 0.0) ? maximum : minimum;
  if (fg_is_eq(w, 0.0)) return fg_is_ge(slope, 0.0) ? minimum : maximum;
  return inflection + log(1.0 / w - 1.0) / -slope;
}
static inline double fg_tsukamoto_s_shape(double w, double start, double end) {
  const double d = end - start;
  const double a = start + sqrt(0.5 * w * d * d);
  const double b = end + sqrt(-0.5 * (w - 1.0) * d * d);
  return fabs(w - fg_s_shape(a, start, end)) < fabs(w - fg_s_shape(b, start, end)) ? a : b;
}
static inline double fg_tsukamoto_z_shape(double w, double start, double end) {
  const double d = end - start;
  const double a = start + sqrt(-0.5 * (w - 1.0) * d * d);
  const double b = end + sqrt(0.5 * w * d * d);
  return fabs(w - fg_z_shape(a, start, end)) < fabs(w - fg_z_shape(b, start, end)) ? a : b;
}
static inline double fg_tsukamoto_concave(double w, double inflection, double end) {
  return (inflection - end) / fg_concave(w, inflection, end) + 2.0 * end - inflection;
}
static inline double fg_centroid(const double* y, const double* x, int begin, int end) {
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0, m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0;
  int i = begin;
  for (; i + 4 <= end; i += 4) {
    m0 += y[i] * x[i];
    a0 += y[i];
    m1 += y[i + 1] * x[i + 1];
    a1 += y[i + 1];
    m2 += y[i + 2] * x[i + 2];
    a2 += y[i + 2];
    m3 += y[i + 3] * x[i + 3];
    a3 += y[i + 3];
  }
  for (; i < end; ++i) {
    m0 += y[i] * x[i];
    a0 += y[i];
  }
  return ((m0 + m1) + (m2 + m3)) / ((a0 + a1) + (a2 + a3));
}
static inline double fg_bisector(const double* y, int n, double minimum, double maximum) {
  const double dx = (maximum - minimum) / n;
  int left = 0, right = 0, counter;
  double left_area = 0.0, right_area = 0.0, x_left = minimum, x_right = maximum;
  for (counter = 0; counter < n; ++counter) {
    if (fg_is_le(left_area, right_area)) {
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
static inline double fg_mean_of_maximum(const double* y, int n, double minimum, double maximum) {
  const double dx = (maximum - minimum) / n;
  double y_max = -1.0, x_smallest = minimum, x_largest = maximum;
  int same_plateau = 0, i;
  for (i = 0; i < n; ++i) {
    const double x = minimum + (i + 0.5) * dx;
    if (fg_is_gt(y[i], y_max)) {
      y_max = y[i];
      x_smallest = x;
      x_largest = x;
      same_plateau = 1;
    } else if (fg_is_eq(y[i], y_max) && same_plateau) {
      x_largest = x;
    } else if (fg_is_lt(y[i], y_max)) {
      same_plateau = 0;
    }
  }
  return (x_largest + x_smallest) / 2.0;
}
static inline double fg_smallest_of_maximum(const double* y, int n, double minimum, double maximum) {
  const double dx = (maximum - minimum) / n;
  double y_max = -1.0, x_smallest = minimum;
  int i;
  for (i = 0; i < n; ++i)
    if (fg_is_gt(y[i], y_max)) {
      y_max = y[i];
      x_smallest = minimum + (i + 0.5) * dx;
    }
  return x_smallest;
}
static inline double fg_largest_of_maximum(const double* y, int n, double minimum, double maximum) {
  const double dx = (maximum - minimum) / n;
  double y_max = -1.0, x_largest = maximum;
  int i;
  for (i = 0; i < n; ++i)
    if (fg_is_ge(y[i], y_max)) {
      y_max = y[i];
      x_largest = minimum + (i + 0.5) * dx;
    }
  return x_largest;
}
)C";

}  // namespace fuzzygait::fuzzy::detail
