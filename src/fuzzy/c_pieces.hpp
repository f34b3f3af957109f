#pragma once
// Pieces of the generated C (c_code.cpp, c_general.cpp): numbers as literals that read back as the same
// double, norms, hedges and membership shapes as calls into the generated runtime (c_code_runtime.hpp), and
// Function terms' formulas as C expressions.
#include <cstdint>
#include <string>

#include "expression.hpp"
#include "fast_path.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::detail {

// A double as a C literal that reads back as the same double (NAN, INFINITY for the others).
std::string c_number(double v);
// A name inside a C comment: nothing in it can end the comment.
std::string c_comment(std::string text);
// mu[slot]: a membership or derived proposition of the generated function.
std::string c_slot(std::uint32_t slot);
// The runtime's function for a norm (fg_minimum, fg_maximum, ...); empty for None.
std::string c_norm(TNorm norm);
std::string c_norm(SNorm norm);
// A hedge applied to the C expression x.
std::string c_hedged(Hedge h, const std::string& x);
// A term's membership of x (the C variable `x`): fast_shapes.hpp's written-out shapes for those the fast
// plan writes out, shape_membership's otherwise.
std::string c_membership(const FastPlan::Term& t);

// An input read into x and v[i] (clamped where it locks its range), as both writers start each input.
std::string c_read_input(std::size_t i, const std::string& name, bool lock_range, double minimum, double maximum);

// How an output's value is settled once its sums are known (Controller::evaluate's last step): `value` where
// `fired`, else the default (with lock-previous, the previous finite value), bounded where the output locks
// its range, stored into outputs[o] (as float with single_precision). Lines for inside a block declaring r.
struct COutputResult {
  double minimum = 0.0, maximum = 0.0, default_value = 0.0;
  bool lock_range = false, lock_previous = false;
};
std::string c_output_result(std::size_t o, const std::string& fired, const std::string& value, const COutputResult& output,
                            bool single_precision);

// A formula's postfix program as one fully parenthesized C99 expression over `sl[]`, the formula slots
// (formula_slots.hpp: x, the inputs, the outputs), each operator as expression.cpp applies it; it calls the
// generated runtime's fg_min, fg_max, fg_is_* and fgx_* helpers (c_code_runtime.hpp) and <math.h>.
std::string c_formula(const expression::Program& program);

}  // namespace fuzzygait::fuzzy::detail
