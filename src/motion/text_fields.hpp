#pragma once
// Line and field splitting shared by the CSV and BVH readers: views into the caller's text, with the
// 1-based line and column every diagnostic needs. Private to src/motion.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <vector>

namespace fuzzygait::motion::detail {

struct TextLine {
  std::size_t number = 0;  // 1-based
  std::string_view text;   // without the line break
};

struct TextField {
  std::size_t column = 0;  // 1-based column of the field's first character
  std::string_view text;   // trimmed of spaces and tabs
};

// Every line of `text`, "\n" or "\r\n" terminated; a final line without a break counts too.
inline std::vector<TextLine> split_lines(std::string_view text) {
  std::vector<TextLine> lines;
  std::size_t start = 0;
  std::size_t number = 1;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({number++, line});
    start = end + 1;
  }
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

// A finite decimal number and nothing else; a leading '+' is accepted as writers of other tools emit it.
inline bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

}  // namespace fuzzygait::motion::detail
