#pragma once
// `fuzzy compile` for engines on the general path (c_general.cpp): weighted, additive and sampled outputs
// under General activation, rules of any form over the inputs.
#include <string>

#include "compiled.hpp"

namespace fuzzygait::fuzzy::detail {

// Why the engine's general path does not compile to C; empty when it does.
std::string c_general_refusal(const Engine& engine, const ControllerData& d);
// The body of P_evaluate (after its opening brace, through its closing one).
std::string c_general_body(const Engine& engine, const ControllerData& d, bool single_precision);

}  // namespace fuzzygait::fuzzy::detail
