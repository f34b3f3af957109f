// An engine as FCL, in the form fuzzylite 6's FclExporter writes and its FclImporter reads back: every number
// with the digits that read back the same double. Beyond what the exporter writes (which drops them), ENABLED
// : FALSE, LOCK : RANGE and a point list's height, which the importer reads. What FCL cannot say is refused
// with the reason, never dropped.
#include <sstream>
#include <string>

#include "fcl_names.hpp"
#include "fuzzygait/fuzzy/fcl.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy {
namespace {

// Shape parameters (and a height where the shape has one) as FLL writes them: the same words in FCL.
std::string parameters(const Term& t) {
  std::string out;
  for (const double p : t.parameters) out += " " + format_number(p);
  if (t.height != 1.0) out += " " + format_number(t.height);
  return out;
}

std::string shape(const Term& t) {
  switch (t.type) {
    case TermType::Constant:
      return t.parameters.empty() ? "Constant" : format_number(t.parameters.front());
    case TermType::Function:
      return "Function " + t.formula;
    case TermType::Discrete: {
      std::string out;
      for (std::size_t i = 0; i + 1 < t.parameters.size(); i += 2)
        out += (i ? " (" : "(") + format_number(t.parameters[i]) + ", " + format_number(t.parameters[i + 1]) +
               ")";
      if (t.height != 1.0) out += " " + format_number(t.height);
      return out;
    }
    default:
      return std::string(to_string(t.type)) + parameters(t);
  }
}

void comment(std::ostringstream& out, const std::string& indent, const std::string& description) {
  // FCL has no descriptions: they stay in the file as comments (read by neither reader).
  if (!description.empty()) out << indent << "// " << description << "\n";
}

void terms_and_range(std::ostringstream& out, const Variable& v) {
  if (!v.enabled) out << "  ENABLED : FALSE;\n";
  out << "  RANGE := (" << format_number(v.minimum) << " .. " << format_number(v.maximum) << ");\n";
  for (const auto& t : v.terms) out << "  TERM " << t.name << " := " << shape(t) << ";\n";
}

std::string defuzzifier(const OutputVariable& o) {
  return std::string(fcl::name_of(fcl::kDefuzzifiers, o.defuzzifier.type));
}

void output_block(std::ostringstream& out, const OutputVariable& o) {
  comment(out, "", o.description);
  out << "DEFUZZIFY " << o.name << "\n";
  terms_and_range(out, o);
  if (o.defuzzifier.type != DefuzzifierType::None) out << "  METHOD : " << defuzzifier(o) << ";\n";
  if (o.aggregation != SNorm::None) out << "  ACCU : " << fcl::name_of(fcl::kSNorms, o.aggregation) << ";\n";
  out << "  DEFAULT := " << format_number(o.default_value) << (o.lock_previous ? " | NC" : "") << ";\n";
  if (o.lock_range) out << "  LOCK : RANGE;\n";
  out << "END_DEFUZZIFY\n\n";
}

void rule_block(std::ostringstream& out, const RuleBlock& b) {
  comment(out, "", b.description);
  out << "RULEBLOCK " << b.name << "\n";
  if (!b.enabled) out << "  ENABLED : FALSE;\n";
  if (b.conjunction != TNorm::None) out << "  AND : " << fcl::name_of(fcl::kTNorms, b.conjunction) << ";\n";
  if (b.disjunction != SNorm::None) out << "  OR : " << fcl::name_of(fcl::kSNorms, b.disjunction) << ";\n";
  if (b.implication != TNorm::None) out << "  ACT : " << fcl::name_of(fcl::kTNorms, b.implication) << ";\n";
  for (std::size_t r = 0; r < b.rules.size(); ++r)
    out << "  RULE " << r + 1 << " : " << rule_text(b.rules[r]) << "\n";
  out << "END_RULEBLOCK\n\n";
}

// What fuzzylite's FCL cannot carry, each with the reason.
Diagnostics refusals(const Engine& e) {
  Diagnostics why;
  const auto refuse = [&](std::string message) {
    why.push_back({"", 0, 0, "FCL cannot say this: " + message});
  };
  for (const auto& i : e.inputs)
    if (i.lock_range) refuse("input " + i.name + " locks its range (fuzzylite's FCL locks outputs only)");
  for (const auto& o : e.outputs) {
    if (o.defuzzifier.is_integral() && o.defuzzifier.resolution != 100)
      refuse("output " + o.name + " samples at resolution " + std::to_string(o.defuzzifier.resolution) +
             " (FCL gives no resolution: fuzzylite reads 100)");
    bool monotonic = false;
    for (const auto& t : o.terms) monotonic = monotonic || is_monotonic(t.type);
    if (o.defuzzifier.is_weighted() && o.defuzzifier.weighted_type == WeightedType::TakagiSugeno && monotonic)
      refuse("output " + o.name +
             " reads its monotonic terms as Takagi-Sugeno (FCL's COGS and COGSS infer "
             "Tsukamoto for them)");
  }
  for (const auto& b : e.rule_blocks)
    if (b.activation.type != ActivationType::None && b.activation.type != ActivationType::General)
      refuse("rule block " + (b.name.empty() ? std::string("(unnamed)") : b.name) + " activates by " +
             std::string(to_string(b.activation.type)) + " (FCL activates every rule)");
  return why;
}

}  // namespace

Result<std::string> write_fcl(const Engine& e) {
  if (auto why = refusals(e); !why.empty()) return why;
  std::ostringstream out;
  comment(out, "", e.description);
  out << "FUNCTION_BLOCK " << e.name << "\n\nVAR_INPUT\n";
  for (const auto& i : e.inputs) out << "  " << i.name << ": REAL;\n";
  out << "END_VAR\n\nVAR_OUTPUT\n";
  for (const auto& o : e.outputs) out << "  " << o.name << ": REAL;\n";
  out << "END_VAR\n\n";
  for (const auto& i : e.inputs) {
    comment(out, "", i.description);
    out << "FUZZIFY " << i.name << "\n";
    terms_and_range(out, i);
    out << "END_FUZZIFY\n\n";
  }
  for (const auto& o : e.outputs) output_block(out, o);
  for (const auto& b : e.rule_blocks) rule_block(out, b);
  out << "END_FUNCTION_BLOCK\n";
  return out.str();
}

}  // namespace fuzzygait::fuzzy
