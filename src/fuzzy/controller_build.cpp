// Controller::build: validates the description once and lays it out as flat arrays (compiled.hpp).
#include <algorithm>
#include <cmath>

#include "compiled.hpp"
#include "formula_slots.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/fuzzy/membership.hpp"
#include "minmax_centroid.hpp"
#include "term_integrals.hpp"

namespace fuzzygait::fuzzy {
namespace {

using detail::CompiledTerm;
using detail::ControllerData;
using detail::Step;

std::uint32_t u32(std::size_t n) { return static_cast<std::uint32_t>(n); }

bool is_dynamic(TermType type) { return type == TermType::Function || type == TermType::Linear; }

class Builder {
 public:
  Builder(const Engine& engine, BuildOptions options) : engine_(engine), options_(options) {}

  std::shared_ptr<ControllerData> run() {
    data_ = std::make_shared<ControllerData>();
    data_->slot_count = u32(formula_slot_count(engine_));
    add_inputs();
    add_output_terms();
    add_rules();
    for (std::size_t o = 0; o < engine_.outputs.size(); ++o) choose_method(o);
    decide_direct();
    data_->sugeno = options_.fast_path && detail::make_sugeno_plan(*data_, data_->sugeno_plan);
    data_->fast = options_.fast_path && !data_->sugeno && detail::make_fast_plan(*data_, data_->fast_plan);
    if (data_->fast) detail::make_additive_plan(data_->fast_plan, data_->additive_plan);
    return data_;
  }

 private:
  std::uint32_t add_term(const Term& term) {
    CompiledTerm compiled;
    compiled.type = term.type;
    compiled.height = term.height;
    compiled.first_parameter = u32(data_->parameters.size());
    compiled.parameter_count = u32(term.parameters.size());
    data_->parameters.insert(data_->parameters.end(), term.parameters.begin(), term.parameters.end());
    if (term.type == TermType::Function) {
      std::vector<expression::ParseError> errors;  // check_engine already proved the formula compiles
      auto program = expression::compile(term.formula, formula_resolver(engine_), errors);
      compiled.program = u32(data_->programs.size());
      if (program)
        for (const auto& instruction : program->code)
          if (instruction.op == expression::Op::Variable && instruction.slot > engine_.inputs.size())
            data_->reads_outputs = true;
      data_->programs.push_back(program ? std::move(*program) : expression::Program{});
    }
    data_->terms.push_back(compiled);
    return u32(data_->terms.size() - 1);
  }

  void add_inputs() {
    for (const auto& input : engine_.inputs) {
      data_->input_names.push_back(input.name);
      detail::CompiledInput compiled;
      compiled.minimum = input.minimum;
      compiled.maximum = input.maximum;
      compiled.lock_range = input.lock_range;
      compiled.first_term = u32(data_->terms.size());
      compiled.term_count = u32(input.terms.size());
      for (const auto& term : input.terms) add_term(term);
      data_->inputs.push_back(compiled);
    }
    data_->input_term_count = u32(data_->terms.size());
  }

  void add_output_terms() {
    for (const auto& output : engine_.outputs) {
      data_->output_names.push_back(output.name);
      detail::CompiledOutput compiled;
      compiled.minimum = output.minimum;
      compiled.maximum = output.maximum;
      compiled.default_value = output.default_value;
      compiled.enabled = output.enabled;
      compiled.lock_range = output.lock_range;
      compiled.lock_previous = output.lock_previous;
      compiled.aggregation = output.aggregation;
      compiled.defuzzifier = output.defuzzifier.type;
      compiled.resolution = output.defuzzifier.is_integral() ? u32(output.defuzzifier.resolution) : 0;
      compiled.tsukamoto = output.defuzzifier.weighted_type != WeightedType::TakagiSugeno;
      compiled.first_term = u32(data_->terms.size());
      compiled.term_count = u32(output.terms.size());
      for (const auto& term : output.terms) {
        add_term(term);
        compiled.has_dynamic_terms = compiled.has_dynamic_terms || is_dynamic(term.type);
      }
      data_->outputs.push_back(compiled);
    }
  }

  // Steps for one proposition: fuzzylite gives 0 for a disabled variable, 1 for `any`, else the term's
  // degree, then applies the hedges from last to first.
  void add_proposition(const Proposition& p, long& depth, long& max_depth) {
    const bool any = !p.hedges.empty() && p.hedges.back() == Hedge::Any;
    const Variable* variable = nullptr;
    Step step;
    if (const auto i = engine_.input_index(p.variable)) {
      variable = &engine_.inputs[*i];
      if (!any) {
        step.kind = Step::Kind::InputTerm;
        step.index = data_->inputs[*i].first_term + u32(*variable->term_index(p.term));
      }
    } else {
      const std::size_t o = *engine_.output_index(p.variable);
      variable = &engine_.outputs[o];
      if (!any) {
        step.kind = Step::Kind::OutputTerm;
        step.index = u32(o);
        step.term = u32(*variable->term_index(p.term));
      }
    }
    if (any) step.kind = Step::Kind::One;
    if (!variable->enabled) step.kind = Step::Kind::Zero;
    data_->steps.push_back(step);
    max_depth = std::max(max_depth, ++depth);
    if (step.kind == Step::Kind::Zero) return;
    const std::size_t last = any ? p.hedges.size() - 1 : p.hedges.size();
    for (std::size_t h = last; h-- > 0;) {
      Step hedge_step;
      hedge_step.kind = Step::Kind::Hedge;
      hedge_step.hedge = p.hedges[h];
      data_->steps.push_back(hedge_step);
    }
  }

  void add_rule(const Rule& rule, long& max_depth) {
    detail::CompiledRule compiled;
    compiled.weight = rule.weight;
    compiled.first_step = u32(data_->steps.size());
    long depth = 0;
    for (const auto& token : rule.antecedent) {
      if (token.kind == AntecedentToken::Kind::Proposition) {
        add_proposition(token.proposition, depth, max_depth);
      } else {
        Step step;
        step.kind = token.kind == AntecedentToken::Kind::And ? Step::Kind::And : Step::Kind::Or;
        data_->steps.push_back(step);
        --depth;
      }
    }
    compiled.step_count = u32(data_->steps.size()) - compiled.first_step;
    classify_chain(compiled);
    compiled.first_conclusion = u32(data_->conclusions.size());
    for (const auto& c : rule.consequent) {
      const std::size_t o = *engine_.output_index(c.variable);
      if (!engine_.outputs[o].enabled) continue;  // fuzzylite skips disabled outputs, hedges included
      detail::Conclusion conclusion;
      conclusion.output = u32(o);
      conclusion.term = u32(*engine_.outputs[o].term_index(c.term));
      conclusion.first_hedge = u32(data_->conclusion_hedges.size());
      for (std::size_t h = c.hedges.size(); h-- > 0;) data_->conclusion_hedges.push_back(c.hedges[h]);
      conclusion.hedge_count = u32(c.hedges.size());
      data_->conclusions.push_back(conclusion);
      data_->outputs[o].activated_capacity += 1;
    }
    compiled.conclusion_count = u32(data_->conclusions.size()) - compiled.first_conclusion;
    data_->rules.push_back(compiled);
  }

  // A left-deep chain `p p op p op ...` of input propositions without hedges, all with the same operator.
  void classify_chain(detail::CompiledRule& rule) {
    using Kind = Step::Kind;
    const Step* steps = data_->steps.data() + rule.first_step;
    const std::uint32_t n = rule.step_count;
    if (n == 0 || steps[0].kind != Kind::InputTerm) return;
    Kind op = Kind::Zero;
    std::vector<std::uint32_t> operands{steps[0].index};
    for (std::uint32_t i = 1; i < n; i += 2) {
      if (i + 1 >= n || steps[i].kind != Kind::InputTerm) return;
      const Kind next = steps[i + 1].kind;
      if ((next != Kind::And && next != Kind::Or) || (op != Kind::Zero && next != op)) return;
      op = next;
      operands.push_back(steps[i].index);
    }
    rule.form = op == Kind::Zero ? detail::CompiledRule::Form::Single
                : op == Kind::And ? detail::CompiledRule::Form::AndChain
                                  : detail::CompiledRule::Form::OrChain;
    rule.first_operand = u32(data_->operands.size());
    rule.operand_count = u32(operands.size());
    data_->operands.insert(data_->operands.end(), operands.begin(), operands.end());
  }

  void add_rules() {
    long max_depth = 0;
    for (const auto& block : engine_.rule_blocks) {
      if (!block.enabled) continue;
      detail::CompiledBlock compiled;
      compiled.conjunction = block.conjunction;
      compiled.disjunction = block.disjunction;
      compiled.implication = block.implication;
      compiled.activation = block.activation;
      compiled.first_rule = u32(data_->rules.size());
      for (const auto& rule : block.rules) {
        add_rule(rule, max_depth);
        for (std::size_t c = data_->rules.back().first_conclusion; c < data_->conclusions.size(); ++c)
          if (block.implication != TNorm::AlgebraicProduct) non_product_outputs_.push_back(data_->conclusions[c].output);
        for (std::size_t c = data_->rules.back().first_conclusion; c < data_->conclusions.size(); ++c)
          if (block.implication != TNorm::AlgebraicProduct && block.implication != TNorm::Minimum)
            non_minmax_outputs_.push_back(data_->conclusions[c].output);
      }
      compiled.rule_count = u32(data_->rules.size()) - compiled.first_rule;
      data_->max_block_rules = std::max(data_->max_block_rules, compiled.rule_count);
      data_->blocks.push_back(compiled);
    }
    data_->stack_depth = u32(std::max(max_depth, 1L));
    std::uint32_t offset = 0;
    for (auto& output : data_->outputs) {
      output.first_activated = offset;
      offset += output.activated_capacity;
    }
    data_->activated_total = offset;
    for (auto& conclusion : data_->conclusions) conclusion.first_activated = data_->outputs[conclusion.output].first_activated;
  }

  void choose_method(std::size_t o) {
    auto& output = data_->outputs[o];
    const OutputVariable& source = engine_.outputs[o];
    if (!source.defuzzifier.is_integral()) {
      output.method = OutputMethod::Weighted;
      return;
    }
    const bool product_only =
        std::find(non_product_outputs_.begin(), non_product_outputs_.end(), u32(o)) == non_product_outputs_.end();
    const bool additive = source.defuzzifier.type == DefuzzifierType::Centroid &&
                          source.aggregation == SNorm::UnboundedSum && product_only && !output.has_dynamic_terms;
    if (additive) {
      output.method = options_.exact ? OutputMethod::ExactAdditive : OutputMethod::SampledAdditive;
      add_sums(output, source);
    } else if (options_.exact && minmax_exact(o, output, source)) {
      output.method = OutputMethod::ExactMinMax;
    } else {
      output.method = OutputMethod::Sampled;
      add_table(output, source);
      data_->max_resolution = std::max(data_->max_resolution, output.resolution);
    }
  }

  // Centroid of Minimum/AlgebraicProduct implication and Maximum aggregation over piecewise linear terms.
  bool minmax_exact(std::size_t o, const detail::CompiledOutput& output, const OutputVariable& source) const {
    if (source.defuzzifier.type != DefuzzifierType::Centroid || source.aggregation != SNorm::Maximum) return false;
    if (output.activated_capacity > detail::kMaxMinMaxActivated) return false;
    if (std::find(non_minmax_outputs_.begin(), non_minmax_outputs_.end(), u32(o)) != non_minmax_outputs_.end())
      return false;
    return std::all_of(source.terms.begin(), source.terms.end(), detail::is_piecewise_linear);
  }

  void decide_direct() {
    bool direct = true;
    for (const auto& block : data_->blocks)
      direct = direct && (block.activation.type == ActivationType::None || block.activation.type == ActivationType::General);
    for (const auto& step : data_->steps) direct = direct && step.kind != Step::Kind::OutputTerm;
    for (auto& conclusion : data_->conclusions) {
      const auto& output = data_->outputs[conclusion.output];
      if (output.method == OutputMethod::ExactAdditive || output.method == OutputMethod::SampledAdditive) {
        conclusion.area = data_->sums[output.first_sum + 2 * conclusion.term];
        conclusion.moment = data_->sums[output.first_sum + 2 * conclusion.term + 1];
      } else if (output.method == OutputMethod::Weighted &&
                 data_->terms[output.first_term + conclusion.term].type == TermType::Constant) {
        conclusion.area = 1.0;
        conclusion.moment = data_->parameters[data_->terms[output.first_term + conclusion.term].first_parameter];
      } else {
        direct = false;
      }
    }
    data_->direct = direct;
  }

  double sample_x(const detail::CompiledOutput& output, std::uint32_t k) const {
    const double dx = (output.maximum - output.minimum) / output.resolution;
    return output.minimum + (k + 0.5) * dx;  // fuzzylite samples the midpoints
  }

  void add_table(detail::CompiledOutput& output, const OutputVariable& source) {
    output.table = u32(data_->tables.size());
    output.first_support = u32(data_->supports.size());
    output.first_position = u32(data_->positions.size());
    for (std::uint32_t k = 0; k < output.resolution; ++k) data_->positions.push_back(sample_x(output, k));
    bool within_unit = true;
    for (const auto& term : source.terms) {
      std::uint32_t begin = output.resolution, end = 0;
      for (std::uint32_t k = 0; k < output.resolution; ++k) {
        const double mu = is_dynamic(term.type) ? kNaN : shape_membership(term, sample_x(output, k));
        data_->tables.push_back(mu);
        if (!(mu >= 0.0 && mu <= 1.0)) within_unit = false;
        if (mu != 0.0) {
          begin = std::min(begin, k);
          end = k + 1;
        }
      }
      if (is_dynamic(term.type)) begin = 0, end = output.resolution;
      if (begin > end) begin = end = 0;
      data_->supports.push_back(begin);
      data_->supports.push_back(end);
    }
    output.skip_zeros = within_unit && !output.has_dynamic_terms;
  }

  void add_sums(detail::CompiledOutput& output, const OutputVariable& source) {
    output.first_sum = u32(data_->sums.size());
    for (const auto& term : source.terms) {
      Moments m;
      if (output.method == OutputMethod::ExactAdditive) {
        m = term_moments(term, output.minimum, output.maximum);
      } else {
        for (std::uint32_t k = 0; k < output.resolution; ++k) {
          const double x = sample_x(output, k);
          const double mu = shape_membership(term, x);
          m.area += mu;
          m.moment += mu * x;
        }
      }
      data_->sums.push_back(m.area);
      data_->sums.push_back(m.moment);
    }
  }

  const Engine& engine_;
  BuildOptions options_;
  std::shared_ptr<ControllerData> data_;
  std::vector<std::uint32_t> non_product_outputs_;
  std::vector<std::uint32_t> non_minmax_outputs_;  // implied by a block whose implication is neither
};

}  // namespace

Result<Controller> Controller::build(const Engine& engine, BuildOptions options) {
  Diagnostics problems = check_engine(engine, "");
  if (!problems.empty()) return problems;
  return Controller(Builder(engine, options).run());
}

Controller::Controller(std::shared_ptr<const detail::ControllerData> data) : data_(std::move(data)) {}

std::size_t Controller::input_count() const { return data_->inputs.size(); }
std::size_t Controller::output_count() const { return data_->outputs.size(); }

std::optional<std::size_t> Controller::input_index(std::string_view name) const {
  for (std::size_t i = 0; i < data_->input_names.size(); ++i)
    if (data_->input_names[i] == name) return i;
  return std::nullopt;
}
std::optional<std::size_t> Controller::output_index(std::string_view name) const {
  for (std::size_t i = 0; i < data_->output_names.size(); ++i)
    if (data_->output_names[i] == name) return i;
  return std::nullopt;
}

Controller::Workspace Controller::make_workspace() const {
  Workspace ws;
  ws.reals_.assign(data_->real_count(), 0.0);
  ws.indices_.assign(data_->index_count(), 0);
  return ws;
}

bool Controller::exact() const {
  for (std::size_t o = 0; o < data_->outputs.size(); ++o)
    if (!has_exact_form(o)) return false;
  return true;
}
bool Controller::has_exact_form(std::size_t output) const {
  const auto method = data_->outputs[output].method;
  return method == OutputMethod::Weighted || method == OutputMethod::ExactAdditive || method == OutputMethod::ExactMinMax;
}
OutputMethod Controller::output_method(std::size_t output) const { return data_->outputs[output].method; }
bool Controller::uses_fast_path() const { return data_->fast || data_->sugeno; }
bool Controller::uses_sugeno_path() const { return data_->sugeno; }

}  // namespace fuzzygait::fuzzy
