// The flat fast path (fast_path.hpp): selection at build time and the evaluation loop.
#include "fast_path.hpp"

#include <cmath>

#include "compiled.hpp"
#include "fast_shapes.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail {
namespace {

bool is_shape(TermType type) {
  return type != TermType::Function && type != TermType::Linear && type != TermType::Discrete;
}

void add_reciprocals(FastPlan::Term& term) {
  const double* p = term.p;
  switch (term.type) {
    case TermType::Triangle:  // infinite outer vertices (shoulders) through shape_membership
      if (std::isfinite(p[0]) && std::isfinite(p[2])) term.shape = FastPlan::Shape::Triangle;
      term.rise = 1.0 / (p[1] - p[0]), term.fall = 1.0 / (p[2] - p[1]);
      break;
    case TermType::Ramp:
      // shapes::ramp: 0 everywhere when start == end (within the tolerance), else rising or falling.
      if (!ops::is_eq(p[0], p[1])) term.shape = shapes::lt(p[0], p[1]) ? FastPlan::Shape::RampUp : FastPlan::Shape::RampDown;
      term.rise = 1.0 / (p[1] - p[0]), term.fall = 1.0 / (p[0] - p[1]);
      break;
    case TermType::Trapezoid:
      if (std::isfinite(p[0]) && std::isfinite(p[3])) term.shape = FastPlan::Shape::Trapezoid;
      term.rise = 1.0 / (p[1] - p[0]), term.fall = 1.0 / (p[3] - p[2]);
      break;
    default: break;
  }
}

bool add_terms(const ControllerData& d, FastPlan& plan) {
  if (d.input_term_count > FastPlan::kMaxTerms) return false;
  for (std::uint32_t t = 0; t < d.input_term_count; ++t) {
    const CompiledTerm& term = d.terms[t];
    if (!is_shape(term.type) || term.parameter_count > 4) return false;
    FastPlan::Term fast;
    fast.type = term.type;
    fast.height = term.height;
    fast.parameter_count = term.parameter_count;
    for (std::uint32_t k = 0; k < term.parameter_count; ++k) fast.p[k] = d.parameters[term.first_parameter + k];
    add_reciprocals(fast);
    plan.terms.push_back(fast);
  }
  for (const auto& input : d.inputs) {
    FastPlan::Input fast{input.minimum, input.maximum, input.lock_range, input.first_term, input.term_count,
                         static_cast<std::uint32_t>(plan.groups.size()), 0, false, true};
    for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t) {
      const FastPlan::Shape shape = plan.terms[t].shape;
      const bool unit = plan.terms[t].height == 1.0;
      if (t == input.first_term || plan.groups.back().shape != shape || plan.groups.back().unit_height != unit)
        plan.groups.push_back({shape, unit, t, 0});
      ++plan.groups.back().term_count;
    }
    fast.group_count = static_cast<std::uint32_t>(plan.groups.size()) - fast.first_group;
    for (std::uint32_t g = fast.first_group; g < fast.first_group + fast.group_count; ++g)
      fast.columnar = fast.columnar || plan.groups[g].term_count > 1;
    for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t) {
      const FastPlan::Term& term = plan.terms[t];
      bool finite = term.shape != FastPlan::Shape::Other && std::isfinite(term.height) && std::isfinite(term.rise) &&
                    std::isfinite(term.fall);
      for (std::uint32_t k = 0; k < term.parameter_count; ++k) finite = finite && std::isfinite(term.p[k]);
      fast.nan_free = fast.nan_free && finite;
    }
    plan.inputs.push_back(fast);
  }
  auto& columns = plan.columns;
  for (const FastPlan::Term& term : plan.terms) {
    columns.a.push_back(term.p[0]), columns.b.push_back(term.p[1]);
    columns.c.push_back(term.p[2]), columns.d.push_back(term.p[3]);
    columns.rise.push_back(term.rise), columns.fall.push_back(term.fall), columns.height.push_back(term.height);
  }
  return true;
}

// One proposition's steps from `s`: an input term or `any`, then its hedges. Returns its membership slot
// (a derived one when hedged or `any`), or kNoBase when the steps are something else.
std::uint32_t read_operand(const ControllerData& d, const CompiledRule& rule, std::uint32_t& s, FastPlan& plan) {
  const std::uint32_t end = rule.first_step + rule.step_count;
  if (s >= end) return FastPlan::kNoBase;
  const Step& first = d.steps[s];
  if (first.kind != Step::Kind::InputTerm && first.kind != Step::Kind::One) return FastPlan::kNoBase;
  FastPlan::Derived derived;
  derived.base = first.kind == Step::Kind::InputTerm ? first.index : FastPlan::kNoBase;
  derived.first_hedge = static_cast<std::uint32_t>(plan.hedges.size());
  for (++s; s < end && d.steps[s].kind == Step::Kind::Hedge; ++s) plan.hedges.push_back(d.steps[s].hedge);
  derived.hedge_count = static_cast<std::uint32_t>(plan.hedges.size()) - derived.first_hedge;
  if (first.kind == Step::Kind::InputTerm && derived.hedge_count == 0) return first.index;
  plan.derived.push_back(derived);
  return d.input_term_count + static_cast<std::uint32_t>(plan.derived.size() - 1);
}

// A left-deep chain `p p op p op ...` of propositions, all with the same operator.
bool add_operands(const ControllerData& d, const CompiledRule& rule, FastPlan& plan, FastPlan::Rule& fast) {
  std::uint32_t s = rule.first_step;
  const std::uint32_t end = rule.first_step + rule.step_count;
  fast.first_operand = static_cast<std::uint32_t>(plan.operands.size());
  fast.op = FastPlan::Op::Single;
  for (bool first = true; first || s < end; first = false) {
    const std::uint32_t slot = read_operand(d, rule, s, plan);
    if (slot == FastPlan::kNoBase) return false;
    plan.operands.push_back(slot);
    if (first) continue;
    if (s >= end || (d.steps[s].kind != Step::Kind::And && d.steps[s].kind != Step::Kind::Or)) return false;
    const auto op = d.steps[s++].kind == Step::Kind::And ? FastPlan::Op::And : FastPlan::Op::Or;
    if (fast.op != FastPlan::Op::Single && fast.op != op) return false;
    fast.op = op;
  }
  fast.operand_count = static_cast<std::uint32_t>(plan.operands.size()) - fast.first_operand;
  return d.input_term_count + plan.derived.size() <= FastPlan::kMaxTerms;
}

bool add_rules(const ControllerData& d, FastPlan& plan, bool with_conclusions) {
  for (const auto& block : d.blocks) {
    if (block.activation.type != ActivationType::None && block.activation.type != ActivationType::General) return false;
    for (std::uint32_t r = block.first_rule; r < block.first_rule + block.rule_count; ++r) {
      const CompiledRule& rule = d.rules[r];
      FastPlan::Rule fast;
      if (!add_operands(d, rule, plan, fast)) return false;
      fast.conjunction = block.conjunction;
      fast.disjunction = block.disjunction;
      fast.weight = rule.weight;
      fast.first_conclusion = static_cast<std::uint32_t>(plan.conclusions.size());
      fast.conclusion_count = rule.conclusion_count;
      if (!with_conclusions) {
        plan.rules.push_back(fast);
        continue;
      }
      for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
        const Conclusion& conclusion = d.conclusions[c];
        if (conclusion.hedge_count != 0) return false;
        plan.conclusions.push_back({conclusion.output, conclusion.moment, conclusion.area});
      }
      if (fast.conclusion_count == 1) fast.moment = plan.conclusions.back().moment, fast.area = plan.conclusions.back().area;
      plan.rules.push_back(fast);
    }
  }
  return true;
}

using fast::bound;

FUZZYGAIT_HOT_INLINE double degree_of(const FastPlan::Rule& rule, const std::uint32_t* operand, const double* mu) {
  double degree = mu[operand[0]];
  if (rule.op == FastPlan::Op::And) {
    for (std::uint32_t k = 1; k < rule.operand_count; ++k) degree = t_norm(rule.conjunction, degree, mu[operand[k]]);
  } else if (rule.op == FastPlan::Op::Or) {
    for (std::uint32_t k = 1; k < rule.operand_count; ++k) degree = s_norm(rule.disjunction, degree, mu[operand[k]]);
  }
  return rule.weight * degree;
}

// Several outputs or conclusions: each fired conclusion adds into its output's sums, in firing order.
void add_conclusions(const FastPlan& plan, const double* mu, double* sums, std::uint32_t* counts) {
  const std::uint32_t* operands = plan.operands.data();
  const FastPlan::Conclusion* conclusions = plan.conclusions.data();
  for (const FastPlan::Rule& rule : plan.rules) {
    const double degree = degree_of(rule, operands + rule.first_operand, mu);
    const bool fired = degree >= ops::kEpsilon;  // ops::is_gt(degree, 0.0): fuzzylite's activation threshold
    const double gate = fired ? degree : 0.0;   // see evaluate_fast
    for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
      const FastPlan::Conclusion& conclusion = conclusions[c];
      double* sum = sums + 2 * conclusion.output;
      sum[0] += gate * conclusion.moment;
      sum[1] += gate * conclusion.area;
      counts[conclusion.output] += static_cast<std::uint32_t>(fired);
    }
  }
}

// The outputs from their sums: as the general path's direct evaluation does (default, lock-previous, range).
void finish(const FastPlan& plan, const double* sums, const std::uint32_t* counts, std::span<double> outputs) {
  for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
    const FastPlan::Output& output = plan.outputs[o];
    if (!output.enabled) continue;
    double result;
    if (counts[o] > 0) {
      result = output.weighted_sum ? sums[2 * o] : sums[2 * o] / sums[2 * o + 1];
    } else {
      result = output.lock_previous && std::isfinite(outputs[o]) ? outputs[o] : output.default_value;
    }
    if (output.lock_range) result = bound(result, output.minimum, output.maximum);
    outputs[o] = result;
  }
}

}  // namespace

bool make_fast_plan(const ControllerData& d, FastPlan& plan) {
  plan = FastPlan{};
  if (!d.direct || d.outputs.size() > FastPlan::kMaxOutputs) return false;
  if (!add_terms(d, plan) || !add_rules(d, plan, true)) {
    plan = FastPlan{};
    return false;
  }
  for (const auto& output : d.outputs)
    plan.outputs.push_back({output.minimum, output.maximum, output.default_value, output.enabled, output.lock_range,
                            output.lock_previous, output.defuzzifier == DefuzzifierType::WeightedSum});
  plan.single_output = plan.outputs.size() == 1;
  for (const auto& rule : plan.rules) plan.single_output = plan.single_output && rule.conclusion_count == 1;
  return true;
}

bool make_antecedent_plan(const ControllerData& d, FastPlan& plan) {
  plan = FastPlan{};
  if (add_terms(d, plan) && add_rules(d, plan, false)) return true;
  plan = FastPlan{};
  return false;
}

void evaluate_fast(const FastPlan& plan, std::span<const double> inputs, std::span<double> outputs) noexcept {
  double mu[FastPlan::kMaxTerms];
  fast::memberships(plan, inputs, mu, nullptr);
  // Zeroed whole by a loop of constant length: a few stores, where a loop over the outputs compiles to a
  // ladder of branches and a larger array to a slow `rep stos`.
  double sums[2 * FastPlan::kMaxOutputs];
  std::uint32_t counts[FastPlan::kMaxOutputs];
  for (std::uint32_t o = 0; o < FastPlan::kMaxOutputs; ++o) {
    sums[2 * o] = sums[2 * o + 1] = 0.0;
    counts[o] = 0;
  }
  const std::uint32_t* operands = plan.operands.data();
  if (plan.single_output) {
    double moment = 0.0, area = 0.0;
    std::uint32_t fired_count = 0;
    for (const FastPlan::Rule& rule : plan.rules) {
      const double degree = degree_of(rule, operands + rule.first_operand, mu);
      const bool fired = degree >= ops::kEpsilon;  // ops::is_gt(degree, 0.0): fuzzylite's activation threshold
      // Gated by a select, not a branch (which firing pattern a random input gives is unpredictable);
      // an unfired rule adds exactly 0 (its moment and area are finite), as in the general path.
      const double gate = fired ? degree : 0.0;
      moment += gate * rule.moment;
      area += gate * rule.area;
      fired_count += static_cast<std::uint32_t>(fired);
    }
    sums[0] = moment, sums[1] = area, counts[0] = fired_count;
  } else {
    add_conclusions(plan, mu, sums, counts);
  }
  finish(plan, sums, counts, outputs);
}

}  // namespace fuzzygait::fuzzy::detail
