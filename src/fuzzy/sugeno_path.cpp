// The flat Takagi-Sugeno path (sugeno_path.hpp): selection at build time and the evaluation loops.
#include "sugeno_path.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "compiled.hpp"
#include "fast_shapes.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail {
namespace {

using Kernel = SugenoPlan::Kernel;
using Consequent = SugenoPlan::Consequent;

Kernel kernel_of(const FastPlan::Rule& rule) {
  if (rule.op == FastPlan::Op::Single || rule.operand_count == 1) return Kernel::Single;
  if (rule.op == FastPlan::Op::And) {
    if (rule.conjunction == TNorm::Minimum) return Kernel::AndMinimum;
    return rule.conjunction == TNorm::AlgebraicProduct ? Kernel::AndProduct : Kernel::AndOther;
  }
  if (rule.disjunction == SNorm::Maximum) return Kernel::OrMaximum;
  return rule.disjunction == SNorm::AlgebraicSum ? Kernel::OrAlgebraicSum : Kernel::OrOther;
}

// Consecutive rules with the same kernel, norms and arity share one run (their operands are already
// laid out one rule after another).
void add_runs(SugenoPlan& plan) {
  const auto& rules = plan.antecedents.rules;
  for (std::uint32_t r = 0; r < rules.size(); ++r) {
    const FastPlan::Rule& rule = rules[r];
    SugenoPlan::Run run;
    run.kernel = kernel_of(rule);
    run.conjunction = rule.conjunction;
    run.disjunction = rule.disjunction;
    run.arity = rule.operand_count;
    run.first_rule = r;
    run.rule_count = 1;
    run.first_operand = rule.first_operand;
    plan.weights.push_back(rule.weight);
    if (!plan.runs.empty()) {
      SugenoPlan::Run& last = plan.runs.back();
      if (last.kernel == run.kernel && last.conjunction == run.conjunction && last.disjunction == run.disjunction &&
          last.arity == run.arity) {
        ++last.rule_count;
        last.unit_weights = last.unit_weights && rule.weight == 1.0;
        continue;
      }
    }
    run.unit_weights = rule.weight == 1.0;
    plan.runs.push_back(run);
  }
}

std::uint32_t add_linear(const ControllerData& d, const CompiledTerm& term, SugenoPlan& plan) {
  const auto first = static_cast<std::uint32_t>(plan.coefficients.size());
  plan.coefficients.insert(plan.coefficients.end(), d.parameters.begin() + term.first_parameter,
                           d.parameters.begin() + term.first_parameter + term.parameter_count);
  plan.linears.push_back({first, term.parameter_count});
  return static_cast<std::uint32_t>(plan.linears.size() - 1);
}

// A degree slot for every conclusion of a rule with consequent hedges; slot_of[c] for conclusion c.
void add_hedged_rules(const ControllerData& d, SugenoPlan& plan, std::vector<std::uint32_t>& slot_of) {
  slot_of.assign(d.conclusions.size(), ~0u);
  auto next = static_cast<std::uint32_t>(d.rules.size());
  for (std::uint32_t r = 0; r < d.rules.size(); ++r) {
    const CompiledRule& rule = d.rules[r];
    const std::uint32_t end = rule.first_conclusion + rule.conclusion_count;
    bool hedged = false;
    for (std::uint32_t c = rule.first_conclusion; c < end; ++c) hedged = hedged || d.conclusions[c].hedge_count > 0;
    if (!hedged) continue;
    SugenoPlan::HedgedRule entry{r, static_cast<std::uint32_t>(plan.hedged_conclusions.size()), rule.conclusion_count};
    for (std::uint32_t c = rule.first_conclusion; c < end; ++c) {
      const Conclusion& conclusion = d.conclusions[c];
      SugenoPlan::HedgedConclusion hedged_conclusion{static_cast<std::uint32_t>(plan.hedges.size()), conclusion.hedge_count,
                                                     next};
      plan.hedges.insert(plan.hedges.end(), d.conclusion_hedges.begin() + conclusion.first_hedge,
                         d.conclusion_hedges.begin() + conclusion.first_hedge + conclusion.hedge_count);
      plan.hedged_conclusions.push_back(hedged_conclusion);
      slot_of[c] = next++;
    }
    plan.hedged_rules.push_back(entry);
  }
}

// One output's conclusions in rule order; false when one has no flat form.
bool add_conclusions(const ControllerData& d, std::uint32_t o, const std::vector<std::uint32_t>& slot_of,
                     SugenoPlan& plan, SugenoPlan::Output& output) {
  const CompiledOutput& compiled = d.outputs[o];
  output.first_conclusion = static_cast<std::uint32_t>(plan.conclusion_rules.size());
  std::vector<std::uint32_t> linear_of_term(compiled.term_count, ~0u);  // each Linear term computed once
  for (std::uint32_t r = 0; r < d.rules.size(); ++r) {
    const CompiledRule& rule = d.rules[r];
    for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
      const Conclusion& conclusion = d.conclusions[c];
      if (conclusion.output != o) continue;
      const std::uint32_t slot = slot_of[c] != ~0u ? slot_of[c] : r;
      output.constants_only = output.constants_only && slot == r;
      output.hedged = output.hedged || slot != r;
      const CompiledTerm& term = d.terms[compiled.first_term + conclusion.term];
      Consequent kind = Consequent::Constant;
      double value = 0.0;
      std::uint32_t index = 0;
      if (term.type == TermType::Constant) {
        value = d.parameters[term.first_parameter];
        output.constants_only = output.constants_only && std::isfinite(value);
      } else if (term.type == TermType::Linear && term.parameter_count > 0) {
        kind = Consequent::Linear;
        if (linear_of_term[conclusion.term] == ~0u) linear_of_term[conclusion.term] = add_linear(d, term, plan);
        index = linear_of_term[conclusion.term];
        output.constants_only = false;
      } else if (term.type == TermType::Function) {
        kind = Consequent::Function;
        index = term.program;
        output.constants_only = false;
        output.has_functions = true;
        plan.has_functions = true;
      } else {
        return false;  // other shapes (membership of the degree, Tsukamoto's inverse): the general path
      }
      plan.conclusion_rules.push_back(r);
      plan.conclusion_degrees.push_back(slot);
      plan.conclusion_kinds.push_back(kind);
      plan.conclusion_values.push_back(value);
      plan.conclusion_index.push_back(index);
    }
  }
  output.conclusion_count = static_cast<std::uint32_t>(plan.conclusion_rules.size()) - output.first_conclusion;
  output.consecutive = output.conclusion_count > 0;
  output.first_rule = output.consecutive ? plan.conclusion_rules[output.first_conclusion] : 0;
  for (std::uint32_t c = 0; c < output.conclusion_count; ++c)
    output.consecutive = output.consecutive && plan.conclusion_rules[output.first_conclusion + c] == output.first_rule + c;
  return true;
}

bool add_outputs(const ControllerData& d, SugenoPlan& plan) {
  std::vector<std::uint32_t> slot_of;
  add_hedged_rules(d, plan, slot_of);
  if (d.rules.size() + plan.hedged_conclusions.size() > SugenoPlan::kMaxDegrees) return false;
  for (std::uint32_t o = 0; o < d.outputs.size(); ++o) {
    const CompiledOutput& compiled = d.outputs[o];
    if (compiled.method != OutputMethod::Weighted) return false;
    SugenoPlan::Output output;
    output.minimum = compiled.minimum, output.maximum = compiled.maximum;
    output.default_value = compiled.default_value;
    output.enabled = compiled.enabled, output.lock_range = compiled.lock_range;
    output.lock_previous = compiled.lock_previous;
    output.weighted_sum = compiled.defuzzifier == DefuzzifierType::WeightedSum;
    if (!add_conclusions(d, o, slot_of, plan, output)) return false;
    plan.outputs.push_back(output);
  }
  return plan.linears.size() <= SugenoPlan::kMaxLinear;
}

// ---- evaluation ----

// Below fuzzylite's activation threshold a degree becomes 0 (ops::is_gt(degree, 0.0), which for a number or
// NaN is exactly degree >= kEpsilon). As a mask, not a select: GCC compiles the select to a jump that random
// inputs make unpredictable, and a separate vectorized pass would read the degrees with loads wider than
// the stores that wrote them (which the processor cannot forward: a stall).
FUZZYGAIT_HOT_INLINE double gate(double degree) {
  const std::uint64_t mask = std::uint64_t{0} - static_cast<std::uint64_t>(degree >= ops::kEpsilon);
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(degree) & mask);
}

// The gated degrees of one run's rules: w * (mu op mu op ...).
template <std::uint32_t Arity, class Norm>
FUZZYGAIT_HOT_INLINE void run_degrees(const SugenoPlan::Run& run, const std::uint32_t* operands, const double* weights,
                                      const double* mu, double* gated, Norm norm) {
  const std::uint32_t arity = Arity > 0 ? Arity : run.arity;
  const std::uint32_t* operand = operands + run.first_operand;
  for (std::uint32_t r = run.first_rule; r < run.first_rule + run.rule_count; ++r, operand += arity) {
    double degree = mu[operand[0]];
    for (std::uint32_t k = 1; k < arity; ++k) degree = norm(degree, mu[operand[k]]);
    if (!run.unit_weights) degree = weights[r] * degree;
    gated[r] = gate(degree);
  }
}

template <class Norm>
FUZZYGAIT_HOT_INLINE void arity_degrees(const SugenoPlan::Run& run, const std::uint32_t* operands,
                                        const double* weights, const double* mu, double* gated, Norm norm) {
  switch (run.arity) {
    case 2: return run_degrees<2>(run, operands, weights, mu, gated, norm);
    case 3: return run_degrees<3>(run, operands, weights, mu, gated, norm);
    default: return run_degrees<0>(run, operands, weights, mu, gated, norm);
  }
}

// `numbers`: no membership is NaN (every input a number, as usual), so that Minimum and Maximum need not
// ignore NaN operands as ops::min and ops::max do: one instruction each instead of a chain of tests.
void degrees(const SugenoPlan& plan, const double* mu, bool numbers, double* gated) {
  const std::uint32_t* operands = plan.antecedents.operands.data();
  const double* weights = plan.weights.data();
  for (const SugenoPlan::Run& run : plan.runs) {
    const TNorm t = run.conjunction;
    const SNorm s = run.disjunction;
    switch (run.kernel) {
      case Kernel::Single:
        run_degrees<1>(run, operands, weights, mu, gated, [](double a, double) { return a; });
        break;
      case Kernel::AndMinimum:
        if (numbers) {
          arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return a < b ? a : b; });
        } else {
          arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return ops::min(a, b); });
        }
        break;
      case Kernel::AndProduct: arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return a * b; }); break;
      case Kernel::AndOther:
        arity_degrees(run, operands, weights, mu, gated, [t](double a, double b) { return t_norm(t, a, b); });
        break;
      case Kernel::OrMaximum:
        if (numbers) {
          arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return a > b ? a : b; });
        } else {
          arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return ops::max(a, b); });
        }
        break;
      case Kernel::OrAlgebraicSum:
        arity_degrees(run, operands, weights, mu, gated, [](double a, double b) { return a + b - a * b; });
        break;
      case Kernel::OrOther:
        arity_degrees(run, operands, weights, mu, gated, [s](double a, double b) { return s_norm(s, a, b); });
        break;
    }
  }
}

struct Sums {
  double weighted = 0.0, weights = 0.0;
  std::uint32_t fired = 0;  // mixed_sums only: conclusions of fired rules
};

// Finite constants only: sum gate * z and gate over the conclusions, no branch. Four interleaved
// partial sums, so that the additions do not wait on one another (a sequential sum is one long chain of
// dependent additions); the result is the sequential sum's within a few ulps of the sum of magnitudes.
template <bool Consecutive>
FUZZYGAIT_HOT_INLINE Sums constant_sums(const SugenoPlan& plan, const SugenoPlan::Output& output, const double* gated) {
  const std::uint32_t* rule = plan.conclusion_rules.data() + output.first_conclusion;
  const double* z = plan.conclusion_values.data() + output.first_conclusion;
  const double* degree = gated + output.first_rule;
  const auto gate = [&](std::uint32_t c) { return Consecutive ? degree[c] : gated[rule[c]]; };
  const std::uint32_t n = output.conclusion_count;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, w0 = 0.0, w1 = 0.0, w2 = 0.0, w3 = 0.0;
  std::uint32_t c = 0;
  for (; c + 4 <= n; c += 4) {
    const double g0 = gate(c), g1 = gate(c + 1), g2 = gate(c + 2), g3 = gate(c + 3);
    s0 += g0 * z[c], s1 += g1 * z[c + 1], s2 += g2 * z[c + 2], s3 += g3 * z[c + 3];
    w0 += g0, w1 += g1, w2 += g2, w3 += g3;
  }
  // The last one to three written out: a loop here would be vectorized into loads wider than the stores
  // that wrote the degrees, which the processor cannot forward (a stall of its own).
  switch (n - c) {
    case 3: s2 += gate(c + 2) * z[c + 2], w2 += gate(c + 2); [[fallthrough]];
    case 2: s1 += gate(c + 1) * z[c + 1], w1 += gate(c + 1); [[fallthrough]];
    case 1: s0 += gate(c) * z[c], w0 += gate(c); break;
    default: break;
  }
  // Each fired conclusion adds its degree (>= kEpsilon): some fired exactly when the weights are positive.
  const double weights = (w0 + w1) + (w2 + w3);
  return {(s0 + s1) + (s2 + s3), weights, weights > 0.0 ? 1u : 0u};
}

// Linear and Function consequents, hedged conclusions, non-finite constants: only the conclusions of
// fired rules add, with their (possibly hedged) degree w; a Function term is evaluated at x = w, reading
// the inputs and the outputs known so far from the slots.
Sums mixed_sums(const SugenoPlan& plan, const SugenoPlan::Output& output, const double* degree, const double* linear,
                std::span<const expression::Program> programs, double* slots) {
  Sums sums;
  for (std::uint32_t c = output.first_conclusion; c < output.first_conclusion + output.conclusion_count; ++c) {
    if (!(degree[plan.conclusion_rules[c]] > 0.0)) continue;  // the rule did not fire
    const double w = degree[plan.conclusion_degrees[c]];
    double z = plan.conclusion_values[c];
    if (plan.conclusion_kinds[c] == Consequent::Linear) {
      z = linear[plan.conclusion_index[c]];
    } else if (plan.conclusion_kinds[c] == Consequent::Function) {
      slots[0] = w;
      z = expression::evaluate(programs[plan.conclusion_index[c]].code, std::span<const double>(slots, plan.slot_count));
    }
    sums.weighted += w * z;
    sums.weights += w;
    ++sums.fired;
  }
  return sums;
}

// The degrees of hedged conclusions: the rule's degree modified in place, conclusion after conclusion.
void hedged_degrees(const SugenoPlan& plan, double* degree) {
  for (const SugenoPlan::HedgedRule& rule : plan.hedged_rules) {
    double w = degree[rule.rule];
    for (std::uint32_t k = rule.first; k < rule.first + rule.count; ++k) {
      const SugenoPlan::HedgedConclusion& conclusion = plan.hedged_conclusions[k];
      for (std::uint32_t h = conclusion.first_hedge; h < conclusion.first_hedge + conclusion.hedge_count; ++h)
        w = hedge(plan.hedges[h], w);
      degree[conclusion.slot] = w;
    }
  }
}

// Each Linear consequent once: its coefficients over the inputs (after lock-range), then its constant,
// summed as the general path sums them.
void linear_values(const SugenoPlan& plan, const double* values, double* linear) {
  for (std::size_t l = 0; l < plan.linears.size(); ++l) {
    const double* p = plan.coefficients.data() + plan.linears[l].first_coefficient;
    const std::uint32_t n = plan.linears[l].coefficient_count;
    double result = 0.0;
    for (std::uint32_t i = 0; i + 1 < n; ++i) result += p[i] * values[i];
    linear[l] = result + p[n - 1];
  }
}

}  // namespace

bool make_sugeno_plan(const ControllerData& d, SugenoPlan& plan) {
  plan = SugenoPlan{};
  const bool fits = d.rules.size() <= SugenoPlan::kMaxDegrees && d.slot_count <= SugenoPlan::kMaxSlots;
  if (!fits || d.outputs.empty() || !make_antecedent_plan(d, plan.antecedents) || !add_outputs(d, plan)) {
    plan = SugenoPlan{};
    return false;
  }
  add_runs(plan);
  plan.slot_count = d.slot_count;
  plan.degree_count = static_cast<std::uint32_t>(d.rules.size() + plan.hedged_conclusions.size());
  for (std::size_t c = 0; c < plan.conclusion_kinds.size(); ++c)
    if (plan.conclusion_kinds[c] == Consequent::Function)
      plan.program_depth = std::max(plan.program_depth,
                                    static_cast<std::uint32_t>(d.programs[plan.conclusion_index[c]].stack_depth));
  plan.reads_previous = d.reads_outputs;
  for (const SugenoPlan::Output& output : plan.outputs) plan.reads_previous = plan.reads_previous || output.lock_previous;
  for (std::size_t c = 0; c < plan.conclusion_kinds.size(); ++c) {
    SugenoPlan::RowTerm term{plan.conclusion_rules[c], plan.conclusion_degrees[c], 0, 0, plan.conclusion_values[c]};
    if (plan.conclusion_kinds[c] == Consequent::Linear) {
      const SugenoPlan::Linear& linear = plan.linears[plan.conclusion_index[c]];
      term.first_coefficient = linear.first_coefficient, term.coefficient_count = linear.coefficient_count;
    }
    plan.row_terms.push_back(term);
  }
  return true;
}

void make_additive_plan(const FastPlan& fast, SugenoPlan& plan) {
  plan = SugenoPlan{};
  plan.antecedents = fast;
  plan.additive = true;
  add_runs(plan);
  plan.degree_count = static_cast<std::uint32_t>(fast.rules.size());
  plan.slot_count = static_cast<std::uint32_t>(1 + fast.inputs.size() + fast.outputs.size());
  for (std::uint32_t o = 0; o < fast.outputs.size(); ++o) {
    const FastPlan::Output& from = fast.outputs[o];
    SugenoPlan::Output output;
    output.minimum = from.minimum, output.maximum = from.maximum, output.default_value = from.default_value;
    output.enabled = from.enabled, output.lock_range = from.lock_range, output.lock_previous = from.lock_previous;
    output.weighted_sum = from.weighted_sum;
    output.first_conclusion = static_cast<std::uint32_t>(plan.conclusion_rules.size());
    for (std::uint32_t r = 0; r < fast.rules.size(); ++r) {
      const FastPlan::Rule& rule = fast.rules[r];
      for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
        if (fast.conclusions[c].output != o) continue;
        plan.conclusion_rules.push_back(r);
        plan.conclusion_degrees.push_back(r);
        plan.conclusion_kinds.push_back(Consequent::Constant);
        plan.conclusion_values.push_back(fast.conclusions[c].moment);
        plan.conclusion_areas.push_back(fast.conclusions[c].area);
        plan.conclusion_index.push_back(0);
      }
    }
    output.conclusion_count = static_cast<std::uint32_t>(plan.conclusion_rules.size()) - output.first_conclusion;
    plan.reads_previous = plan.reads_previous || output.lock_previous;
    plan.outputs.push_back(output);
  }
}

void evaluate_sugeno(const SugenoPlan& plan, std::span<const expression::Program> programs,
                     std::span<const double> inputs, std::span<double> outputs) noexcept {
  double mu[FastPlan::kMaxTerms];
  double slots[SugenoPlan::kMaxSlots];  // x, inputs, outputs: what Linear and Function terms read
  const std::size_t input_count = plan.antecedents.inputs.size();
  const bool numbers = fast::memberships(plan.antecedents, inputs, mu, slots + 1);
  double gated[SugenoPlan::kMaxDegrees];
  degrees(plan, mu, numbers, gated);
  if (!plan.hedged_rules.empty()) hedged_degrees(plan, gated);
  double linear[SugenoPlan::kMaxLinear];
  if (!plan.linears.empty()) linear_values(plan, slots + 1, linear);
  double* output_slots = slots + 1 + input_count;
  if (plan.has_functions)  // outputs not yet computed read their previous values, as in the general path
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) output_slots[o] = outputs[o];
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    const SugenoPlan::Output& output = plan.outputs[o];
    if (!output.enabled) continue;
    const Sums sums = !output.constants_only ? mixed_sums(plan, output, gated, linear, programs, slots)
                      : output.consecutive   ? constant_sums<true>(plan, output, gated)
                                             : constant_sums<false>(plan, output, gated);
    double result;
    if (sums.fired > 0) {
      result = output.weighted_sum ? sums.weighted : sums.weighted / sums.weights;
    } else {
      result = output.lock_previous && std::isfinite(outputs[o]) ? outputs[o] : output.default_value;
    }
    if (output.lock_range) result = fast::bound(result, output.minimum, output.maximum);
    outputs[o] = result;
    if (plan.has_functions) output_slots[o] = result;
  }
}

}  // namespace fuzzygait::fuzzy::detail
