#pragma once
// Pieces of the generated C (c_code.cpp): numbers as literals that read back as the same double, and Function
// terms' formulas as C expressions.
#include <string>

#include "expression.hpp"

namespace fuzzygait::fuzzy::detail {

// A double as a C literal that reads back as the same double (NAN, INFINITY for the others).
std::string c_number(double v);

// A formula's postfix program as one fully parenthesized C99 expression over `sl[]`, the formula slots
// (formula_slots.hpp: x, the inputs, the outputs), each operator as expression.cpp applies it; it calls the
// generated runtime's fg_min, fg_max, fg_is_* and fgx_* helpers (c_code_runtime.hpp) and <math.h>.
std::string c_formula(const expression::Program& program);

}  // namespace fuzzygait::fuzzy::detail
