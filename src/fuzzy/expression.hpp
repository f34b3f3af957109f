#pragma once
// Formulas of Function terms (fuzzylite syntax), compiled once into a small postfix program that is then
// evaluated with a fixed stack: no allocation, no string, no exception.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzygait::fuzzy::expression {

enum class Op : std::uint8_t {
  Constant, Variable, Negate, Not,
  Add, Subtract, Multiply, Divide, Modulo, Power, And, Or,
  Acos, Acosh, Asin, Asinh, Atan, Atanh, Ceil, Cos, Cosh, Exp, Abs, Floor, Log, Log10, Log1p, Round, Sin,
  Sinh, Sqrt, Tan, Tanh,
  Atan2, Fmod, Pow, Min, Max, Eq, Neq, Gt, Ge, Lt, Le,
};

struct Instruction {
  Op op = Op::Constant;
  std::uint32_t slot = 0;  // Variable: index into the values array
  double value = 0.0;      // Constant
};

inline constexpr std::size_t kMaxStackDepth = 64;

struct Program {
  std::vector<Instruction> code;
  std::size_t stack_depth = 0;
};

struct ParseError {
  std::size_t column = 0;  // 1-based, within the formula
  std::string message;
};

// Resolves a variable name to its slot in the values array, or nullopt when unknown.
using Resolver = std::function<std::optional<std::uint32_t>(std::string_view)>;

// Compiles a formula; on failure returns every error it found (at least one).
std::optional<Program> compile(std::string_view formula, const Resolver& resolve, std::vector<ParseError>& errors);

// Evaluates a compiled program over the values of its variables.
double evaluate(std::span<const Instruction> code, std::span<const double> values) noexcept;

// One operator as evaluate() applies it (a function of one or of two values; NaN for other operators):
// for evaluators of their own, such as the one over many rows at once (sugeno_rows.cpp).
double apply_unary(Op op, double a) noexcept;
double apply_binary(Op op, double a, double b) noexcept;

}  // namespace fuzzygait::fuzzy::expression
