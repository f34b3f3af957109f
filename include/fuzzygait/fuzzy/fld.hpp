#pragma once
// FLD, fuzzylite's dataset format: a header of variable names, then one row of numbers per sample,
// separated by spaces (`nan` and `inf` allowed).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::fuzzy {

struct Dataset {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;  // each has names.size() values
};

Result<Dataset> read_fld(std::string_view text, std::string_view file_name);

// Fixed notation with `decimals` digits after the point, as fuzzylite writes it.
std::string write_fld(const Dataset& dataset, int decimals);

}  // namespace fuzzygait::fuzzy
