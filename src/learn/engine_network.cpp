// Engine <-> network: what the network can model of an FLL controller, and the way back.
#include "fuzzygait/learn/engine_network.hpp"

#include <cassert>
#include <cmath>
#include <string>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::learn {
namespace {

class Problems {
 public:
  explicit Problems(std::string_view file) : file_(file) {}
  void add(std::size_t line, std::string message) { list_.push_back({file_, line, 0, std::move(message)}); }
  bool empty() const { return list_.empty(); }
  Diagnostics take() { return std::move(list_); }

 private:
  std::string file_;
  Diagnostics list_;
};

std::string backticked(std::string_view name) { return "`" + std::string(name) + "`"; }

void read_inputs(const fuzzy::Engine& engine, NetworkDescription& d, Problems& problems) {
  for (const auto& variable : engine.inputs) {
    const std::string where = "input variable " + backticked(variable.name);
    if (!variable.enabled) problems.add(variable.line, where + " is disabled: train an engine whose inputs are all in use");
    InputDescription input{variable.minimum, variable.maximum, {}, variable.lock_range};
    if (!std::isfinite(variable.minimum) || !std::isfinite(variable.maximum) || !(variable.minimum < variable.maximum))
      problems.add(variable.line, where + " needs a finite range (minimum < maximum): trained terms stay inside it");
    for (const auto& term : variable.terms) {
      if (!is_fixed_shape(term.type)) {
        problems.add(term.line, "term " + backticked(term.name) + " of " + where + " is " +
                                    std::string(fuzzy::to_string(term.type)) +
                                    ": input terms must depend on the input alone");
        continue;
      }
      input.terms.push_back({term.type, term.parameters, term.height});
    }
    d.inputs.push_back(std::move(input));
  }
}

// An additive-Mamdani output term: its area and centroid, and how far it may move (its support stays
// inside the output range, where the area is whole).
struct OutputShape {
  bool ok = false;
  double area = 0.0, centroid = 0.0, left = 0.0, right = 0.0;
};

OutputShape output_shape(const fuzzy::Term& term) {
  const auto& p = term.parameters;
  OutputShape s;
  switch (term.type) {
    case fuzzy::TermType::Triangle:
      s = {p[0] < p[2], 0.5 * (p[2] - p[0]), (p[0] + p[1] + p[2]) / 3.0, p[0], p[2]};
      break;
    case fuzzy::TermType::Trapezoid: {
      const double top = p[2] - p[1], base = p[3] - p[0];
      const double moment = ((p[3] * p[3] + p[2] * p[3] + p[2] * p[2]) - (p[0] * p[0] + p[0] * p[1] + p[1] * p[1])) / 6.0;
      s = {base > 0.0, 0.5 * (top + base), moment / (0.5 * (top + base)), p[0], p[3]};
      break;
    }
    case fuzzy::TermType::Rectangle:
      s = {p[0] < p[1], p[1] - p[0], 0.5 * (p[0] + p[1]), p[0], p[1]};
      break;
    default:
      return s;
  }
  s.area *= term.height;
  s.ok = s.ok && term.height > 0.0;
  return s;
}

void read_takagi_sugeno_terms(const fuzzy::Engine& engine, const std::string& where, NetworkDescription& d,
                              Problems& problems) {
  const std::size_t n = engine.inputs.size();
  for (const auto& term : engine.outputs.front().terms) {
    if (term.type == fuzzy::TermType::Constant) {
      d.consequents.push_back({ConsequentKind::Constant, term.parameters, 1.0});
    } else if (term.type == fuzzy::TermType::Linear && term.parameters.size() == n + 1) {
      d.consequents.push_back({ConsequentKind::Linear, term.parameters, 1.0});
    } else {
      problems.add(term.line, "term " + backticked(term.name) + " of " + where + " is " +
                                  std::string(fuzzy::to_string(term.type)) +
                                  ": Takagi-Sugeno consequents must be Constant or Linear (one coefficient per input, then "
                                  "the constant)");
    }
  }
}

// sum_i W_i A_i c_i / sum_i W_i A_i: the consequents are the terms' centroids, moved by shifting the terms.
void read_additive_terms(const fuzzy::Engine& engine, const std::string& where, NetworkDescription& d,
                         Problems& problems) {
  const auto& output = engine.outputs.front();
  if (output.aggregation != fuzzy::SNorm::UnboundedSum)
    problems.add(output.line, where + " aggregates with " + std::string(fuzzy::to_string(output.aggregation)) +
                                  ": the additive Mamdani form the network models needs UnboundedSum");
  if (engine.rule_blocks.size() == 1 && engine.rule_blocks.front().implication != fuzzy::TNorm::AlgebraicProduct)
    problems.add(engine.rule_blocks.front().line,
                 "the implication is " + std::string(fuzzy::to_string(engine.rule_blocks.front().implication)) +
                     ": the additive Mamdani form the network models needs AlgebraicProduct");
  for (const auto& term : output.terms) {
    const auto shape = output_shape(term);
    if (!shape.ok || shape.left < output.minimum || shape.right > output.maximum) {
      problems.add(term.line, "term " + backticked(term.name) + " of " + where +
                                  " must be a Triangle, Trapezoid or Rectangle inside the output range (the network "
                                  "moves whole terms, whose area it needs)");
      continue;
    }
    d.consequents.push_back({ConsequentKind::Constant, {shape.centroid}, shape.area,
                             shape.centroid - (shape.left - output.minimum),
                             shape.centroid + (output.maximum - shape.right)});
  }
}

void read_output(const fuzzy::Engine& engine, NetworkDescription& d, Problems& problems) {
  const auto& output = engine.outputs.front();
  const std::string where = "output variable " + backticked(output.name);
  if (!output.enabled) problems.add(output.line, where + " is disabled");
  if (output.lock_range) problems.add(output.line, where + " has lock-range: the network does not clamp its output");
  if (output.lock_previous)
    problems.add(output.line, where + " has lock-previous: the network has no memory of earlier evaluations");
  d.default_output = output.default_value;
  const auto& defuzzifier = output.defuzzifier;
  if (defuzzifier.type == fuzzy::DefuzzifierType::WeightedAverage && defuzzifier.weighted_type != fuzzy::WeightedType::Tsukamoto)
    read_takagi_sugeno_terms(engine, where, d, problems);
  else if (defuzzifier.type == fuzzy::DefuzzifierType::Centroid)
    read_additive_terms(engine, where, d, problems);
  else
    problems.add(output.line, where + " uses the " + std::string(fuzzy::to_string(defuzzifier.type)) +
                                  " defuzzifier: the network models Takagi-Sugeno outputs (WeightedAverage) and additive "
                                  "Mamdani ones (Centroid)");
}

void read_rule(const fuzzy::Engine& engine, const fuzzy::Rule& rule, NetworkDescription& d, Problems& problems) {
  RuleDescription r{std::vector<int>(engine.inputs.size(), kAnyTerm), 0, rule.weight};
  const std::string where = "rule `" + rule.text + "`";
  bool good = true;
  for (const auto& token : rule.antecedent) {
    if (token.kind == fuzzy::AntecedentToken::Kind::Or) {
      problems.add(rule.line, where + " uses `or`: the network's rule layer is a product of memberships (`and` only)");
      good = false;
      continue;
    }
    if (token.kind != fuzzy::AntecedentToken::Kind::Proposition) continue;
    const auto& p = token.proposition;
    const auto input = engine.input_index(p.variable);
    if (!input) {
      problems.add(rule.line, where + " reads " + backticked(p.variable) + ", which is not an input variable");
      good = false;
      continue;
    }
    if (!p.hedges.empty()) {
      problems.add(rule.line, where + " has hedges: the network learns plain memberships");
      good = false;
      continue;
    }
    const auto term = engine.inputs[*input].term_index(p.term);
    if (!term || r.antecedent[*input] != kAnyTerm) {
      problems.add(rule.line, where + " names " + backticked(p.variable) + " twice or with an unknown term");
      good = false;
      continue;
    }
    r.antecedent[*input] = static_cast<int>(*term);
  }
  if (rule.consequent.size() != 1 || !rule.consequent.front().hedges.empty()) {
    problems.add(rule.line, where + ": the consequent must be one `output is term`, without hedges");
    good = false;
  } else if (const auto term = engine.outputs.front().term_index(rule.consequent.front().term)) {
    r.consequent = *term;
  } else {
    problems.add(rule.line, where + ": unknown output term " + backticked(rule.consequent.front().term));
    good = false;
  }
  if (good) d.rules.push_back(std::move(r));
}

void read_rules(const fuzzy::Engine& engine, NetworkDescription& d, Problems& problems) {
  if (engine.rule_blocks.size() != 1) {
    problems.add(0, "the engine has " + std::to_string(engine.rule_blocks.size()) +
                        " rule blocks: the network models exactly one");
    return;
  }
  const auto& block = engine.rule_blocks.front();
  if (!block.enabled) problems.add(block.line, "the rule block is disabled");
  bool uses_and = false;
  for (const auto& rule : block.rules)
    for (const auto& token : rule.antecedent) uses_and |= token.kind == fuzzy::AntecedentToken::Kind::And;
  if (uses_and && block.conjunction != fuzzy::TNorm::AlgebraicProduct)
    problems.add(block.line, "the conjunction is " + std::string(fuzzy::to_string(block.conjunction)) +
                                 ": the network's rule layer is the product (AlgebraicProduct)");
  if (block.activation.type != fuzzy::ActivationType::None && block.activation.type != fuzzy::ActivationType::General)
    problems.add(block.line, "the activation is " + std::string(fuzzy::to_string(block.activation.type)) +
                                 ": the network fires every rule (General)");
  for (const auto& rule : block.rules) read_rule(engine, rule, d, problems);
}

}  // namespace

Result<NetworkDescription> network_from_engine(const fuzzy::Engine& engine, std::string_view file_name) {
  Problems problems(file_name);
  NetworkDescription d;
  if (engine.inputs.empty()) problems.add(0, "the engine has no input variables");
  if (engine.outputs.size() != 1) {
    problems.add(0, "the engine has " + std::to_string(engine.outputs.size()) +
                        " output variables: the network trains exactly one");
    return problems.take();
  }
  read_inputs(engine, d, problems);
  read_output(engine, d, problems);
  read_rules(engine, d, problems);
  if (!problems.empty()) return problems.take();
  // What remains (parameter counts, ranges, positive widths) the network itself checks.
  if (auto network = Network::build(d); !network) {
    Diagnostics errors = network.errors();
    for (auto& e : errors) e.file = std::string(file_name);
    return errors;
  }
  return d;
}

std::string takagi_sugeno_fll(const NetworkDescription& d, std::string_view engine_name,
                              std::span<const std::string> input_names, std::string_view output_name,
                              double output_minimum, double output_maximum) {
  assert(input_names.size() == d.inputs.size());
  auto numbers = [](const std::vector<double>& values) {
    std::string text;
    for (double v : values) text += " " + fuzzy::format_number(v);
    return text;
  };
  std::string fll = "Engine: " + std::string(engine_name) + "\n";
  for (std::size_t j = 0; j < d.inputs.size(); ++j) {
    const auto& input = d.inputs[j];
    fll += "InputVariable: " + input_names[j] + "\n  enabled: true\n  range: " + fuzzy::format_number(input.minimum) +
           " " + fuzzy::format_number(input.maximum) + "\n  lock-range: false\n";
    for (std::size_t t = 0; t < input.terms.size(); ++t)
      fll += "  term: mf" + std::to_string(t + 1) + " " + std::string(fuzzy::to_string(input.terms[t].type)) +
             numbers(input.terms[t].parameters) + "\n";
  }
  fll += "OutputVariable: " + std::string(output_name) + "\n  enabled: true\n  range: " +
         fuzzy::format_number(output_minimum) + " " + fuzzy::format_number(output_maximum) +
         "\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n"
         "  default: nan\n  lock-previous: false\n";
  for (std::size_t k = 0; k < d.consequents.size(); ++k)
    fll += "  term: r" + std::to_string(k + 1) +
           (d.consequents[k].kind == ConsequentKind::Linear ? " Linear" : " Constant") +
           numbers(d.consequents[k].coefficients) + "\n";
  fll += "RuleBlock: rules\n  enabled: true\n  conjunction: AlgebraicProduct\n  disjunction: none\n"
         "  implication: none\n  activation: General\n";
  for (const auto& rule : d.rules) {
    std::string antecedent;
    for (std::size_t j = 0; j < rule.antecedent.size(); ++j) {
      if (rule.antecedent[j] == kAnyTerm) continue;
      antecedent += (antecedent.empty() ? "" : " and ") + input_names[j] + " is mf" +
                    std::to_string(rule.antecedent[j] + 1);
    }
    fll += "  rule: if " + antecedent + " then " + std::string(output_name) + " is r" +
           std::to_string(rule.consequent + 1) + (rule.weight != 1.0 ? " with " + fuzzy::format_number(rule.weight) : "") +
           "\n";
  }
  return fll;
}

void write_parameters(const Network& network, fuzzy::Engine& engine) {
  const NetworkDescription d = network.describe();
  assert(d.inputs.size() == engine.inputs.size() && engine.outputs.size() == 1);
  for (std::size_t j = 0; j < d.inputs.size(); ++j)
    for (std::size_t t = 0; t < d.inputs[j].terms.size(); ++t) engine.inputs[j].terms[t].parameters = d.inputs[j].terms[t].parameters;
  auto& terms = engine.outputs.front().terms;
  for (std::size_t k = 0; k < d.consequents.size(); ++k) {
    auto& term = terms[k];
    if (term.type == fuzzy::TermType::Constant || term.type == fuzzy::TermType::Linear) {
      term.parameters = d.consequents[k].coefficients;
      continue;
    }
    const double shift = d.consequents[k].coefficients[0] - output_shape(term).centroid;
    for (double& v : term.parameters) v += shift;
  }
}

}  // namespace fuzzygait::learn
