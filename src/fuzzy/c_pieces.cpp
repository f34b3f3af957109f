// Pieces of the generated C for `fuzzy compile` (c_pieces.hpp).
#include "c_pieces.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace fuzzygait::fuzzy::detail {

std::string c_number(double v) {
  if (std::isnan(v)) return "NAN";
  if (std::isinf(v)) return v > 0 ? "INFINITY" : "(-INFINITY)";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string text = buffer;
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return v < 0 ? "(" + text + ")" : text;
}

// Names in comments: nothing that could end the comment.
std::string c_comment(std::string text) {
  for (std::size_t at = text.find("*/"); at != std::string::npos; at = text.find("*/"))
    text.replace(at, 2, "* /");
  return text;
}

std::string c_slot(std::uint32_t slot) {
  return "mu[" + std::to_string(slot) + "]";
}

std::string c_norm(TNorm norm) {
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

std::string c_norm(SNorm norm) {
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

std::string c_hedged(Hedge h, const std::string& x) {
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
std::string c_membership(const detail::FastPlan::Term& t) {
  const auto p = [&](int k) { return c_number(t.p[k]); };
  const std::string h = c_number(t.height);
  const auto scaled = [&](const std::string& v) { return t.height == 1.0 ? v : h + " * " + v; };
  switch (t.shape) {
    case detail::FastPlan::Shape::Triangle:
      return scaled("fg_triangle_k(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + c_number(t.rise) + ", " +
                    c_number(t.fall) + ")");
    case detail::FastPlan::Shape::RampUp:
      return scaled("fg_ramp_up_k(x, " + p(0) + ", " + p(1) + ", " + c_number(t.rise) + ")");
    case detail::FastPlan::Shape::RampDown:
      return scaled("fg_ramp_down_k(x, " + p(0) + ", " + p(1) + ", " + c_number(t.fall) + ")");
    case detail::FastPlan::Shape::Trapezoid:
      return scaled("fg_trapezoid_k(x, " + p(0) + ", " + p(1) + ", " + p(2) + ", " + p(3) + ", " +
                    c_number(t.rise) + ", " + c_number(t.fall) + ")");
    case detail::FastPlan::Shape::Other:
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

std::string c_read_input(std::size_t i, const std::string& name, bool lock_range, double minimum, double maximum) {
  const std::string in = "inputs[" + std::to_string(i) + "]";
  std::string s = "  /* " + c_comment(name) + " */\n  x = ";
  s += lock_range ? "fg_bound(" + in + ", " + c_number(minimum) + ", " + c_number(maximum) + ")" : in;
  s += ";\n  v[" + std::to_string(i) + "] = x;\n";
  return s;
}

std::string c_output_result(std::size_t o, const std::string& fired, const std::string& value, const COutputResult& output,
                            bool single_precision) {
  const std::string out = "outputs[" + std::to_string(o) + "]";
  std::string s = "    if (" + fired + ") {\n      r = " + value + ";\n    } else {\n      r = ";
  s += output.lock_previous ? "isfinite(" + out + ") ? " + out + " : " + c_number(output.default_value)
                            : c_number(output.default_value);
  s += ";\n    }\n";
  if (output.lock_range) s += "    r = fg_bound(r, " + c_number(output.minimum) + ", " + c_number(output.maximum) + ");\n";
  s += "    " + out + " = " + (single_precision ? "(float)r" : "r") + ";\n";
  return s;
}

namespace {

// expression.cpp's unary operators: math.h's functions, and `!` as fuzzylite's (1 where the value is 0).
const char* unary_function(expression::Op op) {
  using expression::Op;
  switch (op) {
    case Op::Negate: return "-";
    case Op::Not: return "fgx_not";
    case Op::Acos: return "acos";
    case Op::Acosh: return "acosh";
    case Op::Asin: return "asin";
    case Op::Asinh: return "asinh";
    case Op::Atan: return "atan";
    case Op::Atanh: return "atanh";
    case Op::Ceil: return "ceil";
    case Op::Cos: return "cos";
    case Op::Cosh: return "cosh";
    case Op::Exp: return "exp";
    case Op::Abs: return "fabs";
    case Op::Floor: return "floor";
    case Op::Log: return "log";
    case Op::Log10: return "log10";
    case Op::Log1p: return "log1p";
    case Op::Round: return "round";
    case Op::Sin: return "sin";
    case Op::Sinh: return "sinh";
    case Op::Sqrt: return "sqrt";
    case Op::Tan: return "tan";
    case Op::Tanh: return "tanh";
    default: return nullptr;
  }
}

// expression.cpp's binary operators, with membership.hpp's comparisons (1e-6) for the logical ones.
std::string binary_expression(expression::Op op, const std::string& a, const std::string& b) {
  using expression::Op;
  const auto infix = [&](const char* o) { return "(" + a + " " + o + " " + b + ")"; };
  const auto call = [&](const char* f) { return std::string(f) + "(" + a + ", " + b + ")"; };
  switch (op) {
    case Op::Add: return infix("+");
    case Op::Subtract: return infix("-");
    case Op::Multiply: return infix("*");
    case Op::Divide: return infix("/");
    case Op::Modulo: case Op::Fmod: return call("fmod");
    case Op::Power: case Op::Pow: return call("pow");
    case Op::And: return call("fgx_and");
    case Op::Or: return call("fgx_or");
    case Op::Atan2: return call("atan2");
    case Op::Min: return call("fg_min");
    case Op::Max: return call("fg_max");
    case Op::Eq: return "(double)" + call("fg_is_eq");
    case Op::Neq: return "(double)!" + call("fg_is_eq");
    case Op::Gt: return "(double)" + call("fg_is_gt");
    case Op::Ge: return "(double)" + call("fg_is_ge");
    case Op::Lt: return "(double)" + call("fg_is_lt");
    case Op::Le: return "(double)" + call("fg_is_le");
    default: return "NAN";
  }
}

}  // namespace

std::string c_formula(const expression::Program& program) {
  using expression::Op;
  std::vector<std::string> stack;
  const auto pop = [&stack] {
    std::string top = std::move(stack.back());
    stack.pop_back();
    return top;
  };
  const auto call = [](const char* f, const std::string& a) { return std::string(f) + "(" + a + ")"; };
  for (const expression::Instruction& in : program.code) {
    switch (in.op) {
      case Op::Constant: stack.push_back(c_number(in.value)); continue;
      case Op::Variable: stack.push_back("sl[" + std::to_string(in.slot) + "]"); continue;
      default: break;
    }
    if (const char* f = unary_function(in.op)) {
      stack.back() = call(f, stack.back());
      continue;
    }
    const std::string b = pop();
    const std::string a = pop();
    stack.push_back(binary_expression(in.op, a, b));
  }
  return stack.size() == 1 ? stack.front() : "NAN";
}

}  // namespace fuzzygait::fuzzy::detail
