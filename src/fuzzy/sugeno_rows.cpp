// The flat Takagi-Sugeno path over blocks of rows (sugeno_rows.hpp). Every loop below runs over the kLanes
// rows of one block (structure of arrays: one lane array per membership, degree, consequent and sum), so
// that the compiler turns it into vector instructions; each lane computes what evaluate_sugeno computes
// for its row, operation for operation (selects instead of skips where a skipped term would add nothing).
#include "sugeno_rows.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cmath>

#include "fast_shapes.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

// The block's loops are compiled three times, for AVX-512, AVX2 and plain x86-64 (block_avx512 and the
// others below), and chosen at run time. Everything the block calls must be inlined into it: a function
// left out of line is compiled for plain x86-64 only, whichever version calls it (lambdas included).
#include <atomic>

#define FUZZYGAIT_LAMBDA_INLINE __attribute__((always_inline))

// glibc's vector sine (libmvec, within 4 ulp of sin): 8 lanes with AVX-512, 4 with AVX2.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
extern "C" [[gnu::target("avx512f")]] __m512d _ZGVeN8v_sin(__m512d);
extern "C" [[gnu::target("avx2")]] __m256d _ZGVdN4v_sin(__m256d);
#pragma GCC diagnostic pop

namespace fuzzygait::fuzzy::detail {
namespace {

[[gnu::target("avx512f")]] void sin_avx512(double* v) {
  for (std::size_t l = 0; l < kLanes; l += 8) _mm512_storeu_pd(v + l, _ZGVeN8v_sin(_mm512_loadu_pd(v + l)));
}
[[gnu::target("avx2")]] void sin_avx2(double* v) {
  for (std::size_t l = 0; l < kLanes; l += 4) _mm256_storeu_pd(v + l, _ZGVdN4v_sin(_mm256_loadu_pd(v + l)));
}
void sin_scalar(double* v) {
  for (std::size_t l = 0; l < kLanes; ++l) v[l] = std::sin(v[l]);
}
// The block's version of sin: the one of its instruction set.
using LaneFunction = void (*)(double*);

constexpr std::size_t K = kLanes;
using Consequent = SugenoPlan::Consequent;
using Kernel = SugenoPlan::Kernel;
using expression::Op;

// Where each lane array of a block lies in the caller's memory (offsets in doubles).
struct Layout {
  std::size_t slots = 0;   // formula slots: x, inputs (after lock-range), outputs
  std::size_t mu = 0;      // input terms' memberships, then derived propositions'
  std::size_t gated = 0;   // rules' gated degrees, then hedged conclusions'
  std::size_t linear = 0;  // Linear consequents' values
  std::size_t stack = 0;   // Function programs' stack
  std::size_t sums = 0;    // 8 partial sums (constants), then the weighted sum, the weights, and the
                           // greatest gated degree of the output's rules (> 0: some fired)
  std::size_t result = 0;  // an output's result, a consequent's value
  std::size_t total = 0;
};

Layout layout_of(const SugenoPlan& plan) {
  Layout layout;
  std::size_t at = 0;
  const auto take = [&at](std::size_t arrays) {
    const std::size_t offset = at;
    at += arrays * K;
    return offset;
  };
  layout.slots =
      take(std::max<std::size_t>(plan.slot_count, 1 + plan.antecedents.inputs.size() + plan.outputs.size()));
  layout.mu = take(plan.antecedents.terms.size() + plan.antecedents.derived.size());
  layout.gated = take(plan.degree_count);
  layout.linear = take(plan.linears.size());
  layout.stack = take(plan.program_depth);
  layout.sums = take(11);
  layout.result = take(2);
  layout.total = at;
  return layout;
}

// Lane copies and fills as plain loops (vector moves; the file is compiled without turning them into
// memcpy and memset calls, which cost more than the 512 bytes they move).
FUZZYGAIT_HOT_INLINE void copy_lanes(const double* __restrict from, double* __restrict to) {
  for (std::size_t l = 0; l < K; ++l) to[l] = from[l];
}
FUZZYGAIT_HOT_INLINE void fill_lanes(double* __restrict to, double value) {
  for (std::size_t l = 0; l < K; ++l) to[l] = value;
}

FUZZYGAIT_HOT_INLINE double bound(double x, double minimum, double maximum) {
  return ops::is_gt(x, maximum) ? maximum : (ops::is_lt(x, minimum) ? minimum : x);
}

// Row-major values to a column and back; strides known at compile time for the usual few inputs and outputs,
// so that the compiler can use vector loads and shuffles.
template <std::size_t Stride>
FUZZYGAIT_HOT_INLINE void gather(const double* __restrict from, std::size_t stride, std::size_t n,
                                 double* __restrict to) {
  const std::size_t step = Stride > 0 ? Stride : stride;
  if (n == K) {
    for (std::size_t r = 0; r < K; ++r) to[r] = from[r * step];
  } else {
    for (std::size_t r = 0; r < n; ++r) to[r] = from[r * step];
  }
}
FUZZYGAIT_HOT_INLINE void gather_column(const double* from, std::size_t stride, std::size_t n, double* to) {
  switch (stride) {
    case 1:
      return gather<1>(from, stride, n, to);
    case 2:
      return gather<2>(from, stride, n, to);
    case 3:
      return gather<3>(from, stride, n, to);
    default:
      return gather<0>(from, stride, n, to);
  }
}
template <std::size_t Stride>
FUZZYGAIT_HOT_INLINE void scatter(const double* __restrict from, std::size_t stride, std::size_t n,
                                  double* __restrict to) {
  const std::size_t step = Stride > 0 ? Stride : stride;
  if (n == K) {
    for (std::size_t r = 0; r < K; ++r) to[r * step] = from[r];
  } else {
    for (std::size_t r = 0; r < n; ++r) to[r * step] = from[r];
  }
}
FUZZYGAIT_HOT_INLINE void scatter_column(const double* from, std::size_t stride, std::size_t n, double* to) {
  switch (stride) {
    case 1:
      return scatter<1>(from, stride, n, to);
    case 2:
      return scatter<2>(from, stride, n, to);
    case 3:
      return scatter<3>(from, stride, n, to);
    default:
      return scatter<0>(from, stride, n, to);
  }
}

// Each input's column of the block (rows past the end: 0), bounded where the input locks its range.
FUZZYGAIT_HOT_INLINE void load_inputs(const FastPlan& plan, const double* inputs, std::size_t n, double* x) {
  const std::size_t count = plan.inputs.size();
  for (std::size_t i = 0; i < count; ++i) {
    double* __restrict column = x + i * K;
    gather_column(inputs + i, count, n, column);
    for (std::size_t r = n; r < K; ++r) column[r] = 0.0;
    const FastPlan::Input& input = plan.inputs[i];
    if (!input.lock_range) continue;
    const double minimum = input.minimum, maximum = input.maximum;
    for (std::size_t l = 0; l < K; ++l) column[l] = bound(column[l], minimum, maximum);
  }
}

// fast::triangle with one difference fewer: shapes::eq(x, b) tests |x - b|, which is exactly |b - x|, the
// difference shapes::lt(x, b) tests.
FUZZYGAIT_HOT_INLINE double triangle(double x, double a, double b, double c, double rise_k, double fall_k) {
  const double xa = x - a, cx = c - x, bx = b - x;
  double v = bx >= ops::kEpsilon ? xa * rise_k : cx * fall_k;
  v = std::abs(bx) < ops::kEpsilon ? 1.0 : v;
  return std::min(xa, cx) <= -ops::kEpsilon ? 0.0 : v;
}

// One term's memberships over the block; NaN for NaN, as evaluate_sugeno sets them per input (triangles and
// ramps give NaN for NaN by themselves: every select then picks a difference with NaN; trapezoids do not).
FUZZYGAIT_HOT_INLINE void term_lanes(const FastPlan::Term& term, const double* __restrict x,
                                     double* __restrict out) {
  const double p0 = term.p[0], p1 = term.p[1], p2 = term.p[2], p3 = term.p[3];
  const double h = term.height, rise = term.rise, fall = term.fall;
  using fast::Ternary;
  switch (term.shape) {
    case FastPlan::Shape::Triangle:
      if (h == 1.0) {  // a product by 1 changes nothing
        for (std::size_t l = 0; l < K; ++l) out[l] = triangle(x[l], p0, p1, p2, rise, fall);
      } else {
        for (std::size_t l = 0; l < K; ++l) out[l] = h * triangle(x[l], p0, p1, p2, rise, fall);
      }
      return;
    case FastPlan::Shape::RampUp:
      for (std::size_t l = 0; l < K; ++l) out[l] = h * fast::ramp_up<Ternary>(x[l], p0, p1, rise);
      return;
    case FastPlan::Shape::RampDown:
      for (std::size_t l = 0; l < K; ++l) out[l] = h * fast::ramp_down<Ternary>(x[l], p0, p1, fall);
      return;
    case FastPlan::Shape::Trapezoid:
      for (std::size_t l = 0; l < K; ++l)
        out[l] = x[l] != x[l] ? kNaN : h * fast::trapezoid<Ternary>(x[l], p0, p1, p2, p3, rise, fall);
      return;
    case FastPlan::Shape::Other:
      for (std::size_t l = 0; l < K; ++l)
        out[l] = shape_membership(term.type, std::span<const double>(term.p, term.parameter_count), h, x[l]);
      return;
  }
}

// Each hedge's loop written out: with the hedge a variable inside the loop, GCC keeps a jump table per row.
FUZZYGAIT_HOT_INLINE void hedge_lanes(Hedge h, double* __restrict v) {
  const auto each = [v](auto f) FUZZYGAIT_LAMBDA_INLINE {
    for (std::size_t l = 0; l < K; ++l) v[l] = f(v[l]);
  };
  switch (h) {
    case Hedge::Any:
      return each([](double x) { return hedge(Hedge::Any, x); });
    case Hedge::Not:
      return each([](double x) { return hedge(Hedge::Not, x); });
    case Hedge::Seldom:
      return each([](double x) { return hedge(Hedge::Seldom, x); });
    case Hedge::Somewhat:
      return each([](double x) { return hedge(Hedge::Somewhat, x); });
    case Hedge::Very:
      return each([](double x) { return hedge(Hedge::Very, x); });
    case Hedge::Extremely:
      return each([](double x) { return hedge(Hedge::Extremely, x); });
  }
}

// Whether no membership of the block can be NaN: every input a number in every row, every term one that
// gives a number for a number (FastPlan::Input::nan_free), and no derived proposition through a square
// root (somewhat, seldom: NaN below 0, as a negative height gives).
FUZZYGAIT_HOT_INLINE bool block_numbers(const FastPlan& plan, const double* x) {
  for (const FastPlan::Input& input : plan.inputs)
    if (!input.nan_free) return false;
  for (const Hedge h : plan.hedges)
    if (h == Hedge::Somewhat || h == Hedge::Seldom) return false;
  long nan_count = 0;  // an integer sum: a reduction the compiler vectorizes
  for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
    const double* __restrict column = x + i * K;
    for (std::size_t l = 0; l < K; ++l) nan_count += column[l] != column[l] ? 1 : 0;
  }
  return nan_count == 0;
}

FUZZYGAIT_HOT_INLINE void memberships(const FastPlan& plan, const double* x, double* mu) {
  for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
    const FastPlan::Input& input = plan.inputs[i];
    for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t)
      term_lanes(plan.terms[t], x + i * K, mu + t * K);
  }
  double* derived = mu + plan.terms.size() * K;
  for (const FastPlan::Derived& slot : plan.derived) {
    if (slot.base == FastPlan::kNoBase) {
      fill_lanes(derived, 1.0);
    } else {
      copy_lanes(mu + slot.base * K, derived);
    }
    for (std::uint32_t h = slot.first_hedge; h < slot.first_hedge + slot.hedge_count; ++h)
      hedge_lanes(plan.hedges[h], derived);
    derived += K;
  }
}

// One run's rules: w * (mu op mu op ...), gated at fuzzylite's activation threshold.
template <bool UnitWeights, class Norm>
FUZZYGAIT_HOT_INLINE void run_lanes(const SugenoPlan::Run& run, const SugenoPlan& plan, const double* mu,
                                    double* gated, Norm norm) {
  const std::uint32_t* operand = plan.antecedents.operands.data() + run.first_operand;
  const std::uint32_t arity = run.arity;
  for (std::uint32_t r = run.first_rule; r < run.first_rule + run.rule_count; ++r, operand += arity) {
    double* __restrict out = gated + r * K;
    const double w = UnitWeights ? 1.0 : plan.weights[r];
    const auto finish = [w](double degree) FUZZYGAIT_LAMBDA_INLINE {
      const double weighted = UnitWeights ? degree : w * degree;
      return weighted >= ops::kEpsilon ? weighted : 0.0;
    };
    const double* __restrict m0 = mu + operand[0] * K;
    if (arity == 1) {
      for (std::size_t l = 0; l < K; ++l) out[l] = finish(m0[l]);
      continue;
    }
    const double* __restrict m1 = mu + operand[1] * K;
    if (arity == 2) {
      for (std::size_t l = 0; l < K; ++l) out[l] = finish(norm(m0[l], m1[l]));
      continue;
    }
    for (std::size_t l = 0; l < K; ++l) out[l] = norm(m0[l], m1[l]);
    for (std::uint32_t k = 2; k + 1 < arity; ++k) {
      const double* __restrict m = mu + operand[k] * K;
      for (std::size_t l = 0; l < K; ++l) out[l] = norm(out[l], m[l]);
    }
    const double* __restrict last = mu + operand[arity - 1] * K;
    for (std::size_t l = 0; l < K; ++l) out[l] = finish(norm(out[l], last[l]));
  }
}

// The norm fixed per loop: with it a variable inside the loop, GCC keeps a jump table per row.
template <class Run>
FUZZYGAIT_HOT_INLINE void with_t_norm(TNorm t, Run run) {
  switch (t) {
    case TNorm::Minimum:
      return run([](double a, double b) { return t_norm(TNorm::Minimum, a, b); });
    case TNorm::AlgebraicProduct:
      return run([](double a, double b) { return t_norm(TNorm::AlgebraicProduct, a, b); });
    case TNorm::BoundedDifference:
      return run([](double a, double b) { return t_norm(TNorm::BoundedDifference, a, b); });
    case TNorm::DrasticProduct:
      return run([](double a, double b) { return t_norm(TNorm::DrasticProduct, a, b); });
    case TNorm::EinsteinProduct:
      return run([](double a, double b) { return t_norm(TNorm::EinsteinProduct, a, b); });
    case TNorm::HamacherProduct:
      return run([](double a, double b) { return t_norm(TNorm::HamacherProduct, a, b); });
    case TNorm::NilpotentMinimum:
      return run([](double a, double b) { return t_norm(TNorm::NilpotentMinimum, a, b); });
    case TNorm::None:
      return run([](double a, double b) { return t_norm(TNorm::None, a, b); });
  }
}
template <class Run>
FUZZYGAIT_HOT_INLINE void with_s_norm(SNorm s, Run run) {
  switch (s) {
    case SNorm::Maximum:
      return run([](double a, double b) { return s_norm(SNorm::Maximum, a, b); });
    case SNorm::AlgebraicSum:
      return run([](double a, double b) { return s_norm(SNorm::AlgebraicSum, a, b); });
    case SNorm::BoundedSum:
      return run([](double a, double b) { return s_norm(SNorm::BoundedSum, a, b); });
    case SNorm::DrasticSum:
      return run([](double a, double b) { return s_norm(SNorm::DrasticSum, a, b); });
    case SNorm::EinsteinSum:
      return run([](double a, double b) { return s_norm(SNorm::EinsteinSum, a, b); });
    case SNorm::HamacherSum:
      return run([](double a, double b) { return s_norm(SNorm::HamacherSum, a, b); });
    case SNorm::NilpotentMaximum:
      return run([](double a, double b) { return s_norm(SNorm::NilpotentMaximum, a, b); });
    case SNorm::NormalizedSum:
      return run([](double a, double b) { return s_norm(SNorm::NormalizedSum, a, b); });
    case SNorm::UnboundedSum:
      return run([](double a, double b) { return s_norm(SNorm::UnboundedSum, a, b); });
    case SNorm::None:
      return run([](double a, double b) { return s_norm(SNorm::None, a, b); });
  }
}

// `numbers`: no membership in the block is NaN; then Minimum and Maximum need not ignore NaN operands
// (ops::min and max are `<` and `>` for numbers, as evaluate_sugeno takes them then).
FUZZYGAIT_HOT_INLINE void degrees(const SugenoPlan& plan, const double* mu, bool numbers, double* gated) {
  for (const SugenoPlan::Run& run : plan.runs) {
    const auto lanes = [&](auto norm) FUZZYGAIT_LAMBDA_INLINE {
      if (run.unit_weights) {
        run_lanes<true>(run, plan, mu, gated, norm);
      } else {
        run_lanes<false>(run, plan, mu, gated, norm);
      }
    };
    switch (run.kernel) {
      case Kernel::Single:
        lanes([](double a, double) { return a; });
        break;
      case Kernel::AndMinimum:
        if (numbers) {
          lanes([](double a, double b) { return a < b ? a : b; });
        } else {
          lanes([](double a, double b) { return ops::min(a, b); });
        }
        break;
      case Kernel::OrMaximum:
        if (numbers) {
          lanes([](double a, double b) { return a > b ? a : b; });
        } else {
          lanes([](double a, double b) { return ops::max(a, b); });
        }
        break;
      case Kernel::AndProduct:
      case Kernel::AndOther:
        with_t_norm(run.conjunction, lanes);
        break;
      case Kernel::OrAlgebraicSum:
      case Kernel::OrOther:
        with_s_norm(run.disjunction, lanes);
        break;
    }
  }
  // Hedged conclusions: the rule's degree modified in place, conclusion after conclusion.
  for (const SugenoPlan::HedgedRule& rule : plan.hedged_rules) {
    const double* w = gated + rule.rule * K;
    for (std::uint32_t k = rule.first; k < rule.first + rule.count; ++k) {
      const SugenoPlan::HedgedConclusion& conclusion = plan.hedged_conclusions[k];
      double* out = gated + conclusion.slot * K;
      copy_lanes(w, out);
      for (std::uint32_t h = conclusion.first_hedge; h < conclusion.first_hedge + conclusion.hedge_count; ++h)
        hedge_lanes(plan.hedges[h], out);
      w = out;
    }
  }
}

FUZZYGAIT_HOT_INLINE void linear_lanes(const SugenoPlan& plan, const double* x, double* linear) {
  for (std::size_t k = 0; k < plan.linears.size(); ++k) {
    const double* p = plan.coefficients.data() + plan.linears[k].first_coefficient;
    const std::uint32_t n = plan.linears[k].coefficient_count;
    double* __restrict out = linear + k * K;
    if (n < 2) fill_lanes(out, 0.0);
    for (std::uint32_t i = 0; i + 1 < n; ++i) {
      const double c = p[i];
      const double* __restrict column = x + i * K;
      if (i == 0) {  // 0 + the first product, as linear_values sums (0 + -0 is +0)
        for (std::size_t l = 0; l < K; ++l) out[l] = 0.0 + c * column[l];
      } else {
        for (std::size_t l = 0; l < K; ++l) out[l] += c * column[l];
      }
    }
    const double constant = p[n - 1];
    for (std::size_t l = 0; l < K; ++l) out[l] = out[l] + constant;
  }
}

bool is_unary(Op op) {
  return op == Op::Negate || op == Op::Not || (op >= Op::Acos && op <= Op::Tanh);
}

// A Function consequent's program, instruction by instruction over the block, as expression::evaluate
// runs it for one row.
// Returns where the result lies (the stack's bottom, or `result`).
FUZZYGAIT_HOT_INLINE const double* program_lanes(LaneFunction sin_lanes, const expression::Program& program,
                                                 const double* slots, double* stack,
                                                 double* __restrict result) {
  std::size_t top = 0;  // values on the stack
  for (const expression::Instruction& instruction : program.code) {
    const Op op = instruction.op;
    double* __restrict a = stack + (top == 0 ? 0 : top - 1) * K;  // the top value
    double* __restrict b = a - (top > 1 ? K : 0);                 // the one below it
    if (op == Op::Constant || op == Op::Variable) {
      double* __restrict next = stack + top * K;
      if (op == Op::Constant) {
        fill_lanes(next, instruction.value);
      } else {
        copy_lanes(slots + instruction.slot * K, next);
      }
      ++top;
      continue;
    }
    if (is_unary(op)) {
      switch (op) {
        case Op::Negate:
          for (std::size_t l = 0; l < K; ++l) a[l] = -a[l];
          break;
        case Op::Abs:
          for (std::size_t l = 0; l < K; ++l) a[l] = std::fabs(a[l]);
          break;
        case Op::Sqrt:
          for (std::size_t l = 0; l < K; ++l) a[l] = std::sqrt(a[l]);
          break;
        case Op::Sin:
          sin_lanes(a);
          break;
        case Op::Cos:
          for (std::size_t l = 0; l < K; ++l) a[l] = std::cos(a[l]);
          break;
        case Op::Exp:
          for (std::size_t l = 0; l < K; ++l) a[l] = std::exp(a[l]);
          break;
        default:
          for (std::size_t l = 0; l < K; ++l) a[l] = expression::apply_unary(op, a[l]);
          break;
      }
      continue;
    }
    switch (op) {
      case Op::Add:
        for (std::size_t l = 0; l < K; ++l) b[l] += a[l];
        break;
      case Op::Subtract:
        for (std::size_t l = 0; l < K; ++l) b[l] -= a[l];
        break;
      case Op::Multiply:
        for (std::size_t l = 0; l < K; ++l) b[l] *= a[l];
        break;
      case Op::Divide:
        for (std::size_t l = 0; l < K; ++l) b[l] /= a[l];
        break;
      default:
        for (std::size_t l = 0; l < K; ++l) b[l] = expression::apply_binary(op, b[l], a[l]);
        break;
    }
    --top;
  }
  if (top == 1) return stack;
  fill_lanes(result, kNaN);  // a program that failed to compile
  return result;
}

// The output sums chunk by chunk of 8 rows, every conclusion's terms added into vector registers (GCC vector
// extensions: one AVX-512 register, two AVX2 or four SSE2 ones, per chunk) instead of into lane arrays in
// memory, which would be loaded and stored again for every conclusion.
using Chunk = double __attribute__((vector_size(64)));
using ChunkMask = long __attribute__((vector_size(64)));
constexpr std::size_t kChunk = 8;
FUZZYGAIT_HOT_INLINE Chunk load_chunk(const double* p) {
  Chunk v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
FUZZYGAIT_HOT_INLINE void store_chunk(double* p, Chunk v) {
  __builtin_memcpy(p, &v, sizeof v);
}
FUZZYGAIT_HOT_INLINE Chunk splat(double x) {
  return Chunk{} + x;
}
FUZZYGAIT_HOT_INLINE Chunk select(ChunkMask on, Chunk a, Chunk b) {
  return on ? a : b;
}

// Finite constants: constant_sums' four partial sums (conclusion c into partial c % 4), its additions in
// its order.
FUZZYGAIT_HOT_INLINE void constant_sums(const SugenoPlan& plan, const SugenoPlan::Output& output,
                                        const double* gated, double* __restrict weighted,
                                        double* __restrict weights, double* __restrict fired) {
  const std::uint32_t n = output.conclusion_count;
  const std::uint32_t* rule = plan.conclusion_rules.data() + output.first_conclusion;
  const double* z = plan.conclusion_values.data() + output.first_conclusion;
  for (std::size_t j = 0; j < K; j += kChunk) {
    const double* g = gated + j;
    Chunk s0{}, s1{}, s2{}, s3{}, w0{}, w1{}, w2{}, w3{};
    std::uint32_t c = 0;
    for (; c + 4 <= n; c += 4) {
      const Chunk g0 = load_chunk(g + rule[c] * K), g1 = load_chunk(g + rule[c + 1] * K);
      const Chunk g2 = load_chunk(g + rule[c + 2] * K), g3 = load_chunk(g + rule[c + 3] * K);
      s0 += g0 * z[c], s1 += g1 * z[c + 1], s2 += g2 * z[c + 2], s3 += g3 * z[c + 3];
      w0 += g0, w1 += g1, w2 += g2, w3 += g3;
    }
    switch (n - c) {
      case 3: {
        const Chunk g2 = load_chunk(g + rule[c + 2] * K);
        s2 += g2 * z[c + 2], w2 += g2;
      }
        [[fallthrough]];
      case 2: {
        const Chunk g1 = load_chunk(g + rule[c + 1] * K);
        s1 += g1 * z[c + 1], w1 += g1;
      }
        [[fallthrough]];
      case 1: {
        const Chunk g0 = load_chunk(g + rule[c] * K);
        s0 += g0 * z[c], w0 += g0;
      } break;
      default:
        break;
    }
    const Chunk total = (w0 + w1) + (w2 + w3);
    store_chunk(weighted + j, (s0 + s1) + (s2 + s3));
    store_chunk(weights + j, total);
    store_chunk(fired + j, select(total > 0.0, splat(1.0), Chunk{}));
  }
}

// Constant and Linear consequents (no Function), hedged conclusions, non-finite constants: a conclusion adds
// w * z and w where its rule fired, and exactly nothing elsewhere; a Linear value computed where it is used,
// as linear_values computes it (0 + each coefficient times its input, then the constant). Without hedges
// w is the gated degree, +0 where the rule did not fire, so w itself adds exactly nothing there (a sum that
// starts at +0 never becomes -0), and so does w * z for a finite constant z; some rule fired exactly where
// the sum of the w is positive.
template <bool Hedged>
struct PlainSums {
  Chunk sum{}, total{}, most{};

  FUZZYGAIT_HOT_INLINE void add(const SugenoPlan::RowTerm& term, const double* coefficients,
                                const double* gated, const double* x, std::size_t j) {
    const Chunk g = load_chunk(gated + term.rule * K + j);
    const Chunk w = Hedged ? load_chunk(gated + term.degree * K + j) : g;
    const ChunkMask on = g > 0.0;
    if (term.coefficient_count > 0) {  // Linear
      const double* p = coefficients + term.first_coefficient;
      Chunk z{};
      for (std::uint32_t i = 0; i + 1 < term.coefficient_count; ++i) z += p[i] * load_chunk(x + i * K + j);
      z = z + p[term.coefficient_count - 1];
      sum += select(on, w * z, Chunk{});
    } else {
      sum += Hedged || !std::isfinite(term.z) ? select(on, w * term.z, Chunk{}) : w * term.z;
    }
    if (Hedged) {
      total += select(on, w, Chunk{});
      most = select(most > g, most, g);
    } else {
      total += w;
    }
  }
  FUZZYGAIT_HOT_INLINE void store(double* weighted, double* weights, double* fired, std::size_t j) const {
    store_chunk(weighted + j, sum);
    store_chunk(weights + j, total);
    store_chunk(fired + j, Hedged ? most : select(total > 0.0, splat(1.0), Chunk{}));
  }
};

// Two chunks at a time: the conclusion's bookkeeping once for both, and two independent chains of additions.
template <bool Hedged>
FUZZYGAIT_HOT_INLINE void plain_sums(const SugenoPlan& plan, const SugenoPlan::Output& output,
                                     const double* gated, const double* x, double* __restrict weighted,
                                     double* __restrict weights, double* __restrict fired) {
  const std::uint32_t first = output.first_conclusion, end = first + output.conclusion_count;
  for (std::size_t j = 0; j < K; j += 2 * kChunk) {
    PlainSums<Hedged> a, b;
    for (std::uint32_t c = first; c < end; ++c) {
      const SugenoPlan::RowTerm& term = plan.row_terms[c];
      a.add(term, plan.coefficients.data(), gated, x, j);
      b.add(term, plan.coefficients.data(), gated, x, j + kChunk);
    }
    a.store(weighted, weights, fired, j);
    b.store(weighted, weights, fired, j + kChunk);
  }
}

// The additive fast path's outputs: each conclusion adds g * moment and g * area, one after another in rule
// order as evaluate_fast adds them (an unfired rule's g is +0 and adds exactly 0: moments and areas are
// finite); some rule fired where the greatest g is positive.
FUZZYGAIT_HOT_INLINE void additive_sums(const SugenoPlan& plan, const SugenoPlan::Output& output,
                                        const double* gated, double* __restrict weighted,
                                        double* __restrict weights, double* __restrict fired) {
  const std::uint32_t first = output.first_conclusion, end = first + output.conclusion_count;
  for (std::size_t j = 0; j < K; j += 2 * kChunk) {
    Chunk moment0{}, area0{}, most0{}, moment1{}, area1{}, most1{};
    for (std::uint32_t c = first; c < end; ++c) {
      const double* g = gated + plan.conclusion_rules[c] * K + j;
      const Chunk g0 = load_chunk(g), g1 = load_chunk(g + kChunk);
      const double m = plan.conclusion_values[c], a = plan.conclusion_areas[c];
      moment0 += g0 * m, area0 += g0 * a, most0 = select(most0 > g0, most0, g0);
      moment1 += g1 * m, area1 += g1 * a, most1 = select(most1 > g1, most1, g1);
    }
    store_chunk(weighted + j, moment0), store_chunk(weights + j, area0), store_chunk(fired + j, most0);
    store_chunk(weighted + j + kChunk, moment1), store_chunk(weights + j + kChunk, area1);
    store_chunk(fired + j + kChunk, most1);
  }
}

// Linear and Function consequents, hedged conclusions, non-finite constants: a conclusion adds w * z and
// w where its rule fired, and exactly nothing elsewhere.
FUZZYGAIT_HOT_INLINE void mixed_sums(LaneFunction sin_lanes, const SugenoPlan& plan,
                                     const SugenoPlan::Output& output,
                                     std::span<const expression::Program> programs, const Layout& layout,
                                     double* lanes, double* __restrict weighted, double* __restrict weights,
                                     double* __restrict fired) {
  fill_lanes(weighted, 0.0);
  fill_lanes(weights, 0.0);
  fill_lanes(fired, 0.0);
  const double* gated = lanes + layout.gated;
  double* slots = lanes + layout.slots;
  double* value = lanes + layout.result + K;
  for (std::uint32_t c = output.first_conclusion; c < output.first_conclusion + output.conclusion_count;
       ++c) {
    const double* __restrict g = gated + plan.conclusion_rules[c] * K;
    const double* __restrict w = gated + plan.conclusion_degrees[c] * K;
    const double* z = value;
    switch (plan.conclusion_kinds[c]) {
      case Consequent::Constant: {
        const double constant = plan.conclusion_values[c];
        for (std::size_t l = 0; l < K; ++l) {
          const bool on = g[l] > 0.0;
          const double degree = w[l], product = degree * constant;  // read unconditionally: no masked loads
          weighted[l] += on ? product : 0.0;
          weights[l] += on ? degree : 0.0;
          fired[l] = fired[l] > g[l] ? fired[l] : g[l];
        }
        continue;
      }
      case Consequent::Linear:
        z = lanes + layout.linear + plan.conclusion_index[c] * K;
        break;
      case Consequent::Function:
        copy_lanes(w, slots);  // x: the degree the term is evaluated at
        z = program_lanes(sin_lanes, programs[plan.conclusion_index[c]], slots, lanes + layout.stack, value);
        break;
    }
    for (std::size_t l = 0; l < K; ++l) {
      const bool on = g[l] > 0.0;
      const double degree = w[l], product = degree * z[l];
      weighted[l] += on ? product : 0.0;
      weights[l] += on ? degree : 0.0;
      fired[l] = fired[l] > g[l] ? fired[l] : g[l];
    }
  }
}

FUZZYGAIT_HOT_INLINE void output_lanes(LaneFunction sin_lanes, const SugenoPlan& plan, std::size_t o,
                                       std::span<const expression::Program> programs, const Layout& layout,
                                       double* lanes, double* outputs, std::size_t n) {
  const SugenoPlan::Output& output = plan.outputs[o];
  const std::size_t output_count = plan.outputs.size();
  double* sums = lanes + layout.sums;
  double* weighted = sums + 8 * K;
  double* weights = sums + 9 * K;
  double* fired = sums + 10 * K;
  if (plan.additive) {
    additive_sums(plan, output, lanes + layout.gated, weighted, weights, fired);
  } else if (output.constants_only) {
    constant_sums(plan, output, lanes + layout.gated, weighted, weights, fired);
  } else if (!output.has_functions && output.hedged) {
    plain_sums<true>(plan, output, lanes + layout.gated, lanes + layout.slots + K, weighted, weights, fired);
  } else if (!output.has_functions) {
    plain_sums<false>(plan, output, lanes + layout.gated, lanes + layout.slots + K, weighted, weights, fired);
  } else {
    mixed_sums(sin_lanes, plan, output, programs, layout, lanes, weighted, weights, fired);
  }
  double* __restrict result = lanes + layout.result;
  const bool weighted_sum = output.weighted_sum;
  const double default_value = output.default_value;
  if (output.lock_previous) {  // unfired rows keep a finite previous value
    gather_column(outputs + o, output_count, n, result);
    for (std::size_t r = n; r < K; ++r) result[r] = kNaN;
    for (std::size_t l = 0; l < K; ++l) {
      const double quotient = weighted_sum ? weighted[l] : weighted[l] / weights[l];
      const double unfired = std::isfinite(result[l]) ? result[l] : default_value;
      result[l] = fired[l] > 0.0 ? quotient : unfired;
    }
  } else {
    for (std::size_t l = 0; l < K; ++l) {
      const double quotient = weighted_sum ? weighted[l] : weighted[l] / weights[l];
      result[l] = fired[l] > 0.0 ? quotient : default_value;
    }
  }
  if (output.lock_range) {
    const double minimum = output.minimum, maximum = output.maximum;
    for (std::size_t l = 0; l < K; ++l) result[l] = bound(result[l], minimum, maximum);
  }
  scatter_column(result, output_count, n, outputs + o);
  if (plan.has_functions) {
    double* slot = lanes + layout.slots + (1 + plan.antecedents.inputs.size() + o) * K;
    copy_lanes(result, slot);
  }
}

// One block of n <= kLanes rows.
FUZZYGAIT_HOT_INLINE void evaluate_block(LaneFunction sin_lanes, const SugenoPlan& plan,
                                         std::span<const expression::Program> programs, const double* inputs,
                                         double* outputs, std::size_t n, double* lanes) noexcept {
  const Layout layout = layout_of(plan);
  const std::size_t input_count = plan.antecedents.inputs.size(), output_count = plan.outputs.size();
  double* x = lanes + layout.slots + K;  // the inputs' slots
  load_inputs(plan.antecedents, inputs, n, x);
  memberships(plan.antecedents, x, lanes + layout.mu);
  degrees(plan, lanes + layout.mu, block_numbers(plan.antecedents, x), lanes + layout.gated);
  if (plan.has_functions) {
    linear_lanes(plan, x, lanes + layout.linear);     // for mixed_sums
    for (std::size_t o = 0; o < output_count; ++o) {  // outputs not yet computed read their previous values
      double* slot = x + (input_count + o) * K;
      gather_column(outputs + o, output_count, n, slot);
      for (std::size_t r = n; r < K; ++r) slot[r] = kNaN;
    }
  }
  for (std::size_t o = 0; o < output_count; ++o)
    if (plan.outputs[o].enabled) output_lanes(sin_lanes, plan, o, programs, layout, lanes, outputs, n);
}

using Block = void (*)(const SugenoPlan&, std::span<const expression::Program>, const double*, double*,
                       std::size_t, double*) noexcept;

[[gnu::target("avx512f")]] void block_avx512(const SugenoPlan& plan,
                                             std::span<const expression::Program> programs,
                                             const double* inputs, double* outputs, std::size_t n,
                                             double* lanes) noexcept {
  evaluate_block(sin_avx512, plan, programs, inputs, outputs, n, lanes);
}
[[gnu::target("avx2")]] void block_avx2(const SugenoPlan& plan, std::span<const expression::Program> programs,
                                        const double* inputs, double* outputs, std::size_t n,
                                        double* lanes) noexcept {
  evaluate_block(sin_avx2, plan, programs, inputs, outputs, n, lanes);
}
void block_baseline(const SugenoPlan& plan, std::span<const expression::Program> programs,
                    const double* inputs, double* outputs, std::size_t n, double* lanes) noexcept {
  evaluate_block(sin_scalar, plan, programs, inputs, outputs, n, lanes);
}

std::atomic<RowsIsa> forced_isa{RowsIsa::Best};

// Function-local: the processor is asked on first use, after the run time has initialized its model.
Block block_for(RowsIsa isa) {
  static const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("avx2");
  if (avx512 && (isa == RowsIsa::Best || isa == RowsIsa::Avx512)) return block_avx512;
  if (avx2 && (isa == RowsIsa::Best || isa == RowsIsa::Avx512 || isa == RowsIsa::Avx2)) return block_avx2;
  return block_baseline;
}

}  // namespace

std::size_t sugeno_lane_count(const SugenoPlan& plan) {
  return layout_of(plan).total;
}

void force_rows_isa(RowsIsa isa) noexcept {
  forced_isa.store(isa, std::memory_order_relaxed);
}

bool has_rows_isa(RowsIsa isa) {
  if (isa == RowsIsa::Avx512) return __builtin_cpu_supports("avx512f");
  if (isa == RowsIsa::Avx2) return __builtin_cpu_supports("avx2");
  return true;
}

void evaluate_sugeno_rows(const SugenoPlan& plan, std::span<const expression::Program> programs,
                          const double* inputs, double* outputs, std::size_t rows, double* lanes) noexcept {
  const Block block = block_for(forced_isa.load(std::memory_order_relaxed));
  const std::size_t input_count = plan.antecedents.inputs.size(), output_count = plan.outputs.size();
  for (std::size_t first = 0; first < rows; first += K)
    block(plan, programs, inputs + first * input_count, outputs + first * output_count,
          std::min(K, rows - first), lanes);
}

}  // namespace fuzzygait::fuzzy::detail
