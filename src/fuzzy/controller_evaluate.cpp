// Controller::evaluate: the hot path. Flat loops over the compiled arrays; scratch memory comes from the
// caller's Workspace. Order of work follows fuzzylite 6: inputs, rule blocks in order (rules in order,
// per the block's activation method), then outputs defuzzified in order.
#include <algorithm>
#include <cmath>

#include "compiled.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/membership.hpp"
#include "minmax_centroid.hpp"
#include "sampled_defuzzify.hpp"

namespace fuzzygait::fuzzy {
namespace {

using detail::CompiledBlock;
using detail::CompiledOutput;
using detail::CompiledRule;
using detail::CompiledTerm;
using detail::ControllerData;
using detail::Step;

double bound(double x, double minimum, double maximum) {
  if (ops::is_gt(x, maximum)) return maximum;
  if (ops::is_lt(x, minimum)) return minimum;
  return x;
}

bool compare(Comparison comparison, double a, double threshold) {
  switch (comparison) {
    case Comparison::LessThan: return ops::is_lt(a, threshold);
    case Comparison::LessThanOrEqualTo: return ops::is_le(a, threshold);
    case Comparison::EqualTo: return ops::is_eq(a, threshold);
    case Comparison::NotEqualTo: return !ops::is_eq(a, threshold);
    case Comparison::GreaterThanOrEqualTo: return ops::is_ge(a, threshold);
    case Comparison::GreaterThan: return ops::is_gt(a, threshold);
  }
  return false;
}

// One evaluation: views of the workspace regions and the steps of the algorithm.
class Evaluation {
 public:
  Evaluation(const ControllerData& d, std::vector<double>& reals, std::vector<std::uint32_t>& indices,
             std::span<double> outputs)
      : d_(d), outputs_(outputs) {
    double* r = reals.data();
    slots_ = r;
    memberships_ = slots_ + d.slot_count;
    stack_ = memberships_ + d.input_term_count;
    rule_degrees_ = stack_ + d.stack_depth;
    activated_degrees_ = rule_degrees_ + d.max_block_rules;
    samples_ = activated_degrees_ + d.activated_total;
    direct_sums_ = samples_ + 2 * d.max_resolution;
    std::uint32_t* i = indices.data();
    activated_terms_ = i;
    activated_implications_ = activated_terms_ + d.activated_total;
    counts_ = activated_implications_ + d.activated_total;
    order_ = counts_ + d.outputs.size();
  }

  void run(std::span<const double> inputs) {
    if (d_.direct) return run_direct(inputs);
    load_inputs(inputs);
    for (std::size_t o = 0; o < d_.outputs.size(); ++o) counts_[o] = 0;
    for (const auto& block : d_.blocks) activate(block);
    for (std::size_t o = 0; o < d_.outputs.size(); ++o) defuzzify(o);
  }

 private:
  void run_direct(std::span<const double> inputs) {
    load_inputs(inputs);
    const std::size_t output_count = d_.outputs.size();
    for (std::size_t o = 0; o < output_count; ++o) {
      counts_[o] = 0;
      direct_sums_[2 * o] = direct_sums_[2 * o + 1] = 0.0;
    }
    for (const auto& block : d_.blocks) {
      for (std::uint32_t r = block.first_rule; r < block.first_rule + block.rule_count; ++r) {
        const CompiledRule& rule = d_.rules[r];
        double degree = activation_degree(rule, block);
        const bool fired = degree >= ops::kEpsilon;  // ops::is_gt(degree, 0.0), as in fire()
        for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
          const auto& conclusion = d_.conclusions[c];
          for (std::uint32_t h = 0; h < conclusion.hedge_count; ++h)
            degree = hedge(d_.conclusion_hedges[conclusion.first_hedge + h], degree);
          double* sums = direct_sums_ + 2 * conclusion.output;
          sums[0] += fired ? degree * conclusion.moment : 0.0;
          sums[1] += fired ? degree * conclusion.area : 0.0;
          counts_[conclusion.output] += fired ? 1u : 0u;
        }
      }
    }
    for (std::size_t o = 0; o < output_count; ++o) {
      const CompiledOutput& output = d_.outputs[o];
      if (!output.enabled) continue;
      double result;
      if (counts_[o] > 0) {
        result = output.defuzzifier == DefuzzifierType::WeightedSum ? direct_sums_[2 * o]
                                                                     : direct_sums_[2 * o] / direct_sums_[2 * o + 1];
      } else {
        result = output.lock_previous && std::isfinite(outputs_[o]) ? outputs_[o] : output.default_value;
      }
      if (output.lock_range) result = bound(result, output.minimum, output.maximum);
      outputs_[o] = result;
    }
  }

  double term_value(const CompiledTerm& term, double x) {
    const std::span<const double> p(d_.parameters.data() + term.first_parameter, term.parameter_count);
    if (term.type == TermType::Function) {
      slots_[0] = x;
      const auto& code = d_.programs[term.program].code;
      return expression::evaluate(code, std::span<const double>(slots_, d_.slot_count));
    }
    if (term.type == TermType::Linear) {
      double result = 0.0;
      for (std::size_t i = 0; i + 1 < p.size(); ++i) result += p[i] * slots_[1 + i];
      return result + p.back();
    }
    return shape_membership(term.type, p, term.height, x);
  }

  void load_inputs(std::span<const double> inputs) {
    const std::size_t input_count = d_.inputs.size();
    for (std::size_t i = 0; i < input_count; ++i) {
      const auto& input = d_.inputs[i];
      slots_[1 + i] = input.lock_range ? bound(inputs[i], input.minimum, input.maximum) : inputs[i];
    }
    if (d_.reads_outputs)
      for (std::size_t o = 0; o < d_.outputs.size(); ++o) slots_[1 + input_count + o] = outputs_[o];
    for (std::size_t i = 0; i < input_count; ++i) {
      const auto& input = d_.inputs[i];
      const double value = slots_[1 + i];
      for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t)
        memberships_[t] = term_value(d_.terms[t], value);
    }
  }

  // The degree of an output term in the fuzzy output built so far (rules that read output variables).
  double output_term_degree(std::uint32_t o, std::uint32_t term) const {
    const CompiledOutput& output = d_.outputs[o];
    double result = 0.0;
    for (std::uint32_t k = output.first_activated; k < output.first_activated + counts_[o]; ++k) {
      if (activated_terms_[k] != term) continue;
      result = output.aggregation == SNorm::None ? result + activated_degrees_[k]
                                                 : s_norm(output.aggregation, result, activated_degrees_[k]);
    }
    return result;
  }

  double antecedent(const CompiledRule& rule, const CompiledBlock& block) {
    std::size_t top = 0;
    for (std::uint32_t s = rule.first_step; s < rule.first_step + rule.step_count; ++s) {
      const Step& step = d_.steps[s];
      switch (step.kind) {
        case Step::Kind::InputTerm: stack_[top++] = memberships_[step.index]; break;
        case Step::Kind::OutputTerm: stack_[top++] = output_term_degree(step.index, step.term); break;
        case Step::Kind::One: stack_[top++] = 1.0; break;
        case Step::Kind::Zero: stack_[top++] = 0.0; break;
        case Step::Kind::Hedge: stack_[top - 1] = hedge(step.hedge, stack_[top - 1]); break;
        case Step::Kind::And:
          stack_[top - 2] = t_norm(block.conjunction, stack_[top - 2], stack_[top - 1]);
          --top;
          break;
        case Step::Kind::Or:
          stack_[top - 2] = s_norm(block.disjunction, stack_[top - 2], stack_[top - 1]);
          --top;
          break;
      }
    }
    return top == 1 ? stack_[0] : kNaN;
  }

  double chain(const CompiledRule& rule, const CompiledBlock& block) const {
    const std::uint32_t* operand = d_.operands.data() + rule.first_operand;
    double degree = memberships_[operand[0]];
    if (rule.form == CompiledRule::Form::AndChain) {
      for (std::uint32_t k = 1; k < rule.operand_count; ++k)
        degree = t_norm(block.conjunction, degree, memberships_[operand[k]]);
    } else {
      for (std::uint32_t k = 1; k < rule.operand_count; ++k)
        degree = s_norm(block.disjunction, degree, memberships_[operand[k]]);
    }
    return degree;
  }

  double activation_degree(const CompiledRule& rule, const CompiledBlock& block) {
    return rule.weight * (rule.form == CompiledRule::Form::Steps ? antecedent(rule, block) : chain(rule, block));
  }

  // fuzzylite fires a rule only when its degree exceeds its tolerance; consequent hedges modify the
  // degree in place, so a hedge on one conclusion also reaches the conclusions after it.
  // The entry is always written and only counted when the rule fires: no unpredictable branch.
  void fire(const CompiledRule& rule, double degree, TNorm implication) {
    // ops::is_gt(degree, 0.0), which for a number or NaN is exactly degree >= kEpsilon.
    const std::uint32_t fired = degree >= ops::kEpsilon ? 1u : 0u;
    for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
      const auto& conclusion = d_.conclusions[c];
      for (std::uint32_t h = 0; h < conclusion.hedge_count; ++h)
        degree = hedge(d_.conclusion_hedges[conclusion.first_hedge + h], degree);
      const std::uint32_t k = conclusion.first_activated + counts_[conclusion.output];
      activated_degrees_[k] = degree;
      activated_terms_[k] = conclusion.term;
      activated_implications_[k] = static_cast<std::uint32_t>(implication);
      counts_[conclusion.output] += fired;
    }
  }

  void activate(const CompiledBlock& block) {
    const CompiledRule* rules = d_.rules.data() + block.first_rule;
    const std::uint32_t n = block.rule_count;
    const Activation& a = block.activation;
    switch (a.type) {
      case ActivationType::None: case ActivationType::General:
        for (std::uint32_t r = 0; r < n; ++r) fire(rules[r], activation_degree(rules[r], block), block.implication);
        return;
      case ActivationType::First: case ActivationType::Last: {
        int fired = 0;
        for (std::uint32_t i = 0; i < n; ++i) {
          const CompiledRule& rule = rules[a.type == ActivationType::First ? i : n - 1 - i];
          const double degree = activation_degree(rule, block);
          if (fired < a.number_of_rules && ops::is_gt(degree, 0.0) && ops::is_ge(degree, a.threshold)) {
            fire(rule, degree, block.implication);
            ++fired;
          }
        }
        return;
      }
      case ActivationType::Threshold:
        for (std::uint32_t r = 0; r < n; ++r) {
          const double degree = activation_degree(rules[r], block);
          if (compare(a.comparison, degree, a.threshold)) fire(rules[r], degree, block.implication);
        }
        return;
      case ActivationType::Highest: case ActivationType::Lowest: activate_ranked(block, rules); return;
      case ActivationType::Proportional: {
        double sum = 0.0;
        for (std::uint32_t r = 0; r < n; ++r) sum += rule_degrees_[r] = activation_degree(rules[r], block);
        if (sum > 0.0)
          for (std::uint32_t r = 0; r < n; ++r) fire(rules[r], rule_degrees_[r] / sum, block.implication);
        return;
      }
    }
  }

  // Highest / Lowest: all degrees first, then the n best (ties keep rule order).
  void activate_ranked(const CompiledBlock& block, const CompiledRule* rules) {
    const bool highest = block.activation.type == ActivationType::Highest;
    std::uint32_t candidates = 0;
    for (std::uint32_t r = 0; r < block.rule_count; ++r) {
      rule_degrees_[r] = activation_degree(rules[r], block);
      if (ops::is_gt(rule_degrees_[r], 0.0)) order_[candidates++] = r;
    }
    const auto better = [&](std::uint32_t x, std::uint32_t y) {
      return highest ? rule_degrees_[x] > rule_degrees_[y] : rule_degrees_[x] < rule_degrees_[y];
    };
    for (std::uint32_t i = 1; i < candidates; ++i)  // insertion sort: small, stable, no allocation
      for (std::uint32_t j = i; j > 0 && better(order_[j], order_[j - 1]); --j) std::swap(order_[j], order_[j - 1]);
    const auto limit = std::min<std::uint32_t>(candidates, static_cast<std::uint32_t>(block.activation.number_of_rules));
    for (std::uint32_t i = 0; i < limit; ++i) fire(rules[order_[i]], rule_degrees_[order_[i]], block.implication);
  }

  double weighted(const CompiledOutput& output, std::uint32_t o) {
    double sum = 0.0, weights = 0.0;
    for (std::uint32_t k = output.first_activated; k < output.first_activated + counts_[o]; ++k) {
      const double w = activated_degrees_[k];
      const CompiledTerm& term = d_.terms[output.first_term + activated_terms_[k]];
      const std::span<const double> p(d_.parameters.data() + term.first_parameter, term.parameter_count);
      const double z = term.type == TermType::Constant                 ? p[0]
                       : output.tsukamoto && is_monotonic(term.type)
                           ? tsukamoto(term.type, p, term.height, w, output.minimum, output.maximum)
                           : term_value(term, w);
      sum += w * z;
      weights += w;
    }
    return output.defuzzifier == DefuzzifierType::WeightedSum ? sum : sum / weights;
  }

  double additive(const CompiledOutput& output, std::uint32_t o) const {
    double moment = 0.0, area = 0.0;
    for (std::uint32_t k = output.first_activated; k < output.first_activated + counts_[o]; ++k) {
      const double w = activated_degrees_[k];
      const double* sums = d_.sums.data() + output.first_sum + 2 * activated_terms_[k];
      area += w * sums[0];
      moment += w * sums[1];
    }
    return moment / area;
  }

  double sampled(const CompiledOutput& output, std::uint32_t o) {
    const std::uint32_t n = output.resolution;
    double* aggregate = samples_;
    double* implied = samples_ + d_.max_resolution;
    std::fill(aggregate, aggregate + n, 0.0);
    const double* x = d_.positions.data() + output.first_position;
    std::uint32_t lowest = n, highest = 0;  // the samples any term touched
    for (std::uint32_t k = output.first_activated; k < output.first_activated + counts_[o]; ++k) {
      const std::uint32_t t = activated_terms_[k];
      const double* row = d_.tables.data() + output.table + std::size_t{t} * n;
      const CompiledTerm& term = d_.terms[output.first_term + t];
      std::uint32_t begin = 0, end = n;
      const double degree = activated_degrees_[k];
      // A degree outside [0, 1] (NaN after a hedge, above 1 after an unbounded sum) can make T(0, w)
      // nonzero (BoundedDifference, NaN propagation), so such a term gets the whole range.
      if (output.skip_zeros && degree >= 0.0 && degree <= 1.0) {
        begin = d_.supports[output.first_support + 2 * t];
        end = d_.supports[output.first_support + 2 * t + 1];
      } else if (term.type == TermType::Function || term.type == TermType::Linear) {
        for (std::uint32_t i = 0; i < n; ++i) implied[i] = term_value(term, x[i]);
        row = implied;
      }
      sampled::implicate_aggregate(static_cast<TNorm>(activated_implications_[k]), output.aggregation, row, degree,
                                   aggregate, implied, begin, end, output.skip_zeros);
      lowest = std::min(lowest, begin);
      highest = std::max(highest, end);
    }
    if (output.defuzzifier == DefuzzifierType::Centroid) {
      // Samples no term touched are zero and add nothing to either sum.
      if (lowest >= highest) return kNaN;
      return sampled::centroid(aggregate, x, lowest, highest);
    }
    return sampled::defuzzify(output.defuzzifier, aggregate, n, output.minimum, output.maximum);
  }

  double minmax(const CompiledOutput& output, std::uint32_t o) const {
    detail::ImpliedTerm implied[detail::kMaxMinMaxActivated];
    std::uint32_t n = 0;
    for (std::uint32_t k = output.first_activated; k < output.first_activated + counts_[o]; ++k) {
      const CompiledTerm& term = d_.terms[output.first_term + activated_terms_[k]];
      implied[n++] = {term.type, d_.parameters.data() + term.first_parameter, term.height, activated_degrees_[k],
                      static_cast<TNorm>(activated_implications_[k])};
    }
    return detail::minmax_centroid(implied, n, output.minimum, output.maximum);
  }

  void defuzzify(std::size_t index) {
    const CompiledOutput& output = d_.outputs[index];
    if (!output.enabled) return;
    const auto o = static_cast<std::uint32_t>(index);
    const double previous = outputs_[index];
    double result = kNaN;
    if (counts_[o] > 0) {
      switch (output.method) {
        case OutputMethod::Weighted: result = weighted(output, o); break;
        case OutputMethod::Sampled: result = sampled(output, o); break;
        case OutputMethod::SampledAdditive: case OutputMethod::ExactAdditive: result = additive(output, o); break;
        case OutputMethod::ExactMinMax: result = minmax(output, o); break;
      }
    } else {
      result = output.lock_previous && std::isfinite(previous) ? previous : output.default_value;
    }
    if (output.lock_range) result = bound(result, output.minimum, output.maximum);
    outputs_[index] = result;
    if (d_.reads_outputs) slots_[1 + d_.inputs.size() + index] = result;
  }

  const ControllerData& d_;
  std::span<double> outputs_;
  double* slots_ = nullptr;
  double* memberships_ = nullptr;
  double* stack_ = nullptr;
  double* rule_degrees_ = nullptr;
  double* activated_degrees_ = nullptr;
  double* samples_ = nullptr;
  double* direct_sums_ = nullptr;
  std::uint32_t* activated_terms_ = nullptr;
  std::uint32_t* activated_implications_ = nullptr;
  std::uint32_t* counts_ = nullptr;
  std::uint32_t* order_ = nullptr;
};

}  // namespace

void Controller::evaluate(std::span<const double> inputs, std::span<double> outputs, Workspace& ws) const noexcept {
  const ControllerData& d = *data_;
  if (inputs.size() != d.inputs.size() || outputs.size() != d.outputs.size() || ws.reals_.size() != d.real_count() ||
      ws.indices_.size() != d.index_count()) {
    std::fill(outputs.begin(), outputs.end(), kNaN);
    return;
  }
  if (d.sugeno) return detail::evaluate_sugeno(d.sugeno_plan, d.programs, inputs, outputs);
  if (d.fast) return detail::evaluate_fast(d.fast_plan, inputs, outputs);
  Evaluation(d, ws.reals_, ws.indices_, outputs).run(inputs);
}

}  // namespace fuzzygait::fuzzy
