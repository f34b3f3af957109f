#pragma once
// The flat paths' input stage (fast_path.cpp, sugeno_path.cpp): each input's term memberships computed
// once into a flat array, then the hedged and `any` propositions derived from them. shapes::triangle,
// ramp and trapezoid with the same selects and tolerant edges, the divisions by edge widths replaced by
// products with their reciprocals (results within an ulp or two of the general path's quotients).
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>

#include "fast_path.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail::fast {

inline double bound(double x, double minimum, double maximum) {
  if (ops::is_gt(x, maximum)) return maximum;
  if (ops::is_lt(x, minimum)) return minimum;
  return x;
}

// How the shapes pick between values. In loops over columns GCC vectorizes `c ? a : b` into compares and
// masks; in scalar code it makes it a jump, which random inputs make unpredictable (a pipeline flush
// whenever it guesses wrong), so there the pick is written as masks on the bits.
struct Ternary {
  static double pick(bool condition, double if_true, double if_false) { return condition ? if_true : if_false; }
};
struct Masked {
  FUZZYGAIT_HOT_INLINE static double pick(bool condition, double if_true, double if_false) {
    const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(condition);
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(if_true) & mask) |
                                 (std::bit_cast<std::uint64_t>(if_false) & ~mask));
  }
};

// One term's shape from its columns: the same selects and tolerant edges as shapes::triangle, ramp and
// trapezoid, for finite outer vertices (Shape::Other otherwise) and with edge widths as reciprocals.
// Fewer operations for the same result: a - x is exactly -(x - a), so `a - x >= eps` is `x - a <= -eps`,
// and the two outside tests are one on the smaller difference (GCC would make their `|` two jumps).
template <class S>
FUZZYGAIT_HOT_INLINE double triangle(double x, double a, double b, double c, double rise_k, double fall_k) {
  const double xa = x - a, cx = c - x;
  double v = S::pick(shapes::lt(x, b), xa * rise_k, cx * fall_k);
  v = S::pick(shapes::eq(x, b), 1.0, v);
  return S::pick(std::min(xa, cx) <= -ops::kEpsilon, 0.0, v);
}
template <class S>
FUZZYGAIT_HOT_INLINE double ramp_up(double x, double start, double end, double rise) {
  return S::pick(shapes::le(x, start), 0.0, S::pick(shapes::ge(x, end), 1.0, (x - start) * rise));
}
template <class S>
FUZZYGAIT_HOT_INLINE double ramp_down(double x, double start, double end, double fall) {
  return S::pick(shapes::ge(x, start), 0.0, S::pick(shapes::le(x, end), 1.0, (start - x) * fall));
}
template <class S>
FUZZYGAIT_HOT_INLINE double trapezoid(double x, double a, double b, double c, double d, double rise_k, double fall_k) {
  const double xa = x - a, dx = d - x;
  const double rise = std::min(1.0, xa * rise_k);
  double v = S::pick(dx >= ops::kEpsilon, dx * fall_k, 0.0);  // shapes::lt(x, d)
  v = S::pick(shapes::le(x, c), 1.0, v);
  v = S::pick(shapes::lt(x, b), rise, v);
  return S::pick(std::min(xa, dx) <= -ops::kEpsilon, 0.0, v);
}

// One group's memberships: a loop over columns, without a switch per term, that the compiler vectorizes.
// x is a number (memberships() handles NaN per input).
template <bool UnitHeight>
FUZZYGAIT_HOT_INLINE void shape_loop(const FastPlan& plan, const FastPlan::Group& group, double x, double* __restrict mu) {
  const FastPlan::Columns& k = plan.columns;
  const std::uint32_t first = group.first_term, n = group.term_count;
  const double* __restrict a = k.a.data() + first;
  const double* __restrict b = k.b.data() + first;
  const double* __restrict c = k.c.data() + first;
  const double* __restrict d = k.d.data() + first;
  const double* __restrict rise = k.rise.data() + first;
  const double* __restrict fall = k.fall.data() + first;
  const double* __restrict height = k.height.data() + first;
  double* __restrict out = mu + first;
  const auto scaled = [&](std::uint32_t i, double v) { return UnitHeight ? v : height[i] * v; };
  switch (group.shape) {
    case FastPlan::Shape::Triangle:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = scaled(i, triangle<Ternary>(x, a[i], b[i], c[i], rise[i], fall[i]));
      return;
    case FastPlan::Shape::RampUp:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = scaled(i, ramp_up<Ternary>(x, a[i], b[i], rise[i]));
      return;
    case FastPlan::Shape::RampDown:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = scaled(i, ramp_down<Ternary>(x, a[i], b[i], fall[i]));
      return;
    case FastPlan::Shape::Trapezoid:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = scaled(i, trapezoid<Ternary>(x, a[i], b[i], c[i], d[i], rise[i], fall[i]));
      return;
    case FastPlan::Shape::Other:
      for (std::uint32_t i = 0; i < n; ++i) {
        const FastPlan::Term& term = plan.terms[first + i];
        out[i] = shape_membership(term.type, std::span<const double>(term.p, term.parameter_count), term.height, x);
      }
      return;
  }
}

// One term from its own record, the shape chosen per term: cheaper than a group's loop for inputs whose
// shapes alternate (groups of one term).
FUZZYGAIT_HOT_INLINE double membership(const FastPlan::Term& t, double x) {
  const double* p = t.p;
  switch (t.shape) {
    case FastPlan::Shape::Triangle: return t.height * triangle<Masked>(x, p[0], p[1], p[2], t.rise, t.fall);
    case FastPlan::Shape::RampUp: return t.height * ramp_up<Masked>(x, p[0], p[1], t.rise);
    case FastPlan::Shape::RampDown: return t.height * ramp_down<Masked>(x, p[0], p[1], t.fall);
    case FastPlan::Shape::Trapezoid: return t.height * trapezoid<Masked>(x, p[0], p[1], p[2], p[3], t.rise, t.fall);
    case FastPlan::Shape::Other:
      return shape_membership(t.type, std::span<const double>(p, t.parameter_count), t.height, x);
  }
  return kNaN;
}

FUZZYGAIT_HOT_INLINE void group_memberships(const FastPlan& plan, const FastPlan::Group& group, double x, double* mu) {
  if (group.unit_height) {
    shape_loop<true>(plan, group, x, mu);
  } else {
    shape_loop<false>(plan, group, x, mu);
  }
}

// mu: the input terms' memberships, then the derived propositions'. values (when given) receives each
// input's value after lock-range, as Linear and Function terms read it. Returns whether every membership
// is a number: tested term by term only where a term may give NaN for a number (Input::nan_free), in
// registers (reading the memberships back with wider loads than their stores would stall).
FUZZYGAIT_HOT_INLINE bool memberships(const FastPlan& plan, std::span<const double> inputs, double* mu, double* values) {
  bool numbers = true;
  const std::size_t input_count = plan.inputs.size();
  for (std::size_t i = 0; i < input_count; ++i) {
    const FastPlan::Input& input = plan.inputs[i];
    const double x = input.lock_range ? bound(inputs[i], input.minimum, input.maximum) : inputs[i];
    if (values) values[i] = x;
    const std::uint32_t end = input.first_term + input.term_count;
    if (std::isnan(x)) {  // every shape gives NaN for NaN: checked once per input, not once per term
      for (std::uint32_t t = input.first_term; t < end; ++t) mu[t] = kNaN;
      numbers = numbers && input.term_count == 0;
    } else if (input.columnar) {
      for (std::uint32_t g = input.first_group; g < input.first_group + input.group_count; ++g)
        group_memberships(plan, plan.groups[g], x, mu);
      if (!input.nan_free)
        for (std::uint32_t t = input.first_term; t < end; ++t) numbers &= mu[t] == mu[t];
    } else {
      for (std::uint32_t t = input.first_term; t < end; ++t) {
        const double v = membership(plan.terms[t], x);
        mu[t] = v;
        numbers &= v == v;
      }
    }
  }
  double* derived = mu + plan.terms.size();
  for (const FastPlan::Derived& slot : plan.derived) {
    double v = slot.base == FastPlan::kNoBase ? 1.0 : mu[slot.base];
    for (std::uint32_t h = slot.first_hedge; h < slot.first_hedge + slot.hedge_count; ++h) v = hedge(plan.hedges[h], v);
    *derived++ = v;
    numbers &= v == v;
  }
  return numbers;
}

}  // namespace fuzzygait::fuzzy::detail::fast
