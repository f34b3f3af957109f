// FLD datasets: fuzzylite's table form, read with every problem reported.
#include "fuzzygait/learn/dataset.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fuzzygait::learn {
namespace {

struct Field {
  std::string_view text;
  std::size_t column;  // 1-based
};

// Space- or tab-separated fields of one line, with their columns for messages.
std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) fields.push_back({line.substr(start, i - start), start + 1});
  }
  return fields;
}

bool parse_double(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

void Dataset::add_row(std::span<const double> x, double target) {
  inputs.insert(inputs.end(), x.begin(), x.end());
  targets.push_back(target);
}

Result<Dataset> read_fld(std::string_view text, std::string_view file_name, std::size_t input_count) {
  Diagnostics errors;
  const std::string file(file_name);
  const std::size_t columns = input_count + 1;
  auto report = [&](std::size_t line, std::size_t column, std::string message) {
    errors.push_back({file, line, column, std::move(message)});
  };
  Dataset data;
  data.input_count = input_count;
  std::vector<double> row(columns);
  std::size_t line_number = 0;
  bool have_header = false;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++line_number;
    const auto fields = split_fields(line);
    if (fields.empty() || fields.front().text.front() == '#') continue;
    if (fields.size() != columns) {
      report(line_number, 1,
             "expected " + std::to_string(columns) + " columns (" + std::to_string(input_count) +
                 " inputs, then the output), found " + std::to_string(fields.size()));
      if (!have_header) have_header = true;
      continue;
    }
    if (!have_header) {
      have_header = true;
      for (const auto& f : fields) data.names.emplace_back(f.text);
      continue;
    }
    bool good = true;
    for (std::size_t c = 0; c < columns; ++c) {
      if (!parse_double(fields[c].text, row[c]) || !std::isfinite(row[c])) {
        report(line_number, fields[c].column, "expected a finite number, found '" + std::string(fields[c].text) + "'");
        good = false;
      }
    }
    if (good) data.add_row(std::span<const double>(row).first(input_count), row[input_count]);
  }
  if (!have_header) report(0, 0, "empty dataset: expected a header line of variable names, then rows of numbers");
  else if (errors.empty() && data.rows() == 0) report(0, 0, "the dataset has a header but no rows");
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
  char buffer[32];
  auto append = [&](double v, bool first) {
    if (!first) text += ' ';
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    text.append(buffer, result.ptr);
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
