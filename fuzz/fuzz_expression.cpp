// Fuzzes the compiler and evaluator of Function-term formulas. Invariants: a rejected formula has at
// least one error with a column inside it (or just past its end); an accepted one fits the evaluator's
// fixed stack and evaluates (to any double, NaN included) for ordinary and extreme variable values.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "expression.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace fuzzygait::fuzzy;
using fuzzygait::fuzzing::require;

// The names a Function term's formula may use: x (the membership argument) and engine variables.
std::optional<std::uint32_t> resolve(std::string_view name) {
  if (name == "x") return 0;
  if (name == "alpha") return 1;
  if (name == "delta") return 2;
  if (name == "velocity") return 3;
  return std::nullopt;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view formula(reinterpret_cast<const char*>(data), size);
  std::vector<expression::ParseError> errors;
  const auto program = expression::compile(formula, resolve, errors);
  if (!program) {
    require(!errors.empty(), "a rejected formula has no error");
    for (const auto& e : errors)
      require(e.column >= 1 && e.column <= formula.size() + 1, "an error's column is outside the formula");
    return 0;
  }
  require(program->stack_depth <= expression::kMaxStackDepth, "an accepted formula overflows the stack");
  require(!program->code.empty(), "an accepted formula has no code");
  const double value_sets[][4] = {{0.5, -1.0, 1.0, 2.0}, {0.0, 0.0, 0.0, 0.0}, {kInf, -kInf, std::nan(""), 1e308}};
  for (const auto& values : value_sets) (void)expression::evaluate(program->code, values);
  return 0;
}
