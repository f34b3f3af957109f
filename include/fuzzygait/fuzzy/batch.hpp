#pragma once
// Evaluating a controller over many rows, as fuzzylite does for a dataset: one engine state carried from
// row to row, so lock-previous sees the last finite value of each output.
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/fuzzy/fld.hpp"

namespace fuzzygait::fuzzy {

// Reads the input columns of `data` by name (other columns are ignored) and returns a dataset with the
// inputs then the outputs. `file_name` names `data` in the message when an input column is missing.
Result<Dataset> evaluate_dataset(const Engine& engine, const Controller& controller, const Dataset& data,
                                 std::string_view file_name);

// Every combination of `points` evenly spaced values per input over its range (the last input varies
// fastest). Ranges must be finite.
Dataset grid_dataset(const Engine& engine, int points);

}  // namespace fuzzygait::fuzzy
