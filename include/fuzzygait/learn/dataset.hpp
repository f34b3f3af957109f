#pragma once
// Training data as rows: each row is the inputs, then the target output. Read from and written to
// fuzzylite's FLD form (a header line of variable names, then one row of numbers per sample).
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::learn {

struct Dataset {
  std::vector<std::string> names;  // input names, then the output name
  std::size_t input_count = 0;
  std::vector<double> inputs;   // row-major, rows() x input_count
  std::vector<double> targets;  // one per row

  std::size_t rows() const { return targets.size(); }
  std::span<const double> input_row(std::size_t row) const { return {&inputs[row * input_count], input_count}; }
  void add_row(std::span<const double> x, double target);
};

// Reads FLD text (fuzzy::read_fld) with input_count inputs and one output (input_count + 1 columns).
// Every problem is reported with file:line: a wrong number of columns, a value that is not a finite number.
Result<Dataset> read_fld(std::string_view text, std::string_view file_name, std::size_t input_count);
Result<Dataset> read_fld_file(const std::filesystem::path& path, std::size_t input_count);
// FLD text with every digit needed to read the same doubles back.
std::string write_fld(const Dataset& data);

// Error measures of predictions against the targets.
double root_mean_square_error(std::span<const double> predictions, std::span<const double> targets);
// Jang's APE: mean(|T - O| / |T|) * 100 (percent).
double average_percentage_error(std::span<const double> predictions, std::span<const double> targets);

}  // namespace fuzzygait::learn
