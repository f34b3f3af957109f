// Canonical FLL: the key order fuzzylite 6 writes, every key present, numbers in shortest round-trip form.
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

void line(std::string& out, std::string_view key, std::string_view value, bool indented = true) {
  if (indented) out += "  ";
  out += key;
  out += ": ";
  out += value;
  out += '\n';
}

std::string_view boolean(bool value) { return value ? "true" : "false"; }

std::string term_text(const Term& term) {
  std::string text = term.name + " " + std::string(to_string(term.type));
  if (term.type == TermType::Function) return text + " " + term.formula;
  for (const double p : term.parameters) text += " " + format_number(p);
  const bool takes_height = term.type != TermType::Constant && term.type != TermType::Linear;
  if (takes_height && term.height != 1.0) text += " " + format_number(term.height);
  return text;
}

void write_variable_head(std::string& out, const Variable& variable) {
  if (!variable.description.empty()) line(out, "description", variable.description);
  line(out, "enabled", boolean(variable.enabled));
  line(out, "range", format_number(variable.minimum) + " " + format_number(variable.maximum));
  line(out, "lock-range", boolean(variable.lock_range));
}

std::string defuzzifier_text(const Defuzzifier& d) {
  std::string text(to_string(d.type));
  if (d.is_integral()) text += " " + std::to_string(d.resolution);
  if (d.is_weighted()) text += " " + std::string(to_string(d.weighted_type));
  return text;
}

std::string activation_text(const Activation& a) {
  std::string text(to_string(a.type));
  switch (a.type) {
    case ActivationType::First: case ActivationType::Last:
      return text + " " + std::to_string(a.number_of_rules) + " " + format_number(a.threshold);
    case ActivationType::Highest: case ActivationType::Lowest:
      return text + " " + std::to_string(a.number_of_rules);
    case ActivationType::Threshold:
      return text + " " + std::string(to_string(a.comparison)) + " " + format_number(a.threshold);
    default:
      return text;
  }
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on `"(" + text + ")"` at -O3.
std::string parenthesized(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.push_back('(');
  out.append(text);
  out.push_back(')');
  return out;
}

std::string joined(const std::string& left, std::string_view op, const std::string& right) {
  std::string out;
  out.reserve(left.size() + op.size() + right.size());
  out.append(left).append(op).append(right);
  return out;
}

std::string proposition_text(const Proposition& p) {
  std::string text = p.variable + " is";
  for (const Hedge h : p.hedges) text += " " + std::string(to_string(h));
  if (!p.term.empty()) text += " " + p.term;
  return text;
}

}  // namespace

std::string rule_text(const Rule& rule) {
  // Rebuild infix from postfix; an `or` under an `and` needs parentheses (`and` binds tighter).
  struct Piece {
    std::string text;
    bool is_or = false;
  };
  std::vector<Piece> stack;
  for (const auto& token : rule.antecedent) {
    if (token.kind == AntecedentToken::Kind::Proposition) {
      stack.push_back({proposition_text(token.proposition), false});
      continue;
    }
    if (stack.size() < 2) return rule.text;  // malformed postfix: keep what was written
    Piece right = std::move(stack.back());
    stack.pop_back();
    Piece left = std::move(stack.back());
    stack.pop_back();
    if (token.kind == AntecedentToken::Kind::And) {
      const auto wrap = [](const Piece& p) { return p.is_or ? parenthesized(p.text) : p.text; };
      stack.push_back({joined(wrap(left), " and ", wrap(right)), false});
    } else {
      // `or` is left associative: a right operand that is itself an `or` keeps its parentheses.
      stack.push_back({joined(left.text, " or ", right.is_or ? parenthesized(right.text) : right.text), true});
    }
  }
  if (stack.size() != 1) return rule.text;
  std::string text = "if " + stack.back().text + " then";
  for (std::size_t i = 0; i < rule.consequent.size(); ++i)
    text += (i == 0 ? " " : " and ") + proposition_text(rule.consequent[i]);
  if (rule.weight != 1.0) text += " with " + format_number(rule.weight);
  return text;
}

std::string write_fll(const Engine& engine) {
  std::string out;
  line(out, "Engine", engine.name, false);
  if (!engine.description.empty()) line(out, "description", engine.description, false);
  for (const auto& input : engine.inputs) {
    line(out, "InputVariable", input.name, false);
    write_variable_head(out, input);
    for (const auto& term : input.terms) line(out, "term", term_text(term));
  }
  for (const auto& output : engine.outputs) {
    line(out, "OutputVariable", output.name, false);
    write_variable_head(out, output);
    line(out, "aggregation", to_string(output.aggregation));
    line(out, "defuzzifier", defuzzifier_text(output.defuzzifier));
    line(out, "default", format_number(output.default_value));
    line(out, "lock-previous", boolean(output.lock_previous));
    for (const auto& term : output.terms) line(out, "term", term_text(term));
  }
  for (const auto& block : engine.rule_blocks) {
    line(out, "RuleBlock", block.name, false);
    if (!block.description.empty()) line(out, "description", block.description);
    line(out, "enabled", boolean(block.enabled));
    line(out, "conjunction", to_string(block.conjunction));
    line(out, "disjunction", to_string(block.disjunction));
    line(out, "implication", to_string(block.implication));
    line(out, "activation", activation_text(block.activation));
    for (const auto& rule : block.rules) line(out, "rule", rule_text(rule));
  }
  return out;
}

std::string write_fll_over(std::string_view original, const Engine& engine) {
  const std::string canonical = write_fll(engine);
  std::string out;
  const Variable* variable = nullptr;
  std::size_t replaced = 0, terms = 0;
  for (const auto& v : engine.inputs) terms += v.terms.size();
  for (const auto& v : engine.outputs) terms += v.terms.size();
  const auto find_variable = [&](std::string_view name, bool input) -> const Variable* {
    if (input) {
      for (const auto& v : engine.inputs) if (v.name == name) return &v;
    } else {
      for (const auto& v : engine.outputs) if (v.name == name) return &v;
    }
    return nullptr;
  };
  const auto trimmed = [](std::string_view t) {
    const auto b = t.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) return std::string_view{};
    const auto e = t.find_last_not_of(" \t\r");
    return t.substr(b, e - b + 1);
  };
  std::size_t at = 0;
  while (at < original.size()) {
    const auto end = original.find('\n', at);
    const std::string_view text = original.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at);
    at = end == std::string_view::npos ? original.size() : end + 1;
    const std::string_view body = trimmed(text.substr(0, text.find('#')));
    std::string line(text);
    for (const auto& [key, input] : {std::pair{"InputVariable:", true}, std::pair{"OutputVariable:", false}}) {
      if (body.rfind(key, 0) == 0) variable = find_variable(trimmed(body.substr(std::string_view(key).size())), input);
    }
    if (body.rfind("RuleBlock:", 0) == 0 || body.rfind("Engine:", 0) == 0) variable = nullptr;
    if (body.rfind("term:", 0) == 0 && variable != nullptr) {
      const std::string_view rest = trimmed(body.substr(5));
      const std::string_view name = rest.substr(0, rest.find_first_of(" \t"));
      for (const auto& term : variable->terms) {
        if (term.name != name) continue;
        const auto comment = text.find('#');
        line = std::string(text.substr(0, text.find_first_not_of(" \t"))) + "term: " + term_text(term) +
               (comment == std::string_view::npos ? "" : " " + std::string(text.substr(comment)));
        ++replaced;
        break;
      }
    }
    out += line;
    if (end != std::string_view::npos) out += '\n';
  }
  if (replaced != terms) return canonical;
  const auto again = read_fll(out, "trained");
  if (!again || write_fll(*again) != canonical) return canonical;
  return out;
}

}  // namespace fuzzygait::fuzzy
