// The general path as standalone C99 (c_general.hpp): engines off the flat paths, such as min/max Mamdani
// controllers with sampled defuzzifiers, written out as controller_evaluate.cpp evaluates them. Every rule
// fires in order (General activation), so each conclusion adds to its output as it fires, in the order the
// engine's activated list holds; the sampled outputs' term tables, supports and sample positions become
// static arrays.
#include "c_general.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "c_pieces.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail {
namespace {

std::string str(std::size_t n) { return std::to_string(n); }

// Numbers as the items of a C initializer ("0.0" for none: C has no empty initializer).
std::string list(const double* values, std::size_t count) {
  if (count == 0) return "0.0";
  std::string text;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text += ", ";
    text += c_number(values[i]);
  }
  return text;
}

bool input_shape(TermType type) { return type != TermType::Function && type != TermType::Linear; }

class GeneralWriter {
 public:
  GeneralWriter(const Engine& engine, const ControllerData& d, bool single_precision)
      : engine_(engine), d_(d), single_precision_(single_precision), uses_slots_(uses_slots(d)) {}

  std::string run() {
    std::string s;
    for (const Step& step : d_.steps)
      if (step.kind == Step::Kind::OutputTerm) read_terms_.insert({step.index, step.term});
    declarations(s);
    inputs(s);
    for (const CompiledBlock& block : d_.blocks) rules(s, block);
    for (std::size_t o = 0; o < d_.outputs.size(); ++o) defuzzify(s, o);
    s += "  (void)x;\n  (void)w;\n  (void)f;\n  (void)i;\n  (void)mu;\n  (void)v;\n}\n";
    return s;
  }

 private:
  // Some output term is a formula: the formula slots are kept (x, the inputs).
  static bool uses_slots(const ControllerData& d) {
    for (const CompiledOutput& output : d.outputs)
      for (std::uint32_t t = output.first_term; t < output.first_term + output.term_count; ++t)
        if (d.terms[t].type == TermType::Function) return true;
    return false;
  }

  void declarations(std::string& s) const {
    s += "  double mu[" + str(d_.input_term_count > 0 ? d_.input_term_count : 1) + "];\n";
    s += "  double v[" + str(!d_.inputs.empty() ? d_.inputs.size() : 1) + "];\n";
    s += "  double x, w;\n  int f, i;\n";
    if (uses_slots_) s += "  double sl[" + str(d_.slot_count) + "];\n";
    for (const auto& [o, t] : read_terms_) s += "  double " + degree_of(o, t) + " = 0.0;\n";
    for (std::size_t o = 0; o < d_.outputs.size(); ++o) {
      const CompiledOutput& output = d_.outputs[o];
      if (!output.enabled) continue;  // keeps its value: nothing to sum
      const std::string k = str(o);
      s += "  int count" + k + " = 0;\n";
      if (output.method == OutputMethod::Weighted) {
        s += "  double sum" + k + " = 0.0, weights" + k + " = 0.0;\n";
      } else if (additive(output)) {
        s += "  double moment" + k + " = 0.0, area" + k + " = 0.0;\n";
      } else if (output.method == OutputMethod::ExactMinMax) {
        minmax_declarations(s, o);
      } else {
        sampled_tables(s, o);
      }
    }
  }

  static bool additive(const CompiledOutput& output) {
    return output.method == OutputMethod::SampledAdditive || output.method == OutputMethod::ExactAdditive;
  }

  // The exact min/max centroid (minmax_centroid.cpp): the implied terms in firing order, the terms' vertices,
  // and the scratch fg_minmax_centroid needs for as many as can fire.
  void minmax_declarations(std::string& s, std::size_t o) const {
    const CompiledOutput& output = d_.outputs[o];
    const std::string k = str(o);
    const std::size_t cap = std::max<std::size_t>(output.activated_capacity, 1);
    for (std::uint32_t t = 0; t < output.term_count; ++t) {
      const CompiledTerm& term = d_.terms[output.first_term + t];
      s += "  static const double vertices" + k + "_" + str(t) + "[" + str(std::max<std::uint32_t>(term.parameter_count, 1)) +
           "] = {";
      s += list(d_.parameters.data() + term.first_parameter, term.parameter_count) + "};\n";
    }
    s += "  fg_implied implied" + k + "[" + str(cap) + "];\n";
    s += "  double breaks" + k + "[" + str(2 + 6 * cap) + "], lines" + k + "[" + str(cap + 1) + "], slopes" + k + "[" +
         str(cap + 1) + "], cuts" + k + "[" + str(2 + (cap + 1) * cap / 2) + "];\n";
  }

  // The term rows (term major), where each is nonzero, and the sample positions; the aggregate starts at 0.
  void sampled_tables(std::string& s, std::size_t o) const {
    const CompiledOutput& output = d_.outputs[o];
    const std::string k = str(o), n = str(output.resolution);
    const auto array = [&](const std::string& name, const double* values, std::size_t count) {
      s += "  static const double " + name + k + "[" + str(count) + "] = {";
      for (std::size_t i = 0; i < count; ++i) {
        s += i % 4 == 0 ? "\n    " : " ";
        s += c_number(values[i]);
        s += ",";
      }
      s += "\n  };\n";
    };
    bool concluded = false;
    for (const Conclusion& conclusion : d_.conclusions) concluded = concluded || conclusion.output == o;
    if (concluded) array("rows", d_.tables.data() + output.table, std::size_t{output.resolution} * output.term_count);
    s += "  double aggregate" + k + "[" + n + "];\n";
    if (output.defuzzifier == DefuzzifierType::Centroid) {  // the others place their samples themselves
      array("xs", d_.positions.data() + output.first_position, output.resolution);
      s += "  int lowest" + k + " = " + n + ", highest" + k + " = 0;\n";
    }
    s += "  for (i = 0; i < " + n + "; ++i) aggregate" + k + "[i] = 0.0;\n";
  }

  void inputs(std::string& s) const {
    for (std::size_t i = 0; i < d_.inputs.size(); ++i) {
      const CompiledInput& input = d_.inputs[i];
      s += c_read_input(i, engine_.inputs[i].name, input.lock_range, input.minimum, input.maximum);
      if (uses_slots_) s += "  sl[" + str(1 + i) + "] = x;\n";
      if (input.term_count == 0) continue;
      s += "  if (isnan(x)) {\n";
      for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t)
        s += "    " + c_slot(t) + " = NAN;\n";
      s += "  } else {\n";
      for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t) {
        const std::string value = membership(s, d_.terms[t], "xy" + str(t));
        s += "    " + c_slot(t) + " = " + value + ";\n";
      }
      s += "  }\n";
    }
  }

  // shape_membership of the C variable x; a Discrete term's pairs become a static array.
  std::string membership(std::string& s, const CompiledTerm& term, const std::string& name) const {
    if (term.type != TermType::Discrete) return c_membership(shape(term));
    const double* xy = d_.parameters.data() + term.first_parameter;
    s += "    static const double " + name + "[" + str(term.parameter_count > 0 ? term.parameter_count : 1) + "] = {";
    s += list(xy, term.parameter_count) + "};\n";
    return c_number(term.height) + " * fg_discrete(x, " + name + ", " + str(term.parameter_count / 2) + ")";
  }

  FastPlan::Term shape(const CompiledTerm& term) const {
    FastPlan::Term t;
    t.type = term.type;
    t.shape = FastPlan::Shape::Other;  // shape_membership's arithmetic, as the general path computes
    t.parameter_count = term.parameter_count;
    for (std::uint32_t k = 0; k < term.parameter_count && k < 4; ++k) t.p[k] = d_.parameters[term.first_parameter + k];
    t.height = term.height;
    return t;
  }

  std::string antecedent(const CompiledRule& rule, const CompiledBlock& block) const {
    const std::string conjunction = c_norm(block.conjunction), disjunction = c_norm(block.disjunction);
    if (rule.form != CompiledRule::Form::Steps) {
      const std::uint32_t* operand = d_.operands.data() + rule.first_operand;
      const std::string& op = rule.form == CompiledRule::Form::AndChain ? conjunction : disjunction;
      std::string degree = c_slot(operand[0]);
      for (std::uint32_t k = 1; k < rule.operand_count; ++k) degree = op + "(" + degree + ", " + c_slot(operand[k]) + ")";
      return degree;
    }
    std::vector<std::string> stack;
    for (std::uint32_t k = rule.first_step; k < rule.first_step + rule.step_count; ++k) {
      const Step& step = d_.steps[k];
      switch (step.kind) {
        case Step::Kind::InputTerm: stack.push_back(c_slot(step.index)); break;
        case Step::Kind::One: stack.push_back("1.0"); break;
        case Step::Kind::Zero: stack.push_back("0.0"); break;
        case Step::Kind::OutputTerm: stack.push_back(degree_of(step.index, step.term)); break;
        case Step::Kind::Hedge: stack.back() = c_hedged(step.hedge, stack.back()); break;
        case Step::Kind::And: case Step::Kind::Or: {
          const std::string b = stack.back();
          stack.pop_back();
          stack.back() = (step.kind == Step::Kind::And ? conjunction : disjunction) + "(" + stack.back() + ", " + b + ")";
          break;
        }
      }
    }
    return stack.size() == 1 ? stack.front() : "NAN";
  }

  // Each rule: its degree, fired when at least fuzzylite's 1e-6; consequent hedges change the degree in
  // place, conclusion after conclusion, as the engine's fire() does.
  void rules(std::string& s, const CompiledBlock& block) const {
    for (std::uint32_t r = block.first_rule; r < block.first_rule + block.rule_count; ++r) {
      const CompiledRule& rule = d_.rules[r];
      s += "  /* rule " + str(r) + " */\n";
      s += "  w = " + c_number(rule.weight) + " * " + antecedent(rule, block) + ";\n";
      s += "  f = w >= 1e-6;\n";
      for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count; ++c) {
        const Conclusion& conclusion = d_.conclusions[c];
        for (std::uint32_t h = 0; h < conclusion.hedge_count; ++h)
          s += "  w = " + c_hedged(d_.conclusion_hedges[conclusion.first_hedge + h], "w") + ";\n";
        if (d_.outputs[conclusion.output].enabled) conclude(s, conclusion, block.implication);
        if (read_terms_.count({conclusion.output, conclusion.term})) accumulate_degree(s, conclusion);
      }
    }
  }

  // A term of an output that rules read (`if Power is high ...`): the aggregation of the degrees it fired with
  // so far, in firing order, as the engine's output_term_degree folds its activated list.
  static std::string degree_of(std::uint32_t output, std::uint32_t term) {
    return "od" + str(output) + "_" + str(term);
  }

  void accumulate_degree(std::string& s, const Conclusion& conclusion) const {
    const std::string od = degree_of(conclusion.output, conclusion.term);
    const SNorm aggregation = d_.outputs[conclusion.output].aggregation;
    s += "  if (f) " + od + " = " +
         (aggregation == SNorm::None ? od + " + w" : c_norm(aggregation) + "(" + od + ", w)") + ";\n";
  }

  void conclude(std::string& s, const Conclusion& conclusion, TNorm implication) const {
    const CompiledOutput& output = d_.outputs[conclusion.output];
    const std::string k = str(conclusion.output);
    s += "  if (f) {\n";
    if (output.method == OutputMethod::Weighted) {
      const CompiledTerm& term = d_.terms[output.first_term + conclusion.term];
      std::string z = c_number(d_.parameters[term.first_parameter]);
      if (term.type == TermType::Linear) {
        z = "0.0";
        for (std::uint32_t i = 0; i + 1 < term.parameter_count; ++i)
          z = "(" + z + " + " + c_number(d_.parameters[term.first_parameter + i]) + " * v[" + str(i) + "])";
        z += " + " + c_number(d_.parameters[term.first_parameter + term.parameter_count - 1]);
      } else if (term.type == TermType::Function) {
        s += "    sl[0] = w;\n";
        z = c_formula(d_.programs[term.program]);
      } else if (output.tsukamoto && is_monotonic(term.type)) {
        z = tsukamoto(term, output);
      } else if (term.type != TermType::Constant) {  // the term's membership of the degree, as fuzzylite
        s += "    x = w;\n";
        z = membership(s, term, "xy_" + k + "_" + str(conclusion.term));
      }
      s += "    sum" + k + " += w * (" + z + ");\n    weights" + k + " += w;\n";
    } else if (output.method == OutputMethod::ExactMinMax) {
      const CompiledTerm& term = d_.terms[output.first_term + conclusion.term];
      const int type = term.type == TermType::Triangle ? 0 : term.type == TermType::Trapezoid ? 1
                       : term.type == TermType::Rectangle ? 2 : 3;
      s += "    const fg_implied entry = {" + std::to_string(type) + ", vertices" + k + "_" + str(conclusion.term) + ", " +
           c_number(term.height) + ", w, " + (implication == TNorm::Minimum ? "0" : "1") + "};\n";
      s += "    implied" + k + "[count" + k + "] = entry;\n";
    } else if (additive(output)) {
      const double* sums = d_.sums.data() + output.first_sum + 2 * conclusion.term;
      s += "    area" + k + " += w * " + c_number(sums[0]) + ";\n";
      s += "    moment" + k + " += w * " + c_number(sums[1]) + ";\n";
    } else {
      sampled_conclusion(s, conclusion, implication);
    }
    s += "    ++count" + k + ";\n  }\n";
  }

  // tsukamoto.cpp: the z where a monotonic term reaches the degree w.
  std::string tsukamoto(const CompiledTerm& term, const CompiledOutput& output) const {
    const auto p = [&](std::uint32_t k) { return c_number(d_.parameters[term.first_parameter + k]); };
    switch (term.type) {
      case TermType::Ramp: return "fg_tsukamoto_ramp(w, " + p(0) + ", " + p(1) + ")";
      case TermType::Sigmoid:
        return "fg_tsukamoto_sigmoid(w, " + p(0) + ", " + p(1) + ", " + c_number(output.minimum) + ", " +
               c_number(output.maximum) + ")";
      case TermType::SShape: return "fg_tsukamoto_s_shape(w, " + p(0) + ", " + p(1) + ")";
      case TermType::ZShape: return "fg_tsukamoto_z_shape(w, " + p(0) + ", " + p(1) + ")";
      case TermType::Concave: return "fg_tsukamoto_concave(w, " + p(0) + ", " + p(1) + ")";
      default: return "NAN";
    }
  }

  // implicate_aggregate: the samples where the term is nonzero when the degree is in [0, 1] and the
  // output's memberships allow it (CompiledOutput::skip_zeros), else all of them.
  void sampled_conclusion(std::string& s, const Conclusion& conclusion, TNorm implication) const {
    const CompiledOutput& output = d_.outputs[conclusion.output];
    const std::string k = str(conclusion.output), n = str(output.resolution);
    std::string begin = "0", end = n;
    if (output.skip_zeros) {
      const std::uint32_t* support = d_.supports.data() + output.first_support + 2 * conclusion.term;
      s += "    const int in_unit = w >= 0.0 && w <= 1.0;\n";
      begin = "(in_unit ? " + str(support[0]) + " : 0)";
      end = "(in_unit ? " + str(support[1]) + " : " + n + ")";
    }
    s += "    const int begin = " + begin + ", end = " + end + ";\n";
    s += "    const double* row = rows" + k + " + " + str(std::size_t{conclusion.term} * output.resolution) + ";\n";
    s += "    for (i = begin; i < end; ++i) aggregate" + k + "[i] = " + implicate_aggregate(output, implication, k) + ";\n";
    if (output.defuzzifier != DefuzzifierType::Centroid) return;
    s += "    if (begin < lowest" + k + ") lowest" + k + " = begin;\n";
    s += "    if (end > highest" + k + ") highest" + k + " = end;\n";
  }

  // S(aggregate[i], T(row[i], w)). Where the tabled memberships are numbers in [0, 1] (skip_zeros), the
  // common pairs are written as sampled_defuzzify.cpp's fused loops write them: plain comparisons, which
  // give fuzzylite's NaN-ignoring min and max there (the aggregate is never NaN, nor is the membership).
  static std::string implicate_aggregate(const CompiledOutput& output, TNorm implication, const std::string& k) {
    const std::string a = "aggregate" + k + "[i]";
    const bool plain_t = implication == TNorm::Minimum || implication == TNorm::AlgebraicProduct;
    const bool plain_s = output.aggregation == SNorm::Maximum || output.aggregation == SNorm::UnboundedSum ||
                         output.aggregation == SNorm::AlgebraicSum;
    if (!output.skip_zeros || !plain_t || !plain_s)
      return c_norm(output.aggregation) + "(" + a + ", " + c_norm(implication) + "(row[i], w))";
    const std::string t = implication == TNorm::Minimum ? "(w < row[i] ? w : row[i])" : "row[i] * w";
    switch (output.aggregation) {
      case SNorm::Maximum: return t + " > " + a + " ? " + t + " : " + a;
      case SNorm::UnboundedSum: return a + " + " + t;
      default: return a + " + " + t + " - " + a + " * " + t;  // AlgebraicSum
    }
  }

  std::string value(std::size_t o) const {
    const CompiledOutput& output = d_.outputs[o];
    const std::string k = str(o), n = str(output.resolution);
    if (output.method == OutputMethod::Weighted)
      return output.defuzzifier == DefuzzifierType::WeightedSum ? "sum" + k : "sum" + k + " / weights" + k;
    if (additive(output)) return "moment" + k + " / area" + k;
    if (output.method == OutputMethod::ExactMinMax)
      return "fg_minmax_centroid(implied" + k + ", count" + k + ", " + c_number(output.minimum) + ", " +
             c_number(output.maximum) + ", breaks" + k + ", lines" + k + ", slopes" + k + ", cuts" + k + ")";
    const std::string range = ", " + n + ", " + c_number(output.minimum) + ", " + c_number(output.maximum) + ")";
    switch (output.defuzzifier) {
      case DefuzzifierType::Centroid:  // samples no term touched are zero and add nothing
        return "lowest" + k + " >= highest" + k + " ? NAN : fg_centroid(aggregate" + k + ", xs" + k + ", lowest" + k +
               ", highest" + k + ")";
      case DefuzzifierType::Bisector: return "fg_bisector(aggregate" + k + range;
      case DefuzzifierType::MeanOfMaximum: return "fg_mean_of_maximum(aggregate" + k + range;
      case DefuzzifierType::SmallestOfMaximum: return "fg_smallest_of_maximum(aggregate" + k + range;
      case DefuzzifierType::LargestOfMaximum: return "fg_largest_of_maximum(aggregate" + k + range;
      default: return "NAN";
    }
  }

  void defuzzify(std::string& s, std::size_t o) const {
    const CompiledOutput& output = d_.outputs[o];
    s += "  /* " + c_comment(engine_.outputs[o].name) + " */\n";
    if (!output.enabled) {
      s += "  /* disabled: keeps its value */\n";
      return;
    }
    s += "  {\n    double r;\n";
    s += c_output_result(o, "count" + str(o) + " > 0", value(o),
                         {output.minimum, output.maximum, output.default_value, output.lock_range, output.lock_previous},
                         single_precision_);
    s += "  }\n";
  }

  const Engine& engine_;
  const ControllerData& d_;
  bool single_precision_;
  bool uses_slots_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> read_terms_;  // (output, term) pairs that rules read
};

std::string output_refusal(const Engine& engine, const ControllerData& d, std::size_t o, bool& sampled) {
  const OutputVariable& variable = engine.outputs[o];
  const CompiledOutput& output = d.outputs[o];
  const std::string name = "output " + variable.name;
  switch (output.method) {
    case OutputMethod::Weighted:
      for (std::uint32_t t = output.first_term; t < output.first_term + output.term_count; ++t) {
        const CompiledTerm& term = d.terms[t];
        if (term.type == TermType::Linear && term.parameter_count > d.inputs.size() + 1)
          return name + ": a Linear term has more coefficients than the inputs and a constant";
      }
      return "";
    case OutputMethod::SampledAdditive: case OutputMethod::ExactAdditive: case OutputMethod::ExactMinMax: return "";
    case OutputMethod::Sampled:
      sampled = true;
      if (output.has_dynamic_terms)
        return name + " is sampled and has Function or Linear terms: only fixed shapes compile to C there";
      if (output.aggregation == SNorm::None) return name + " is sampled and has no aggregation";
      return "";
  }
  return name + ": only weighted, additive, min/max and sampled outputs compile to C";
}

}  // namespace

std::string c_general_refusal(const Engine& engine, const ControllerData& d) {
  if (d.reads_outputs) return "a Function term reads an output variable: such engines do not compile to C";
  for (std::size_t b = 0; b < engine.rule_blocks.size(); ++b) {
    const RuleBlock& block = engine.rule_blocks[b];
    if (block.activation.type != ActivationType::None && block.activation.type != ActivationType::General)
      return "rule block " + block.name + " activates by " + std::string(to_string(block.activation.type)) +
             ": only General activation compiles to C";
  }
  for (std::size_t i = 0; i < engine.inputs.size(); ++i)
    for (const Term& term : engine.inputs[i].terms)
      if (!input_shape(term.type))
        return "input " + engine.inputs[i].name + " has the " + std::string(to_string(term.type)) + " term " + term.name +
               ": only shapes of the input alone compile to C";
  bool sampled = false;
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
    const std::string why = output_refusal(engine, d, o, sampled);
    if (!why.empty()) return why;
  }
  if (!sampled) return "";
  for (std::size_t b = 0; b < d.blocks.size(); ++b) {
    const CompiledBlock& block = d.blocks[b];
    if (block.implication != TNorm::None) continue;
    for (std::uint32_t r = block.first_rule; r < block.first_rule + block.rule_count; ++r)
      for (std::uint32_t c = d.rules[r].first_conclusion; c < d.rules[r].first_conclusion + d.rules[r].conclusion_count; ++c)
        if (d.outputs[d.conclusions[c].output].method == OutputMethod::Sampled)
          return "rule block " + engine.rule_blocks[b].name + " concludes on a sampled output without an implication";
  }
  return "";
}

std::string c_general_body(const Engine& engine, const ControllerData& d, bool single_precision) {
  return GeneralWriter(engine, d, single_precision).run();
}

}  // namespace fuzzygait::fuzzy::detail
