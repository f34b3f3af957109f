// Semantic checks of a description: what must hold before it can be compiled. Each problem names the
// line where the offending item was read (0 for descriptions made in code).
#include <cmath>
#include <set>
#include <string>

#include "formula_slots.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

class Checker {
 public:
  Checker(const Engine& engine, std::string_view file) : engine_(engine), file_(file) {}

  Diagnostics run() {
    check_variable_names();
    for (const auto& input : engine_.inputs) check_variable(input, "input");
    for (const auto& output : engine_.outputs) {
      check_variable(output, "output");
      check_output(output);
    }
    for (const auto& block : engine_.rule_blocks) check_block(block);
    return std::move(diagnostics_);
  }

 private:
  void error(std::size_t line, std::size_t column, std::string message) {
    diagnostics_.push_back({std::string(file_), line, column, std::move(message)});
  }

  void check_variable_names() {
    std::set<std::string> seen;
    const auto visit = [&](const Variable& v) {
      if (v.name.empty()) error(v.line, 0, "a variable needs a name");
      else if (!seen.insert(v.name).second) error(v.line, 0, "variable `" + v.name + "` is defined twice");
    };
    for (const auto& v : engine_.inputs) visit(v);
    for (const auto& v : engine_.outputs) visit(v);
  }

  void check_variable(const Variable& variable, std::string_view kind) {
    const std::string what = std::string(kind) + " variable `" + variable.name + "`";
    if (std::isnan(variable.minimum) || std::isnan(variable.maximum))
      error(variable.line, 0, what + ": expected a range of two numbers, found nan");
    else if (variable.minimum > variable.maximum)
      error(variable.line, 0, what + ": expected range minimum <= maximum, found " +
                                  format_number(variable.minimum) + " > " + format_number(variable.maximum));
    std::set<std::string> names;
    for (const auto& term : variable.terms) {
      if (!term.name.empty() && !names.insert(term.name).second)
        error(term.line, 0, what + ": term `" + term.name + "` is defined twice");
      check_term(term, what);
    }
  }

  void check_term(const Term& term, const std::string& owner) {
    const std::string what = owner + ", term `" + term.name + "` (" + std::string(to_string(term.type)) + ")";
    const std::size_t given = term.parameters.size();
    if (term.type == TermType::Function) {
      std::vector<expression::ParseError> errors;
      expression::compile(term.formula, formula_resolver(engine_), errors);
      const std::string shown = term.formula.size() > 80 ? term.formula.substr(0, 77) + "..." : term.formula;
      for (const auto& e : errors) error(term.line, 0, what + ": in formula `" + shown + "` at character " +
                                                           std::to_string(e.column) + ": " + e.message);
      return;
    }
    if (term.type == TermType::Linear) {
      if (given != engine_.inputs.size() + 1)
        error(term.line, 0, what + ": expected " + std::to_string(engine_.inputs.size() + 1) +
                                " coefficients (one per input variable, then the constant), found " +
                                std::to_string(given));
      return;
    }
    if (term.type == TermType::Discrete) {
      if (given < 2 || given % 2 != 0) {
        error(term.line, 0, what + ": expected pairs `x y`, found " + std::to_string(given) + " number(s)");
        return;
      }
      for (std::size_t i = 2; i < given; i += 2)
        if (term.parameters[i] < term.parameters[i - 2]) {
          error(term.line, 0, what + ": expected the x values in increasing order, found " +
                                  format_number(term.parameters[i - 2]) + " before " + format_number(term.parameters[i]));
          break;
        }
      return;
    }
    if (given != *parameter_count(term.type)) {
      error(term.line, 0, what + ": expected " + std::to_string(*parameter_count(term.type)) + " parameters, found " +
                              std::to_string(given));
    }
  }

  void check_output(const OutputVariable& output) {
    const Defuzzifier& d = output.defuzzifier;
    if (d.is_integral()) {
      if (!std::isfinite(output.minimum) || !std::isfinite(output.maximum))
        error(output.line, 0, "output variable `" + output.name + "`: " + std::string(to_string(d.type)) +
                                  " needs a finite range");
      if (d.resolution < 1)
        error(output.line, 0, "output variable `" + output.name + "`: expected a resolution of at least 1");
    }
  }

  void check_block(const RuleBlock& block) {
    for (const auto& rule : block.rules) check_rule(block, rule);
  }

  const Variable* find_variable(std::string_view name) const {
    if (const auto i = engine_.input_index(name)) return &engine_.inputs[*i];
    if (const auto o = engine_.output_index(name)) return &engine_.outputs[*o];
    return nullptr;
  }

  void check_proposition(const Rule& rule, const Proposition& p, bool conclusion) {
    const Variable* variable = conclusion ? nullptr : find_variable(p.variable);
    if (conclusion) {
      if (const auto o = engine_.output_index(p.variable)) variable = &engine_.outputs[*o];
    }
    if (variable == nullptr) {
      error(rule.line, p.column, std::string(conclusion ? "expected an output variable" : "expected a variable") +
                                     ", found unknown `" + p.variable + "`");
      return;
    }
    if (p.term.empty()) return;  // `any`
    if (!variable->term_index(p.term))
      error(rule.line, p.column, "variable `" + p.variable + "` has no term `" + p.term + "`");
  }

  void check_rule(const RuleBlock& block, const Rule& rule) {
    bool uses_and = false, uses_or = false;
    for (const auto& token : rule.antecedent) {
      if (token.kind == AntecedentToken::Kind::Proposition) check_proposition(rule, token.proposition, false);
      uses_and = uses_and || token.kind == AntecedentToken::Kind::And;
      uses_or = uses_or || token.kind == AntecedentToken::Kind::Or;
    }
    if (uses_and && block.conjunction == TNorm::None)
      error(rule.line, 0, "rule uses `and` but its rule block has `conjunction: none`; expected a T-norm");
    if (uses_or && block.disjunction == SNorm::None)
      error(rule.line, 0, "rule uses `or` but its rule block has `disjunction: none`; expected an S-norm");
    if (!std::isfinite(rule.weight)) error(rule.line, 0, "expected a finite rule weight");
    for (const auto& conclusion : rule.consequent) {
      check_proposition(rule, conclusion, true);
      const auto o = engine_.output_index(conclusion.variable);
      if (!o) continue;
      const OutputVariable& output = engine_.outputs[*o];
      if (output.defuzzifier.type == DefuzzifierType::None)
        error(rule.line, conclusion.column, "output variable `" + output.name +
                                                "` has `defuzzifier: none`; expected a defuzzifier to conclude on it");
      if (output.defuzzifier.is_integral() && block.implication == TNorm::None)
        error(rule.line, conclusion.column, "rule concludes on `" + output.name + "` (" +
                                                std::string(to_string(output.defuzzifier.type)) +
                                                ") but its rule block has `implication: none`; expected a T-norm");
      if (output.defuzzifier.is_integral() && output.aggregation == SNorm::None)
        error(rule.line, conclusion.column, "rule concludes on `" + output.name + "` (" +
                                                std::string(to_string(output.defuzzifier.type)) +
                                                ") which has `aggregation: none`; expected an S-norm");
    }
  }

  const Engine& engine_;
  std::string_view file_;
  Diagnostics diagnostics_;
};

}  // namespace

Diagnostics check_engine(const Engine& engine, std::string_view file_name) { return Checker(engine, file_name).run(); }

}  // namespace fuzzygait::fuzzy
