// An engine as MATLAB's FIS, in the form fuzzylite 6 reads back: every number with the digits that read back
// the same double; what FIS cannot say is refused with the reason, never dropped.
#include <cmath>
#include <sstream>
#include <string>

#include "fuzzygait/fuzzy/fis.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

std::string t_norm_name(TNorm n) {
  switch (n) {
    case TNorm::None: return "";
    case TNorm::Minimum: return "min";
    case TNorm::AlgebraicProduct: return "prod";
    case TNorm::BoundedDifference: return "bounded_difference";
    case TNorm::DrasticProduct: return "drastic_product";
    case TNorm::EinsteinProduct: return "einstein_product";
    case TNorm::HamacherProduct: return "hamacher_product";
    case TNorm::NilpotentMinimum: return "nilpotent_minimum";
  }
  return "";
}

std::string s_norm_name(SNorm n) {
  switch (n) {
    case SNorm::None: return "";
    case SNorm::Maximum: return "max";
    case SNorm::AlgebraicSum: return "probor";
    case SNorm::UnboundedSum: return "sum";
    case SNorm::BoundedSum: return "bounded_sum";
    case SNorm::DrasticSum: return "drastic_sum";
    case SNorm::EinsteinSum: return "einstein_sum";
    case SNorm::HamacherSum: return "hamacher_sum";
    case SNorm::NilpotentMaximum: return "nilpotent_maximum";
    case SNorm::NormalizedSum: return "normalized_sum";
  }
  return "";
}

std::optional<std::string> defuzzifier_name(const Defuzzifier& d) {
  switch (d.type) {
    case DefuzzifierType::None: return "";
    case DefuzzifierType::Centroid: return "centroid";
    case DefuzzifierType::Bisector: return "bisector";
    case DefuzzifierType::MeanOfMaximum: return "mom";
    case DefuzzifierType::SmallestOfMaximum: return "som";
    case DefuzzifierType::LargestOfMaximum: return "lom";
    case DefuzzifierType::WeightedAverage: return "wtaver";
    case DefuzzifierType::WeightedSum: return "wtsum";
  }
  return std::nullopt;
}

// FIS names and FLL parameter order (fis_reader.cpp's table, the other way).
std::optional<std::string> shape(const Term& t) {
  const auto& p = t.parameters;
  std::vector<double> order;
  std::string name;
  switch (t.type) {
    case TermType::Triangle: name = "trimf"; order = p; break;
    case TermType::Trapezoid: name = "trapmf"; order = p; break;
    case TermType::Gaussian: name = "gaussmf"; if (p.size() == 2) order = {p[1], p[0]}; break;
    case TermType::GaussianProduct: name = "gauss2mf"; if (p.size() == 4) order = {p[1], p[0], p[3], p[2]}; break;
    case TermType::Bell: name = "gbellmf"; if (p.size() == 3) order = {p[1], p[2], p[0]}; break;
    case TermType::Sigmoid: name = "sigmf"; if (p.size() == 2) order = {p[1], p[0]}; break;
    case TermType::SigmoidDifference: name = "dsigmf"; if (p.size() == 4) order = {p[1], p[0], p[2], p[3]}; break;
    case TermType::SigmoidProduct: name = "psigmf"; if (p.size() == 4) order = {p[1], p[0], p[2], p[3]}; break;
    case TermType::PiShape: name = "pimf"; order = p; break;
    case TermType::SShape: name = "smf"; order = p; break;
    case TermType::ZShape: name = "zmf"; order = p; break;
    case TermType::Constant: name = "constant"; order = p; break;
    case TermType::Linear: name = "linear"; order = p; break;
    case TermType::Ramp: name = "rampmf"; order = p; break;
    case TermType::Rectangle: name = "rectmf"; order = p; break;
    case TermType::Spike: name = "spikemf"; order = p; break;
    case TermType::Cosine: name = "cosinemf"; order = p; break;
    case TermType::Concave: name = "concavemf"; order = p; break;
    case TermType::Discrete: name = "discretemf"; order = p; break;
    case TermType::Binary: name = "binarymf"; order = p; break;
    case TermType::Function: return "'function',[" + t.formula + "]";
  }
  std::string out = "'" + name + "',[";
  for (std::size_t i = 0; i < order.size(); ++i) out += (i ? " " : "") + format_number(order[i]);
  return out + "]";
}

// A proposition's index with fuzzylite's hedge fractions, or nullopt when FIS has no code for its hedges.
std::optional<std::string> index_of(const Variable& v, const Proposition& p) {
  double fraction = 0.0;
  bool negated = false;
  std::vector<Hedge> rest;
  for (Hedge h : p.hedges) {
    if (h == Hedge::Not && rest.empty() && !negated) negated = true;
    else rest.push_back(h);
  }
  if (rest.size() == 1) {
    switch (rest[0]) {
      case Hedge::Seldom: fraction = 0.01; break;
      case Hedge::Somewhat: fraction = 0.05; break;
      case Hedge::Very: fraction = 0.2; break;
      case Hedge::Extremely: fraction = 0.3; break;
      case Hedge::Any: fraction = 0.99; break;
      default: return std::nullopt;
    }
  } else if (rest.size() == 2 && rest[0] == Hedge::Very && rest[1] == Hedge::Very) {
    fraction = 0.4;
  } else if (!rest.empty()) {
    return std::nullopt;
  }
  double index = 0.0;
  if (!p.term.empty()) {
    const auto t = v.term_index(p.term);
    if (!t) return std::nullopt;
    index = static_cast<double>(*t + 1);
  }
  std::ostringstream out;
  out << (negated ? "-" : "") << format_number(index + fraction);
  return out.str();
}

}  // namespace

Result<std::string> write_fis(const Engine& e) {
  Diagnostics why;
  const auto refuse = [&](std::string message) { why.push_back({"", 0, 0, "FIS cannot say this: " + message}); };
  if (e.rule_blocks.size() > 1) refuse("several rule blocks (FIS has one)");
  if (e.outputs.empty()) refuse("an engine without outputs");
  for (std::size_t k = 1; k < e.outputs.size(); ++k) {
    if (e.outputs[k].aggregation != e.outputs[0].aggregation || e.outputs[k].defuzzifier.type != e.outputs[0].defuzzifier.type)
      refuse("outputs " + e.outputs[0].name + " and " + e.outputs[k].name + " aggregate or defuzzify differently (FIS has one AggMethod and one DefuzzMethod)");
  }
  for (const auto& o : e.outputs)
    if (o.defuzzifier.is_integral() && o.defuzzifier.resolution != 100)
      refuse("output " + o.name + " samples at resolution " + std::to_string(o.defuzzifier.resolution) + " (FIS gives no resolution: 100)");
  const RuleBlock empty_block;
  const RuleBlock& block = e.rule_blocks.empty() ? empty_block : e.rule_blocks.front();
  if (block.activation.type != ActivationType::None && block.activation.type != ActivationType::General)
    refuse("rule block activation " + std::string(to_string(block.activation.type)) + " (FIS activates every rule)");

  std::ostringstream rules;
  for (const auto& r : block.rules) {
    std::vector<std::string> in(e.inputs.size(), "0"), out(e.outputs.size(), "0");
    int connection = 0;  // 1 and, 2 or
    bool ok = true;
    std::size_t propositions = 0;
    for (const auto& token : r.antecedent) {
      if (token.kind == AntecedentToken::Kind::Proposition) {
        ++propositions;
        const auto i = e.input_index(token.proposition.variable);
        if (!i || in[*i] != "0") { ok = false; break; }
        const auto code = index_of(e.inputs[*i], token.proposition);
        if (!code) { ok = false; break; }
        in[*i] = *code;
      } else {
        const int c = token.kind == AntecedentToken::Kind::And ? 1 : 2;
        if (connection != 0 && connection != c) { ok = false; break; }
        connection = c;
      }
    }
    for (const auto& p : r.consequent) {
      const auto o = e.output_index(p.variable);
      if (!o || out[*o] != "0") { ok = false; break; }
      const auto code = index_of(e.outputs[*o], p);
      if (!code) { ok = false; break; }
      out[*o] = *code;
    }
    if (!ok || propositions == 0) {
      refuse("the rule \"" + r.text + "\" (FIS has one proposition per variable, joined all by and or all by or, "
             "with the hedges seldom, somewhat, very, extremely, very very, any and not)");
      continue;
    }
    for (const auto& x : in) rules << x << " ";
    rules << ",";
    for (const auto& x : out) rules << " " << x;
    rules << " (" << format_number(r.weight) << ") : " << (connection == 2 ? 2 : 1) << "\n";
  }
  if (!why.empty()) return why;

  std::ostringstream fis;
  const auto& first = e.outputs.front();
  const bool weighted = first.defuzzifier.is_weighted();
  fis << "[System]\nName='" << e.name << "'\nType='" << (weighted ? "sugeno" : "mamdani") << "'\nVersion=6.0\n"
      << "NumInputs=" << e.inputs.size() << "\nNumOutputs=" << e.outputs.size() << "\nNumRules=" << block.rules.size()
      << "\nAndMethod='" << t_norm_name(block.conjunction) << "'\nOrMethod='" << s_norm_name(block.disjunction)
      << "'\nImpMethod='" << t_norm_name(block.implication) << "'\nAggMethod='" << s_norm_name(first.aggregation)
      << "'\nDefuzzMethod='" << defuzzifier_name(first.defuzzifier).value_or("") << "'\n";
  const auto variable = [&](const Variable& v, const std::string& section, const OutputVariable* o) {
    fis << "\n[" << section << "]\nName='" << v.name << "'\nRange=[" << format_number(v.minimum) << " "
        << format_number(v.maximum) << "]\nEnabled=" << (v.enabled ? 1 : 0) << "\n";
    if (o)
      fis << "Default=" << format_number(o->default_value) << "\nLockPrevious=" << (o->lock_previous ? 1 : 0)
          << "\nLockRange=" << (v.lock_range ? 1 : 0) << "\n";
    fis << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t t = 0; t < v.terms.size(); ++t) fis << "MF" << t + 1 << "='" << v.terms[t].name << "':" << *shape(v.terms[t]) << "\n";
  };
  for (const auto& t : e.inputs)
    if (t.lock_range) refuse("input " + t.name + " locks its range (FIS has no LockRange for inputs)");
  const auto refuse_heights = [&](const Variable& v) {
    for (const auto& term : v.terms)
      if (term.height != 1.0) refuse("term " + term.name + " of " + v.name + " has a height");
  };
  for (const auto& v : e.inputs) refuse_heights(v);
  for (const auto& v : e.outputs) refuse_heights(v);
  if (!why.empty()) return why;
  for (std::size_t i = 0; i < e.inputs.size(); ++i) variable(e.inputs[i], "Input" + std::to_string(i + 1), nullptr);
  for (std::size_t i = 0; i < e.outputs.size(); ++i) variable(e.outputs[i], "Output" + std::to_string(i + 1), &e.outputs[i]);
  fis << "\n[Rules]\n" << rules.str();
  return fis.str();
}

}  // namespace fuzzygait::fuzzy
