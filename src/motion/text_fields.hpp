#pragma once
// Line and field splitting shared by the CSV, BVH and OBJ readers: views into the caller's text, with the
// 1-based line and column every diagnostic needs. Private to src/motion.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::motion::detail {

struct TextLine {
  std::size_t number = 0;  // 1-based
  std::string_view text;   // without the line break
};

struct TextField {
  std::size_t column = 0;  // 1-based column of the field's first character
  std::string_view text;   // trimmed of spaces and tabs
};

// The line of `text` that starts at `start`, "\n" or "\r\n" terminated (a final line without a break counts
// too); `start` moves past it and `line` takes the next number. False at the end of the text. For readers
// that bound their work by a count as they go, rather than holding every line of a huge file at once.
inline bool next_line(std::string_view text, std::size_t& start, TextLine& line) {
  if (start >= text.size()) return false;
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  std::string_view found = text.substr(start, end - start);
  if (!found.empty() && found.back() == '\r') found.remove_suffix(1);
  line = {line.number + 1, found};
  start = end + 1;
  return true;
}

// Every line of `text`, as next_line gives them.
inline std::vector<TextLine> split_lines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0;
  for (TextLine line; next_line(text, start, line);) lines.push_back(line);
  return lines;
}

inline bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

inline std::string_view trim(std::string_view text, std::size_t& column) {
  while (!text.empty() && is_blank(text.front())) {
    text.remove_prefix(1);
    ++column;
  }
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

// Comma-separated fields of one line.
inline std::vector<TextField> split_commas(std::string_view line) {
  std::vector<TextField> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    if (end == std::string_view::npos) end = line.size();
    std::size_t column = start + 1;
    std::string_view text = trim(line.substr(start, end - start), column);
    fields.push_back({column, text});
    if (end == line.size()) break;
    start = end + 1;
  }
  return fields;
}

// Whitespace-separated tokens of one line (BVH).
inline void split_words(std::string_view line, std::vector<TextField>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (is_blank(line[i]) || line[i] == '\r')) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]) && line[i] != '\r') ++i;
    out.push_back({start + 1, line.substr(start, i - start)});
  }
}

// The first field of a CSV header line that differs from `expected` (the header a writer writes), if any:
// `file_kind` names the format in the message ("motion.csv").
inline std::optional<Diagnostic> header_problem(const TextLine& line, const std::string& file,
                                                std::string_view expected, std::string_view file_kind) {
  const auto want = split_commas(expected);
  const auto found = split_commas(line.text);
  const std::string count = std::to_string(want.size());
  for (std::size_t c = 0; c < want.size(); ++c) {
    if (c >= found.size()) {
      std::string message = "header ends early: expected column ";
      message.append(std::to_string(c + 1)).append(" '").append(want[c].text).append("' (");
      message.append(file_kind).append(" has ").append(count).append(" columns)");
      return Diagnostic{file, line.number, line.text.size() + 1, message};
    }
    if (found[c].text != want[c].text) {
      std::string message = "expected header column ";
      message.append(std::to_string(c + 1)).append(" '").append(want[c].text).append("', found '");
      message.append(found[c].text.substr(0, 40)).append("'");
      return Diagnostic{file, line.number, found[c].column, message};
    }
  }
  if (found.size() > want.size()) {
    std::string message = "expected the header to end after '";
    message.append(want.back().text).append("' (").append(count).append(" columns)");
    return Diagnostic{file, line.number, found[want.size()].column, message};
  }
  return std::nullopt;
}

// A finite decimal number and nothing else; a leading '+' is accepted as writers of other tools emit it.
inline bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace fuzzygait::motion::detail
