// Standalone C99 for the engines on the flat paths in closed form (c_code.hpp): the compiled controller's
// plans (fast_path.hpp, sugeno_path.hpp) written out as straight-line code, every number at full precision.
#include "fuzzygait/fuzzy/c_code.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "c_code_runtime.hpp"
#include "c_formula.hpp"
#include "compiled.hpp"
#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::fuzzy {
namespace {

using detail::ControllerData;
using detail::FastPlan;
using detail::SugenoPlan;

using detail::c_formula;
std::string number(double v) { return detail::c_number(v); }

bool is_identifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Names in comments: nothing that could end the comment.
std::string comment_text(std::string text) {
  for (std::size_t at = text.find("*/"); at != std::string::npos; at = text.find("*/"))
    text.replace(at, 2, "* /");
  return text;
}

std::string mu(std::uint32_t slot) {
  return "mu[" + std::to_string(slot) + "]";
}

std::string norm_function(TNorm norm) {
  switch (norm) {
    case TNorm::Minimum:
      return "fg_minimum";
    case TNorm::AlgebraicProduct:
      return "fg_algebraic_product";
    case TNorm::BoundedDifference:
      return "fg_bounded_difference";
    case TNorm::DrasticProduct:
      return "fg_drastic_product";
    case TNorm::EinsteinProduct:
      return "fg_einstein_product";
    case TNorm::HamacherProduct:
      return "fg_hamacher_product";
    case TNorm::NilpotentMinimum:
      return "fg_nilpotent_minimum";
    case TNorm::None:
      break;
  }
  return "";
}

std::string norm_function(SNorm norm) {
  switch (norm) {
    case SNorm::Maximum:
      return "fg_maximum";
    case SNorm::AlgebraicSum:
      return "fg_algebraic_sum";
    case SNorm::BoundedSum:
      return "fg_bounded_sum";
    case SNorm::DrasticSum:
      return "fg_drastic_sum";
    case SNorm::EinsteinSum:
      return "fg_einstein_sum";
    case SNorm::HamacherSum:
      return "fg_hamacher_sum";
    case SNorm::NilpotentMaximum:
      return "fg_nilpotent_maximum";
    case SNorm::NormalizedSum:
      return "fg_normalized_sum";
    case SNorm::UnboundedSum:
      return "fg_unbounded_sum";
    case SNorm::None:
      break;
  }
  return "";
}

std::string hedged(Hedge h, const std::string& x) {
  switch (h) {
    case Hedge::Any:
      return "1.0";
    case Hedge::Not:
      return "fg_not(" + x + ")";
    case Hedge::Seldom:
      return "fg_seldom(" + x + ")";
    case Hedge::Somewhat:
      return "fg_somewhat(" + x + ")";
    case Hedge::Very:
      return "fg_very(" + x + ")";
    case Hedge::Extremely:
      return "fg_extremely(" + x + ")";
  }
  return x;
}

// shape_membership (or fast_shapes.hpp's membership for the shapes it writes out) of x.
std::string membership(const FastPlan::Term& t) {
  const auto p = [&](int k) { return number(t.p[k]); };
  const std::string h = number(t.height);
  const auto scaled = [&](const std::string& v) { return t.height == 1.0 ? v : h + " * " + v; };
  switch (t.shape) {
    case FastPlan::Shape::Triangle:
      return scaled("fg_triangle_k(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + number(t.rise) + ", " +
                    number(t.fall) + ")");
    case FastPlan::Shape::RampUp:
      return scaled("fg_ramp_up_k(x, " + p(0) + ", " + p(1) + ", " + number(t.rise) + ")");
    case FastPlan::Shape::RampDown:
      return scaled("fg_ramp_down_k(x, " + p(0) + ", " + p(1) + ", " + number(t.fall) + ")");
    case FastPlan::Shape::Trapezoid:
      return scaled("fg_trapezoid_k(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + p(3) + ", " +
                    number(t.rise) + ", " + number(t.fall) + ")");
    case FastPlan::Shape::Other:
      break;
  }
  switch (t.type) {
    case TermType::Bell:
      return "fg_bell(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + h + ")";
    case TermType::Binary:
      return "fg_binary(x, " + p(0) + ", " + p(1) + ", " + h + ")";
    case TermType::Concave:
      return h + " * fg_concave(x, " + p(0) + ", " + p(1) + ")";
    case TermType::Constant:
      return p(0);
    case TermType::Cosine:
      return "fg_cosine(x, " + p(0) + ", " + p(1) + ", " + h + ")";
    case TermType::Gaussian:
      return "fg_gaussian(x, " + p(0) + ", " + p(1) + ", " + h + ")";
    case TermType::GaussianProduct:
      return "fg_gaussian_product(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + p(3) + ", " + h + ")";
    case TermType::PiShape:
      return h + " * fg_s_shape(x, " + p(0) + ", " + p(1) + ") * fg_z_shape(x, " + p(2) + ", " + p(3) + ")";
    case TermType::Ramp:
      return h + " * fg_ramp(x, " + p(0) + ", " + p(1) + ")";
    case TermType::Rectangle:
      return "fg_rectangle(x, " + p(0) + ", " + p(1) + ", " + h + ")";
    case TermType::SShape:
      return h + " * fg_s_shape(x, " + p(0) + ", " + p(1) + ")";
    case TermType::Sigmoid:
      return h + " * fg_sigmoid(x, " + p(0) + ", " + p(1) + ")";
    case TermType::SigmoidDifference:
      return h + " * fabs(fg_sigmoid(x, " + p(0) + ", " + p(1) + ") - fg_sigmoid(x, " + p(3) + ", " + p(2) +
             "))";
    case TermType::SigmoidProduct:
      return h + " * fg_sigmoid(x, " + p(0) + ", " + p(1) + ") * fg_sigmoid(x, " + p(3) + ", " + p(2) + ")";
    case TermType::Spike:
      return "fg_spike(x, " + p(0) + ", " + p(1) + ", " + h + ")";
    case TermType::Trapezoid:
      return h + " * fg_trapezoid(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + p(3) + ")";
    case TermType::Triangle:
      return h + " * fg_triangle(x, " + p(0) + ", " + p(1) + ", " + p(2) + ")";
    case TermType::ZShape:
      return h + " * fg_z_shape(x, " + p(0) + ", " + p(1) + ")";
    case TermType::Discrete:
    case TermType::Function:
    case TermType::Linear:
      break;
  }
  return "NAN";
}

class Writer {
 public:
  Writer(const Engine& engine, const ControllerData& d, const CCodeOptions& options)
      : engine_(engine),
        d_(d),
        options_(options),
        plan_(d.sugeno ? d.sugeno_plan.antecedents : d.fast_plan) {}

  CCode run() {
    CCode code;
    code.header = header();
    std::string& s = code.source;
    s += "/* " + comment_text(engine_.name.empty() ? "controller" : engine_.name) +
         ": generated by `fuzzygait fuzzy compile`; evaluates as fuzzygait::fuzzy::Controller::evaluate "
         "does. */\n";
    s += "#include <math.h>\n";
    if (!options_.header_name.empty()) {
      s += "#include \"" + options_.header_name + "\"\n";
    } else {
      s += "void " + options_.prefix + "_evaluate(" + signature() + ");\n";
    }
    s += detail::kCRuntime;
    s += "\nvoid " + options_.prefix + "_evaluate(" + signature() + ") {\n";
    const std::size_t slots = plan_.terms.size() + plan_.derived.size();
    s += "  double mu[" + std::to_string(slots > 0 ? slots : 1) + "];\n";
    s += "  double v[" + std::to_string(!plan_.inputs.empty() ? plan_.inputs.size() : 1) + "];\n";
    const std::size_t degrees = d_.sugeno ? d_.sugeno_plan.degree_count : plan_.rules.size();
    s += "  double g[" + std::to_string(degrees > 0 ? degrees : 1) + "];\n";
    s += "  double x;\n";
    const bool formulas = d_.sugeno && d_.sugeno_plan.has_functions;
    if (formulas)  // formula slots: x (the conclusion's degree), the inputs, the outputs so far
      s += "  double sl[" + std::to_string(d_.sugeno_plan.slot_count) + "];\n";
    inputs(s);
    if (formulas) formula_slots(s);
    rules(s);
    if (d_.sugeno) {
      hedged_degrees(s);
      sugeno_outputs(s);
    } else {
      additive_outputs(s);
    }
    s += "  (void)x;\n  (void)v;\n  (void)g;\n  (void)mu;\n  (void)outputs;\n}\n";
    return code;
  }

 private:
  // float inputs and outputs (CCodeOptions::single_precision): the arithmetic stays in double.
  std::string signature() const {
    const std::string real = options_.single_precision ? "float" : "double";
    return "const " + real + "* inputs, " + real + "* outputs";
  }

  std::string header() const {
    const std::string& p = options_.prefix;
    std::string guard = p;
    for (char& c : guard) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string h = "/* " + comment_text(engine_.name.empty() ? "controller" : engine_.name) +
                    ": generated by `fuzzygait fuzzy compile`. */\n";
    h += "#ifndef " + guard + "_EVALUATE_H\n#define " + guard + "_EVALUATE_H\n\n";
    h += "#define " + p + "_INPUT_COUNT " + std::to_string(engine_.inputs.size()) + "\n";
    h += "#define " + p + "_OUTPUT_COUNT " + std::to_string(engine_.outputs.size()) + "\n\n";
    h += "/* inputs[" + p + "_INPUT_COUNT], in this order:\n";
    for (std::size_t i = 0; i < engine_.inputs.size(); ++i)
      h += " *   " + std::to_string(i) + ": " + comment_text(engine_.inputs[i].name) + " [" +
           number(engine_.inputs[i].minimum) + ", " + number(engine_.inputs[i].maximum) + "]\n";
    h += " * outputs[" + p + "_OUTPUT_COUNT], in this order:\n";
    for (std::size_t o = 0; o < engine_.outputs.size(); ++o)
      h += " *   " + std::to_string(o) + ": " + comment_text(engine_.outputs[o].name) + " [" +
           number(engine_.outputs[o].minimum) + ", " + number(engine_.outputs[o].maximum) + "]\n";
    h += " * outputs is in/out: it holds the previous values (read by lock-previous when no rule fires; NaN: "
         "none;\n"
         " * disabled outputs keep theirs) and receives the new ones. */\n";
    h += "void " + p + "_evaluate(" + signature() + ");\n\n#endif\n";
    return h;
  }

  void inputs(std::string& s) const {
    for (std::size_t i = 0; i < plan_.inputs.size(); ++i) {
      const FastPlan::Input& input = plan_.inputs[i];
      const std::string in = "inputs[" + std::to_string(i) + "]";
      s += "  /* " + comment_text(engine_.inputs[i].name) + " */\n";
      s += "  x = " +
           (input.lock_range
                ? "fg_bound(" + in + ", " + number(input.minimum) + ", " + number(input.maximum) + ")"
                : in) +
           ";\n";
      s += "  v[" + std::to_string(i) + "] = x;\n";
      if (input.term_count == 0) continue;
      s += "  if (isnan(x)) {\n";
      for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t)
        s += "    " + mu(t) + " = NAN;\n";
      s += "  } else {\n";
      for (std::uint32_t t = input.first_term; t < input.first_term + input.term_count; ++t)
        s += "    " + mu(t) + " = " + membership(plan_.terms[t]) + ";\n";
      s += "  }\n";
    }
    for (std::size_t k = 0; k < plan_.derived.size(); ++k) {
      const FastPlan::Derived& slot = plan_.derived[k];
      std::string value = slot.base == FastPlan::kNoBase ? "1.0" : mu(slot.base);
      for (std::uint32_t h = slot.first_hedge; h < slot.first_hedge + slot.hedge_count; ++h)
        value = hedged(plan_.hedges[h], value);
      s += "  " + mu(static_cast<std::uint32_t>(plan_.terms.size() + k)) + " = " + value + ";\n";
    }
  }

  // The inputs as read (v), then the outputs: their previous values until each is computed, as the engine's
  // Function terms see them.
  void formula_slots(std::string& s) const {
    const std::size_t n = plan_.inputs.size();
    s += "  sl[0] = 0.0;\n";
    for (std::size_t i = 0; i < n; ++i)
      s += "  sl[" + std::to_string(1 + i) + "] = v[" + std::to_string(i) + "];\n";
    for (std::size_t o = 0; o < engine_.outputs.size(); ++o)
      s += "  sl[" + std::to_string(1 + n + o) + "] = outputs[" + std::to_string(o) + "];\n";
  }

  // Each rule's gated degree: w * (mu op mu op ...), 0 below fuzzylite's activation threshold.
  void rules(std::string& s) const {
    for (std::size_t r = 0; r < plan_.rules.size(); ++r) {
      const FastPlan::Rule& rule = plan_.rules[r];
      const std::uint32_t* operand = plan_.operands.data() + rule.first_operand;
      std::string degree = mu(operand[0]);
      const std::string op = rule.op == FastPlan::Op::And  ? norm_function(rule.conjunction)
                             : rule.op == FastPlan::Op::Or ? norm_function(rule.disjunction)
                                                           : "";
      for (std::uint32_t k = 1; k < rule.operand_count; ++k)
        degree = op + "(" + degree + ", " + mu(operand[k]) + ")";
      if (rule.weight != 1.0) degree = number(rule.weight) + " * " + degree;
      s += "  g[" + std::to_string(r) + "] = fg_gate(" + degree + ");\n";
    }
  }

  // Rules with consequent hedges: the rule's degree modified in place, conclusion after conclusion, each
  // conclusion's degree in its own slot (as sugeno_path.cpp's hedged_degrees).
  void hedged_degrees(std::string& s) const {
    const SugenoPlan& plan = d_.sugeno_plan;
    for (const SugenoPlan::HedgedRule& rule : plan.hedged_rules) {
      std::string w = "g[" + std::to_string(rule.rule) + "]";
      for (std::uint32_t k = rule.first; k < rule.first + rule.count; ++k) {
        const SugenoPlan::HedgedConclusion& conclusion = plan.hedged_conclusions[k];
        for (std::uint32_t h = conclusion.first_hedge; h < conclusion.first_hedge + conclusion.hedge_count;
             ++h)
          w = hedged(plan.hedges[h], w);
        s += "  g[" + std::to_string(conclusion.slot) + "] = " + w + ";\n";
        w = "g[" + std::to_string(conclusion.slot) + "]";
      }
    }
  }

  void finish(std::string& s, std::size_t o, const std::string& fired, const std::string& sum,
              const std::string& weights, bool weighted_sum, double minimum, double maximum,
              double default_value, bool lock_range, bool lock_previous) const {
    const std::string out = "outputs[" + std::to_string(o) + "]";
    s += "    if (" + fired + ") {\n      r = " + (weighted_sum ? sum : sum + " / " + weights) +
         ";\n    } else {\n";
    s += "      r = " +
         (lock_previous ? "isfinite(" + out + ") ? " + out + " : " + number(default_value)
                        : number(default_value)) +
         ";\n    }\n";
    if (lock_range) s += "    r = fg_bound(r, " + number(minimum) + ", " + number(maximum) + ");\n";
    s += "    " + out + " = " + (options_.single_precision ? "(float)r" : "r") + ";\n";
    if (d_.sugeno && d_.sugeno_plan.has_functions)
      s += "    sl[" + std::to_string(1 + plan_.inputs.size() + o) + "] = r;\n";
    s += "  }\n";
  }

  void additive_outputs(std::string& s) const {
    const FastPlan& plan = d_.fast_plan;
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
      const FastPlan::Output& output = plan.outputs[o];
      s += "  /* " + comment_text(engine_.outputs[o].name) + " */\n";
      if (!output.enabled) {
        s += "  /* disabled: keeps its value */\n";
        continue;
      }
      s += "  {\n    double moment = 0.0, area = 0.0, r;\n    int fired = 0;\n";
      for (std::size_t r = 0; r < plan.rules.size(); ++r) {
        const FastPlan::Rule& rule = plan.rules[r];
        for (std::uint32_t c = rule.first_conclusion; c < rule.first_conclusion + rule.conclusion_count;
             ++c) {
          const FastPlan::Conclusion& conclusion = plan.conclusions[c];
          if (conclusion.output != o) continue;
          const std::string gr = "g[" + std::to_string(r) + "]";
          s += "    moment += " + gr + " * " + number(conclusion.moment) + ";\n";
          s += "    area += " + gr + " * " + number(conclusion.area) + ";\n";
          s += "    fired += " + gr + " > 0.0;\n";
        }
      }
      finish(s, o, "fired > 0", "moment", "area", output.weighted_sum, output.minimum, output.maximum,
             output.default_value, output.lock_range, output.lock_previous);
    }
  }

  void sugeno_outputs(std::string& s) const {
    const SugenoPlan& plan = d_.sugeno_plan;
    for (std::size_t l = 0; l < plan.linears.size(); ++l) {
      const double* p = plan.coefficients.data() + plan.linears[l].first_coefficient;
      const std::uint32_t n = plan.linears[l].coefficient_count;
      s += "  const double linear" + std::to_string(l) + " = ";
      std::string sum = "0.0";
      for (std::uint32_t i = 0; i + 1 < n; ++i)
        sum = "(" + sum + " + " + number(p[i]) + " * v[" + std::to_string(i) + "])";
      s += sum + " + " + number(p[n - 1]) + ";\n";
    }
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
      const SugenoPlan::Output& output = plan.outputs[o];
      s += "  /* " + comment_text(engine_.outputs[o].name) + " */\n";
      if (!output.enabled) {
        s += "  /* disabled: keeps its value */\n";
        continue;
      }
      s += "  {\n    double r;\n";
      const std::uint32_t end = output.first_conclusion + output.conclusion_count;
      if (output.constants_only) {  // four interleaved partial sums, as sugeno_path.cpp's constant_sums
        s += "    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, w0 = 0.0, w1 = 0.0, w2 = 0.0, w3 = 0.0, "
             "sum, weights;\n";
        for (std::uint32_t c = output.first_conclusion; c < end; ++c) {
          const std::string lane = std::to_string((c - output.first_conclusion) % 4);
          const std::string gr = "g[" + std::to_string(plan.conclusion_rules[c]) + "]";
          s += "    s" + lane + " += " + gr + " * " + number(plan.conclusion_values[c]) + ";\n";
          s += "    w" + lane + " += " + gr + ";\n";
        }
        s += "    sum = (s0 + s1) + (s2 + s3);\n    weights = (w0 + w1) + (w2 + w3);\n";
        finish(s, o, "weights > 0.0", "sum", "weights", output.weighted_sum, output.minimum, output.maximum,
               output.default_value, output.lock_range, output.lock_previous);
        continue;
      }
      s += "    double sum = 0.0, weights = 0.0;\n    int fired = 0;\n";
      for (std::uint32_t c = output.first_conclusion; c < end; ++c) {
        const std::string gr = "g[" + std::to_string(plan.conclusion_rules[c]) + "]";
        const std::string w = "g[" + std::to_string(plan.conclusion_degrees[c]) + "]";
        const SugenoPlan::Consequent kind = plan.conclusion_kinds[c];
        std::string z = kind == SugenoPlan::Consequent::Linear ? "linear" + std::to_string(plan.conclusion_index[c])
                                                                : number(plan.conclusion_values[c]);
        std::string at;  // a Function term is evaluated at x = the conclusion's degree
        if (kind == SugenoPlan::Consequent::Function) {
          at = "      sl[0] = " + w + ";\n";
          z = c_formula(d_.programs[plan.conclusion_index[c]]);
        }
        s += "    if (" + gr + " > 0.0) {\n" + at + "      sum += " + w + " * " + z + ";\n      weights += " + w +
             ";\n      ++fired;\n    }\n";
      }
      finish(s, o, "fired > 0", "sum", "weights", output.weighted_sum, output.minimum, output.maximum,
             output.default_value, output.lock_range, output.lock_previous);
    }
  }

  const Engine& engine_;
  const ControllerData& d_;
  const CCodeOptions& options_;
  const FastPlan& plan_;
};

// Why an engine is not on a flat path in closed form: the first reason found.
std::string refusal(const Engine& engine, const ControllerData& d) {
  for (std::size_t o = 0; o < engine.outputs.size(); ++o) {
    const OutputVariable& output = engine.outputs[o];
    const detail::CompiledOutput& compiled = d.outputs[o];
    if (compiled.method == OutputMethod::Sampled || compiled.method == OutputMethod::ExactMinMax)
      return "output " + output.name + " is defuzzified by " +
             std::string(to_string(output.defuzzifier.type)) + " over its aggregate (aggregation " +
             std::string(to_string(output.aggregation)) +
             "), sampled: only additive Mamdani outputs (unbounded sum of products, Centroid) and weighted "
             "Takagi-Sugeno outputs compile to C";
    for (const Term& term : output.terms) {
      if (output.defuzzifier.is_weighted() && term.type != TermType::Constant &&
          term.type != TermType::Linear && term.type != TermType::Function)
        return "output " + output.name + " has the " + std::string(to_string(term.type)) + " term " +
               term.name + " under " + std::string(to_string(output.defuzzifier.type)) +
               " (Tsukamoto): only Constant, Linear and Function Takagi-Sugeno terms compile to C";
    }
  }
  for (const RuleBlock& block : engine.rule_blocks)
    if (block.activation.type != ActivationType::None && block.activation.type != ActivationType::General)
      return "rule block " + block.name + " activates by " + std::string(to_string(block.activation.type)) +
             ": only General activation compiles to C";
  for (const InputVariable& input : engine.inputs)
    for (const Term& term : input.terms)
      if (term.type == TermType::Function || term.type == TermType::Linear || term.type == TermType::Discrete)
        return "input " + input.name + " has the " + std::string(to_string(term.type)) + " term " +
               term.name + ": only shapes of the input alone compile to C";
  if (d.input_term_count > FastPlan::kMaxTerms)
    return "more than " + std::to_string(FastPlan::kMaxTerms) + " input terms";
  return "some rule is not a chain of one operator over `input is [hedges] term` or `any`, reads an output "
         "or "
         "(Mamdani) has consequent hedges: only such rules compile to C";
}

}  // namespace

Result<CCode> write_c(const Engine& engine, const CCodeOptions& options, const std::string& file) {
  const auto fail = [&](std::string message) {
    return Result<CCode>(Diagnostics{{file, 0, 0, std::move(message)}});
  };
  if (!is_identifier(options.prefix))
    return fail("the prefix `" + options.prefix + "` is not a C identifier");
  auto controller = Controller::build(engine);
  if (!controller) {
    Diagnostics errors = controller.errors();
    for (auto& e : errors)
      if (e.file.empty()) e.file = file;
    return errors;
  }
  const ControllerData& d = detail::controller_data(*controller);
  if (d.sugeno) {
    for (const SugenoPlan::Linear& linear : d.sugeno_plan.linears)
      if (linear.coefficient_count > d.inputs.size() + 1)
        return fail(
            "cannot compile to C: a Linear term has more coefficients than the inputs and a constant");
  } else if (!d.fast) {
    return fail("cannot compile to C: " + refusal(engine, d));
  }
  return Writer(engine, d, options).run();
}

namespace detail {
const ControllerData& controller_data(const Controller& controller) {
  return *controller.data_;
}
}  // namespace detail

}  // namespace fuzzygait::fuzzy
