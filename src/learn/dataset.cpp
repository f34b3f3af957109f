// FLD datasets: fuzzylite's table form, read with every problem reported.
#include "fuzzygait/learn/dataset.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "fuzzygait/fuzzy/fld.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::learn {
namespace {

// The line number of the header and of every row, as fuzzy::read_fld counts them (blank lines and
// `#` comments skipped), so that checks made after it can name the line.
std::vector<std::size_t> table_lines(std::string_view text) {
  std::vector<std::size_t> lines;
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++number;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r\v\f") != std::string_view::npos) lines.push_back(number);
  }
  return lines;
}

}  // namespace

void Dataset::add_row(std::span<const double> x, double target) {
  inputs.insert(inputs.end(), x.begin(), x.end());
  targets.push_back(target);
}

Result<Dataset> read_fld(std::string_view text, std::string_view file_name, std::size_t input_count) {
  auto table = fuzzy::read_fld(text, file_name);
  if (!table) return table.errors();
  const std::string file(file_name);
  const auto lines = table_lines(text);
  const std::size_t columns = input_count + 1;
  if (table->names.size() != columns)
    return Diagnostics{{file, lines.front(), 1,
                        "expected " + std::to_string(columns) + " columns (the controller's " +
                            std::to_string(input_count) + " inputs, then its output), the header names " +
                            std::to_string(table->names.size())}};
  Diagnostics errors;
  Dataset data;
  data.names = table->names;
  data.input_count = input_count;
  for (std::size_t r = 0; r < table->rows.size(); ++r) {
    const auto& row = table->rows[r];
    for (std::size_t c = 0; c < columns; ++c)
      if (!std::isfinite(row[c]))
        errors.push_back({file, lines[r + 1], 0,
                          "column " + std::to_string(c + 1) + " (" + table->names[c] + ") is " +
                              fuzzy::format_number(row[c]) + ": training needs finite numbers"});
    data.add_row(std::span<const double>(row).first(input_count), row[input_count]);
  }
  if (errors.empty() && data.rows() == 0) errors.push_back({file, 0, 0, "the dataset has a header but no rows"});
  if (!errors.empty()) return errors;
  return data;
}

Result<Dataset> read_fld_file(const std::filesystem::path& path, std::size_t input_count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostics{{path.string(), 0, 0, "cannot open the file"}};
  std::ostringstream text;
  text << in.rdbuf();
  return read_fld(text.str(), path.string(), input_count);
}

std::string write_fld(const Dataset& data) {
  std::string text;
  for (std::size_t c = 0; c < data.names.size(); ++c) text += (c ? " " : "") + data.names[c];
  text += "\n";
  auto append = [&](double v, bool first) {
    if (!first) text += ' ';
    text += fuzzy::format_number(v);
  };
  for (std::size_t r = 0; r < data.rows(); ++r) {
    const auto x = data.input_row(r);
    for (std::size_t j = 0; j < x.size(); ++j) append(x[j], j == 0);
    append(data.targets[r], x.empty());
    text += "\n";
  }
  return text;
}

double root_mean_square_error(std::span<const double> predictions, std::span<const double> targets) {
  double sum = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double e = targets[i] - predictions[i];
    sum += e * e;
  }
  return targets.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(targets.size()));
}

double average_percentage_error(std::span<const double> predictions, std::span<const double> targets) {
  double sum = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) sum += std::fabs(targets[i] - predictions[i]) / std::fabs(targets[i]);
  return targets.empty() ? 0.0 : 100.0 * sum / static_cast<double>(targets.size());
}

}  // namespace fuzzygait::learn
