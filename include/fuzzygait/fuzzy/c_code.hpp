#pragma once
// A controller as standalone C99: one function `void P_evaluate(const double* inputs, double* outputs)` that
// computes what Controller::evaluate computes (default build options), with no allocation, no dependency
// beyond <math.h> and no mutable global. Written for the engines evaluated in closed form on the flat paths:
// Takagi-Sugeno outputs of Constant, Linear and Function terms (weighted average or sum; a formula becomes
// one C expression, each operator as the engine applies it) and additive Mamdani outputs
// (sum of w * moment over sum of w * area), with rules that chain one operator over `input is [hedges] term`
// or `any` under General activation (Takagi-Sugeno rules may hedge their conclusions). Anything else is
// refused with a diagnostic naming what is not supported.
#include <string>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

struct CCodeOptions {
  std::string prefix = "fuzzy";  // P in P_evaluate, P_INPUT_COUNT, P_OUTPUT_COUNT: a C identifier
  std::string header_name;  // the header the source includes; empty: the source declares the function itself
  // float inputs and outputs (`const float* inputs, float* outputs`); the arithmetic stays in double, so the
  // outputs are Controller::evaluate's of the same (float) inputs rounded to float.
  bool single_precision = false;
};

struct CCode {
  std::string source;  // the .c file
  std::string header;  // the .h file: the declaration, the counts, the variables' names
};

// `file` names the controller in diagnostics (Diagnostic::file).
Result<CCode> write_c(const Engine& engine, const CCodeOptions& options, const std::string& file = {});

}  // namespace fuzzygait::fuzzy
