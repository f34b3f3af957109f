#pragma once
// The flat paths' input stage (fast_path.cpp, sugeno_path.cpp): each input's term memberships computed
// once into a flat array, then the hedged and `any` propositions derived from them. shapes::triangle,
// ramp and trapezoid with the same selects and tolerant edges, the divisions by edge widths replaced by
// products with their reciprocals (results within an ulp or two of the general path's quotients).
#include <cmath>
#include <span>

#include "fast_path.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail::fast {

inline double bound(double x, double minimum, double maximum) {
  if (ops::is_gt(x, maximum)) return maximum;
  if (ops::is_lt(x, minimum)) return minimum;
  return x;
}

using shapes::select;
// One term's shape from its columns (rise, fall: reciprocals of the edge widths).
FUZZYGAIT_HOT_INLINE double triangle(double x, double a, double b, double c, double rise_k, double fall_k) {
  const double rise = select(a == -kInf, 1.0, (x - a) * rise_k);
  const double fall = select(c == kInf, 1.0, (c - x) * fall_k);
  double v = select(shapes::lt(x, b), rise, fall);
  v = select(shapes::eq(x, b), 1.0, v);
  return select(shapes::lt(x, a) | shapes::gt(x, c), 0.0, v);
}
FUZZYGAIT_HOT_INLINE double ramp_up(double x, double start, double end, double rise) {
  return select(shapes::le(x, start), 0.0, select(shapes::ge(x, end), 1.0, (x - start) * rise));
}
FUZZYGAIT_HOT_INLINE double ramp_down(double x, double start, double end, double fall) {
  return select(shapes::ge(x, start), 0.0, select(shapes::le(x, end), 1.0, (start - x) * fall));
}
FUZZYGAIT_HOT_INLINE double trapezoid(double x, double a, double b, double c, double d, double rise_k, double fall_k) {
  const double rise = select(a == -kInf, 1.0, std::min(1.0, (x - a) * rise_k));
  const double fall = select(d == kInf, 1.0, (d - x) * fall_k);
  double v = select(d == kInf, 1.0, 0.0);
  v = select(shapes::lt(x, d), fall, v);
  v = select(shapes::le(x, c), 1.0, v);
  v = select(shapes::lt(x, b), rise, v);
  return select(shapes::lt(x, a) | shapes::gt(x, d), 0.0, v);
}

// One group's memberships: a loop over columns, without a switch per term, that the compiler vectorizes.
// x is a number (memberships() handles NaN per input).
FUZZYGAIT_HOT_INLINE void group_memberships(const FastPlan& plan, const FastPlan::Group& group, double x,
                                            double* __restrict mu) {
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
  switch (group.shape) {
    case FastPlan::Shape::Triangle:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = height[i] * triangle(x, a[i], b[i], c[i], rise[i], fall[i]);
      return;
    case FastPlan::Shape::RampUp:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = height[i] * ramp_up(x, a[i], b[i], rise[i]);
      return;
    case FastPlan::Shape::RampDown:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = height[i] * ramp_down(x, a[i], b[i], fall[i]);
      return;
    case FastPlan::Shape::Trapezoid:
      for (std::uint32_t i = 0; i < n; ++i) out[i] = height[i] * trapezoid(x, a[i], b[i], c[i], d[i], rise[i], fall[i]);
      return;
    case FastPlan::Shape::Other:
      for (std::uint32_t i = 0; i < n; ++i) {
        const FastPlan::Term& term = plan.terms[first + i];
        out[i] = shape_membership(term.type, std::span<const double>(term.p, term.parameter_count), term.height, x);
      }
      return;
  }
}

// mu: the input terms' memberships, then the derived propositions'. values (when given) receives each
// input's value after lock-range, as Linear and Function terms read it.
FUZZYGAIT_HOT_INLINE void memberships(const FastPlan& plan, std::span<const double> inputs, double* mu, double* values) {
  const std::size_t input_count = plan.inputs.size();
  for (std::size_t i = 0; i < input_count; ++i) {
    const FastPlan::Input& input = plan.inputs[i];
    const double x = input.lock_range ? bound(inputs[i], input.minimum, input.maximum) : inputs[i];
    if (values) values[i] = x;
    const std::uint32_t end = input.first_term + input.term_count;
    if (std::isnan(x)) {  // every shape gives NaN for NaN: checked once per input, not once per term
      for (std::uint32_t t = input.first_term; t < end; ++t) mu[t] = kNaN;
    } else {
      for (std::uint32_t g = input.first_group; g < input.first_group + input.group_count; ++g)
        group_memberships(plan, plan.groups[g], x, mu);
    }
  }
  double* derived = mu + plan.terms.size();
  for (const FastPlan::Derived& slot : plan.derived) {
    double v = slot.base == FastPlan::kNoBase ? 1.0 : mu[slot.base];
    for (std::uint32_t h = slot.first_hedge; h < slot.first_hedge + slot.hedge_count; ++h) v = hedge(plan.hedges[h], v);
    *derived++ = v;
  }
}

}  // namespace fuzzygait::fuzzy::detail::fast
