// FLD reader and writer.
#include "fuzzygait/fuzzy/fld.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

struct Field {
  std::string_view text;
  std::size_t column;
};

std::vector<Field> fields(std::string_view line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back({line.substr(start, i - start), start + 1});
  }
  return out;
}

}  // namespace

Result<Dataset> read_fld(std::string_view text, std::string_view file_name) {
  Dataset dataset;
  Diagnostics problems;
  const std::string file(file_name);
  std::size_t line_number = 0, start = 0;
  bool have_header = false;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto row = fields(line);
    if (row.empty()) continue;
    if (!have_header) {
      have_header = true;
      for (const auto& f : row) dataset.names.emplace_back(f.text);
      continue;
    }
    if (row.size() != dataset.names.size()) {
      problems.push_back({file, line_number, row.back().column,
                          "expected " + std::to_string(dataset.names.size()) + " values (one per header name), found " +
                              std::to_string(row.size())});
      continue;
    }
    std::vector<double> values;
    for (const auto& f : row) {
      const auto number = parse_number(f.text);
      if (!number) problems.push_back({file, line_number, f.column, "expected a number, found `" + std::string(f.text) + "`"});
      values.push_back(number.value_or(kNaN));
    }
    dataset.rows.push_back(std::move(values));
  }
  if (!have_header) problems.push_back({file, 0, 0, "expected a header line of variable names, found an empty file"});
  constexpr std::size_t kMaxReported = 100;
  if (problems.size() > kMaxReported) {
    const std::size_t more = problems.size() - kMaxReported;
    problems.resize(kMaxReported);
    problems.push_back({file, 0, 0, "... and " + std::to_string(more) + " more problems"});
  }
  if (!problems.empty()) return problems;
  return dataset;
}

std::string write_fld(const Dataset& dataset, int decimals) {
  std::string out;
  for (std::size_t i = 0; i < dataset.names.size(); ++i) out += (i ? " " : "") + dataset.names[i];
  out += '\n';
  char buffer[512];
  for (const auto& row : dataset.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ' ';
      if (std::isnan(row[i])) out += "nan";
      else if (std::isinf(row[i])) out += row[i] > 0 ? "inf" : "-inf";
      else {
        std::snprintf(buffer, sizeof buffer, "%.*f", decimals, row[i]);
        out += buffer;
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace fuzzygait::fuzzy
