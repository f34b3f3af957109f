#pragma once
// FCL text as fcl_reader.cpp reads it: statements, one a line as fuzzylite reads them, comments blanked, and
// a cursor over one statement that knows the column of what it reads.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::fuzzy::fcl {

struct Statement {
  std::string text;                  // trimmed, without its closing `;`
  std::size_t line = 0, column = 0;  // of its first character, 1-based
};

// The non-blank lines of `text` with (* ... *) comments (across lines, as the standard has them) and // or #
// comments (to the end of the line, as fuzzylite has them) removed. A comment left open and a second
// statement on a line (fuzzylite reads one a line) are problems.
std::vector<Statement> statements(std::string_view text, std::string_view file, Diagnostics& problems);

// The statement's first word: its keyword (FUZZIFY, TERM, END_VAR...).
std::string keyword_of(const Statement& s);

// Reads one statement left to right; every read skips the spaces before it.
class Cursor {
 public:
  explicit Cursor(const Statement& s) : s_(s) {}
  bool take(std::string_view literal);  // true, and past it, when the text continues with `literal`
  std::string name();                   // letters, digits, `_` and `.`; empty when there is none
  std::string number();                 // a number's characters (-1.5e3, nan, -inf), stopping before `..`
  std::string rest();                   // everything left, trimmed
  bool at_end();
  std::size_t column();  // of the next character after spaces
  std::size_t line() const { return s_.line; }

 private:
  void skip_spaces();
  const Statement& s_;
  std::size_t at_ = 0;
};

}  // namespace fuzzygait::fuzzy::fcl
