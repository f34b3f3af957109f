// FCL statements and the cursor over one (fcl_text.hpp).
#include "fcl_text.hpp"

#include <cctype>

namespace fuzzygait::fuzzy::fcl {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// Comments replaced by spaces, so that every line and column stays where the author wrote it.
std::string blank_comments(std::string_view text, std::string_view file, Diagnostics& problems) {
  std::string out(text);
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '\n') {
      ++line;
      line_start = i + 1;
    } else if (out[i] == '(' && i + 1 < out.size() && out[i + 1] == '*') {
      const std::size_t open_line = line, open_column = i - line_start + 1;
      const std::size_t close = out.find("*)", i + 2);
      const std::size_t end = close == std::string::npos ? out.size() : close + 2;
      for (; i < end; ++i) {
        if (out[i] == '\n') {
          ++line;
          line_start = i + 1;
        } else {
          out[i] = ' ';
        }
      }
      --i;
      if (close == std::string::npos)
        problems.push_back(
            {std::string(file), open_line, open_column, "comment `(*` is not closed: expected `*)`"});
    } else if (out[i] == '#' || (out[i] == '/' && i + 1 < out.size() && out[i + 1] == '/')) {
      for (; i < out.size() && out[i] != '\n'; ++i) out[i] = ' ';
      --i;
    }
  }
  return out;
}

}  // namespace

std::vector<Statement> statements(std::string_view text, std::string_view file, Diagnostics& problems) {
  const std::string clean = blank_comments(text, file, problems);
  std::vector<Statement> out;
  std::size_t line = 0;
  for (std::size_t start = 0; start <= clean.size();) {
    ++line;
    std::size_t end = clean.find('\n', start);
    if (end == std::string::npos) end = clean.size();
    std::size_t b = start, e = end;
    while (b < e && is_space(clean[b])) ++b;
    while (e > b && is_space(clean[e - 1])) --e;
    if (e > b && clean[e - 1] == ';') {
      --e;
      while (e > b && is_space(clean[e - 1])) --e;
    }
    if (e > b) {
      Statement s{clean.substr(b, e - b), line, b - start + 1};
      if (const auto semicolon = s.text.find(';'); semicolon != std::string::npos)
        problems.push_back(
            {std::string(file), line, s.column + semicolon,
             "expected one statement per line (fuzzylite reads FCL a line at a time), found more "
             "after `;`"});
      out.push_back(std::move(s));
    }
    start = end + 1;
  }
  return out;
}

std::string keyword_of(const Statement& s) {
  std::size_t n = 0;
  while (n < s.text.size() && is_name_char(s.text[n])) ++n;
  return s.text.substr(0, n);
}

void Cursor::skip_spaces() {
  while (at_ < s_.text.size() && is_space(s_.text[at_])) ++at_;
}

bool Cursor::take(std::string_view literal) {
  skip_spaces();
  if (s_.text.compare(at_, literal.size(), literal) != 0) return false;
  // A word is taken whole: `RANGE` is not the start of `RANGES`.
  const bool word = !literal.empty() && is_name_char(literal.back());
  if (word && at_ + literal.size() < s_.text.size() && is_name_char(s_.text[at_ + literal.size()]))
    return false;
  at_ += literal.size();
  return true;
}

std::string Cursor::name() {
  skip_spaces();
  const std::size_t b = at_;
  while (at_ < s_.text.size() && is_name_char(s_.text[at_])) ++at_;
  return s_.text.substr(b, at_ - b);
}

std::string Cursor::number() {
  skip_spaces();
  const std::size_t b = at_;
  while (at_ < s_.text.size() && s_.text.compare(at_, 2, "..") != 0) {
    const char c = s_.text[at_];
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-')) break;
    ++at_;
  }
  return s_.text.substr(b, at_ - b);
}

std::string Cursor::rest() {
  skip_spaces();
  std::string out = s_.text.substr(at_);
  at_ = s_.text.size();
  return out;  // the statement is trimmed already
}

bool Cursor::at_end() {
  skip_spaces();
  return at_ >= s_.text.size();
}

std::size_t Cursor::column() {
  skip_spaces();
  return s_.column + at_;
}

}  // namespace fuzzygait::fuzzy::fcl
