// Function terms' formulas as C expressions for `fuzzy compile` (c_formula.hpp).
#include "c_formula.hpp"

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
