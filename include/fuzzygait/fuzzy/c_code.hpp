#pragma once
// A controller as standalone C99: one function `void P_evaluate(const double* inputs, double* outputs)` that
// computes what Controller::evaluate computes (default build options, or exact ones), with no allocation, no dependency
// beyond <math.h> and no mutable global. Engines on the flat paths become their closed forms in straight-line
// code: Takagi-Sugeno outputs of Constant, Linear and Function terms (weighted average or sum; a formula
// becomes one C expression, each operator as the engine applies it) and additive Mamdani outputs (sum of
// w * moment over sum of w * area). Other engines are written as the general path evaluates them
// (c_general.cpp): any rule, sampled outputs with their term tables, Tsukamoto, Discrete terms. What has no
// C form here (activations other than General, formula or Linear input terms, sampled Function or Linear
// terms) is refused with a diagnostic naming it.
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
  // Also P_evaluate_rows(inputs, outputs, rows): `rows` rows at once, row major, each row's outputs its own
  // in/out values (as one character each in a crowd); P_evaluate inlined into its loop. Needs <stddef.h>.
  bool batch = false;
  // Controller::evaluate with BuildOptions::exact (`fuzzy eval --exact`): closed forms where they exist, the
  // exact min/max centroid and additive sums among them, instead of the file's sampling.
  bool exact = false;
};

struct CCode {
  std::string source;  // the .c file
  std::string header;  // the .h file: the declaration, the counts, the variables' names
};

// `file` names the controller in diagnostics (Diagnostic::file).
Result<CCode> write_c(const Engine& engine, const CCodeOptions& options, const std::string& file = {});

}  // namespace fuzzygait::fuzzy
