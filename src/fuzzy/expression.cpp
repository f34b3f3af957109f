// Recursive-descent parser for fuzzylite formulas and the postfix evaluator. Precedence, from fuzzylite's
// function factory: `or` < `and` < `+ -` < `* / %` < `^` (right associative) < unary `~ !`.
#include "expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::expression {
namespace {

struct FunctionName {
  std::string_view name;
  Op op;
  int arity;
};

constexpr std::array<FunctionName, 33> kFunctions{{
    {"acos", Op::Acos, 1}, {"acosh", Op::Acosh, 1}, {"asin", Op::Asin, 1}, {"asinh", Op::Asinh, 1},
    {"atan", Op::Atan, 1}, {"atanh", Op::Atanh, 1}, {"ceil", Op::Ceil, 1}, {"cos", Op::Cos, 1},
    {"cosh", Op::Cosh, 1}, {"exp", Op::Exp, 1}, {"abs", Op::Abs, 1}, {"fabs", Op::Abs, 1},
    {"floor", Op::Floor, 1}, {"log", Op::Log, 1}, {"log10", Op::Log10, 1}, {"log1p", Op::Log1p, 1},
    {"round", Op::Round, 1}, {"sin", Op::Sin, 1}, {"sinh", Op::Sinh, 1}, {"sqrt", Op::Sqrt, 1},
    {"tan", Op::Tan, 1}, {"tanh", Op::Tanh, 1}, {"atan2", Op::Atan2, 2}, {"fmod", Op::Fmod, 2},
    {"pow", Op::Pow, 2}, {"min", Op::Min, 2}, {"max", Op::Max, 2}, {"eq", Op::Eq, 2}, {"neq", Op::Neq, 2},
    {"gt", Op::Gt, 2}, {"ge", Op::Ge, 2}, {"lt", Op::Lt, 2}, {"le", Op::Le, 2},
}};

const FunctionName* find_function(std::string_view name) {
  for (const auto& f : kFunctions)
    if (f.name == name) return &f;
  return nullptr;
}

bool is_identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

class Parser {
 public:
  Parser(std::string_view text, const Resolver& resolve, std::vector<ParseError>& errors)
      : text_(text), resolve_(resolve), errors_(errors) {}

  std::optional<Program> run() {
    skip_space();
    if (at_end()) {
      fail("expected a formula, found nothing");
      return std::nullopt;
    }
    parse_or();
    skip_space();
    if (!at_end() && !failed_) fail("expected an operator or the end of the formula");
    if (failed_) return std::nullopt;
    program_.stack_depth = max_depth_;
    if (max_depth_ > kMaxStackDepth) {
      errors_.push_back({1, "formula nests deeper than " + std::to_string(kMaxStackDepth) + " values"});
      return std::nullopt;
    }
    return std::move(program_);
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  void fail(std::string message) {
    if (!failed_) errors_.push_back({pos_ + 1, std::move(message)});
    failed_ = true;
  }
  void emit(Op op, int pops, int pushes, double value = 0.0, std::uint32_t slot = 0) {
    depth_ += pushes - pops;
    if (depth_ > static_cast<long>(max_depth_)) max_depth_ = static_cast<std::size_t>(depth_);
    program_.code.push_back({op, slot, value});
  }
  // Reads a keyword operator (`and`, `or`) if it comes next as a whole word.
  bool take_word(std::string_view word) {
    skip_space();
    if (text_.substr(pos_, word.size()) != word) return false;
    const std::size_t end = pos_ + word.size();
    if (end < text_.size() && is_identifier_char(text_[end])) return false;
    pos_ = end;
    return true;
  }
  bool take(char c) {
    skip_space();
    if (peek() != c) return false;
    ++pos_;
    return true;
  }

  void parse_or() {
    parse_and();
    while (!failed_ && take_word("or")) {
      parse_and();
      emit(Op::Or, 2, 1);
    }
  }
  void parse_and() {
    parse_additive();
    while (!failed_ && take_word("and")) {
      parse_additive();
      emit(Op::And, 2, 1);
    }
  }
  void parse_additive() {
    parse_multiplicative();
    while (!failed_) {
      if (take('+')) {
        parse_multiplicative();
        emit(Op::Add, 2, 1);
      } else if (take('-')) {
        parse_multiplicative();
        emit(Op::Subtract, 2, 1);
      } else {
        return;
      }
    }
  }
  void parse_multiplicative() {
    parse_power();
    while (!failed_) {
      Op op;
      if (take('*')) op = Op::Multiply;
      else if (take('/')) op = Op::Divide;
      else if (take('%')) op = Op::Modulo;
      else return;
      parse_power();
      emit(op, 2, 1);
    }
  }
  // Recursion is bounded: deeper nesting could not be evaluated with the fixed stack anyway, and an
  // unbounded one would overflow the parser's own stack on hostile input.
  bool enter() {
    if (++nesting_ <= static_cast<int>(kMaxStackDepth)) return true;
    fail("formula nests deeper than " + std::to_string(kMaxStackDepth) + " levels");
    return false;
  }
  void leave() { --nesting_; }
  void parse_power() {
    if (!enter()) return;
    parse_unary();
    if (!failed_ && take('^')) {
      parse_power();
      emit(Op::Power, 2, 1);
    }
    leave();
  }
  void parse_unary() {
    if (!enter()) return;
    if (take('~')) {
      parse_unary();
      emit(Op::Negate, 1, 1);
    } else if (take('!')) {
      parse_unary();
      emit(Op::Not, 1, 1);
    } else {
      parse_primary();
    }
    leave();
  }
  void parse_primary() {
    skip_space();
    if (failed_) return;
    const char c = peek();
    if (c == '(') {
      if (!enter()) return;
      ++pos_;
      parse_or();
      if (!failed_ && !take(')')) fail("expected `)`");
      leave();
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      parse_number();
    } else if (is_identifier_start(c)) {
      parse_name();
    } else if (c == '-') {
      fail("expected a value; fuzzylite formulas negate with `~`, not a unary `-`");
    } else {
      fail(at_end() ? "expected a value, found the end of the formula" : "expected a value");
    }
  }
  void parse_number() {
    const std::size_t start = pos_;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), value);
    if (ec != std::errc{}) {
      fail("expected a number");
      return;
    }
    pos_ = static_cast<std::size_t>(end - text_.data());
    if (!at_end() && is_identifier_char(text_[pos_])) {
      pos_ = start;
      fail("expected a number");
      return;
    }
    emit(Op::Constant, 0, 1, value);
  }
  void parse_name() {
    const std::size_t start = pos_;
    while (!at_end() && is_identifier_char(text_[pos_])) ++pos_;
    const std::string_view name = text_.substr(start, pos_ - start);
    if (name == "nan" || name == "inf") {
      emit(Op::Constant, 0, 1, name == "nan" ? kNaN : kInf);
      return;
    }
    if (take('(')) {
      parse_call(name, start);
      return;
    }
    if (const auto slot = resolve_(name)) {
      emit(Op::Variable, 0, 1, 0.0, *slot);
      return;
    }
    pos_ = start;
    fail("unknown variable `" + std::string(name) + "`; expected x, an input or an output variable, or a number");
  }
  void parse_call(std::string_view name, std::size_t start) {
    const FunctionName* function = find_function(name);
    if (function == nullptr) {
      pos_ = start;
      fail("unknown function `" + std::string(name) + "`");
      return;
    }
    int arguments = 0;
    if (!take(')')) {
      do {
        parse_or();
        ++arguments;
      } while (!failed_ && take(','));
      if (!failed_ && !take(')')) fail("expected `,` or `)`");
    }
    if (failed_) return;
    if (arguments != function->arity) {
      pos_ = start;
      fail("function `" + std::string(name) + "` takes " + std::to_string(function->arity) +
           " argument(s), found " + std::to_string(arguments));
      return;
    }
    emit(function->op, function->arity, 1);
  }

  std::string_view text_;
  const Resolver& resolve_;
  std::vector<ParseError>& errors_;
  std::size_t pos_ = 0;
  bool failed_ = false;
  int nesting_ = 0;
  long depth_ = 0;
  std::size_t max_depth_ = 0;
  Program program_;
};

double unary(Op op, double a) {
  switch (op) {
    case Op::Negate: return -a;
    case Op::Not: return ops::is_eq(a, 0.0) ? 1.0 : 0.0;
    case Op::Acos: return std::acos(a);
    case Op::Acosh: return std::acosh(a);
    case Op::Asin: return std::asin(a);
    case Op::Asinh: return std::asinh(a);
    case Op::Atan: return std::atan(a);
    case Op::Atanh: return std::atanh(a);
    case Op::Ceil: return std::ceil(a);
    case Op::Cos: return std::cos(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Exp: return std::exp(a);
    case Op::Abs: return std::fabs(a);
    case Op::Floor: return std::floor(a);
    case Op::Log: return std::log(a);
    case Op::Log10: return std::log10(a);
    case Op::Log1p: return std::log1p(a);
    case Op::Round: return std::round(a);
    case Op::Sin: return std::sin(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Tan: return std::tan(a);
    case Op::Tanh: return std::tanh(a);
    default: return kNaN;
  }
}

double binary(Op op, double a, double b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Subtract: return a - b;
    case Op::Multiply: return a * b;
    case Op::Divide: return a / b;
    case Op::Modulo: case Op::Fmod: return std::fmod(a, b);
    case Op::Power: case Op::Pow: return std::pow(a, b);
    case Op::And: return (ops::is_eq(a, 1.0) && ops::is_eq(b, 1.0)) ? 1.0 : 0.0;
    case Op::Or: return (ops::is_eq(a, 1.0) || ops::is_eq(b, 1.0)) ? 1.0 : 0.0;
    case Op::Atan2: return std::atan2(a, b);
    case Op::Min: return ops::min(a, b);
    case Op::Max: return ops::max(a, b);
    case Op::Eq: return ops::is_eq(a, b) ? 1.0 : 0.0;
    case Op::Neq: return ops::is_eq(a, b) ? 0.0 : 1.0;
    case Op::Gt: return ops::is_gt(a, b) ? 1.0 : 0.0;
    case Op::Ge: return ops::is_ge(a, b) ? 1.0 : 0.0;
    case Op::Lt: return ops::is_lt(a, b) ? 1.0 : 0.0;
    case Op::Le: return ops::is_le(a, b) ? 1.0 : 0.0;
    default: return kNaN;
  }
}

}  // namespace

std::optional<Program> compile(std::string_view formula, const Resolver& resolve, std::vector<ParseError>& errors) {
  return Parser(formula, resolve, errors).run();
}

double apply_unary(Op op, double a) noexcept { return unary(op, a); }
double apply_binary(Op op, double a, double b) noexcept { return binary(op, a, b); }

// One dispatch per instruction: the operators written out in the one switch (the compiler turns it into a
// jump table), the stack a fixed array, the operands read through raw pointers.
double evaluate(std::span<const Instruction> code, std::span<const double> values) noexcept {
  double stack[kMaxStackDepth];
  double* top = stack;  // one past the top; the compiler proved the depth fits and every operator has its operands
  const double* slot = values.data();
  for (const Instruction& instruction : code) {
    double& a = top[-1];
    switch (instruction.op) {
      case Op::Constant: *top++ = instruction.value; break;
      case Op::Variable: *top++ = slot[instruction.slot]; break;
      case Op::Negate: a = -a; break;
      case Op::Not: a = ops::is_eq(a, 0.0) ? 1.0 : 0.0; break;
      case Op::Abs: a = std::fabs(a); break;
      case Op::Sin: a = std::sin(a); break;
      case Op::Cos: a = std::cos(a); break;
      case Op::Exp: a = std::exp(a); break;
      case Op::Sqrt: a = std::sqrt(a); break;
      case Op::Acos: case Op::Acosh: case Op::Asin: case Op::Asinh: case Op::Atan: case Op::Atanh: case Op::Ceil:
      case Op::Cosh: case Op::Floor: case Op::Log: case Op::Log10: case Op::Log1p: case Op::Round: case Op::Sinh:
      case Op::Tan: case Op::Tanh:
        a = unary(instruction.op, a);
        break;
      case Op::Add: top[-2] += a, --top; break;
      case Op::Subtract: top[-2] -= a, --top; break;
      case Op::Multiply: top[-2] *= a, --top; break;
      case Op::Divide: top[-2] /= a, --top; break;
      default:
        top[-2] = binary(instruction.op, top[-2], a);
        --top;
        break;
    }
  }
  return top == stack + 1 ? stack[0] : kNaN;
}

}  // namespace fuzzygait::fuzzy::expression
