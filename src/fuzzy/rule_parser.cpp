// Tokens are words separated by spaces, with parentheses standing alone, as fuzzylite reads them.
// `and` binds tighter than `or`.
#include "rule_parser.hpp"

#include <cctype>
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

struct Token {
  std::string_view text;
  std::size_t column = 0;  // 1-based within the line
};

std::vector<Token> tokenize(std::string_view text, std::size_t first_column) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      tokens.push_back({text.substr(i, 1), first_column + i});
      ++i;
    } else {
      const std::size_t start = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' &&
             text[i] != ')')
        ++i;
      tokens.push_back({text.substr(start, i - start), first_column + start});
    }
  }
  return tokens;
}

class RuleParser {
 public:
  RuleParser(std::string_view text, std::string_view file, std::size_t line, std::size_t column,
             Diagnostics& diagnostics)
      : file_(file), line_(line), end_column_(column + text.size()), diagnostics_(diagnostics),
        tokens_(tokenize(text, column)) {
    rule_.text = std::string(text);
    rule_.line = line;
  }

  std::optional<Rule> run() {
    if (!take("if")) return fail("expected `if` to begin the rule");
    parse_or();
    if (failed_) return std::nullopt;
    if (!take("then")) return fail("expected `and`, `or` or `then`");
    parse_conclusion();
    while (!failed_ && take("and")) parse_conclusion();
    if (failed_) return std::nullopt;
    if (take("with")) {
      const auto weight = at_end() ? std::nullopt : parse_number(current().text);
      if (!weight) return fail("expected a number (the rule weight) after `with`");
      rule_.weight = *weight;
      ++pos_;
    }
    if (!at_end()) return fail("expected `and`, `with` or the end of the rule");
    return std::move(rule_);
  }

 private:
  bool at_end() const { return pos_ >= tokens_.size(); }
  const Token& current() const { return tokens_[pos_]; }
  std::size_t column() const { return at_end() ? end_column_ : current().column; }
  std::string found() const {
    return at_end() ? std::string("the end of the rule") : "`" + std::string(current().text) + "`";
  }
  std::nullopt_t fail(const std::string& message) {
    if (!failed_) diagnostics_.push_back({std::string(file_), line_, column(), message + ", found " + found()});
    failed_ = true;
    return std::nullopt;
  }
  bool take(std::string_view word) {
    if (at_end() || current().text != word) return false;
    ++pos_;
    return true;
  }
  static bool is_keyword(std::string_view word) {
    return word == "if" || word == "then" || word == "and" || word == "or" || word == "with" || word == "is" ||
           word == "(" || word == ")";
  }

  void parse_or() {
    parse_and();
    while (!failed_ && take("or")) {
      parse_and();
      rule_.antecedent.push_back({AntecedentToken::Kind::Or, {}});
    }
  }
  void parse_and() {
    parse_primary();
    while (!failed_ && take("and")) {
      parse_primary();
      rule_.antecedent.push_back({AntecedentToken::Kind::And, {}});
    }
  }
  void parse_primary() {
    if (failed_) return;
    if (take("(")) {
      // Bounded so that hostile nesting cannot overflow the parser's stack.
      if (++nesting_ > kMaxNesting) {
        fail("expected at most " + std::to_string(kMaxNesting) + " nested parentheses");
        return;
      }
      parse_or();
      if (!failed_ && !take(")")) fail("expected `)`");
      --nesting_;
      return;
    }
    auto proposition = parse_proposition(true);
    if (proposition) rule_.antecedent.push_back({AntecedentToken::Kind::Proposition, std::move(*proposition)});
  }
  void parse_conclusion() {
    if (failed_) return;
    auto proposition = parse_proposition(false);
    if (proposition) rule_.consequent.push_back(std::move(*proposition));
  }
  std::optional<Proposition> parse_proposition(bool allow_any) {
    if (at_end() || is_keyword(current().text)) {
      fail(allow_any ? "expected a variable name or `(`" : "expected an output variable name");
      return std::nullopt;
    }
    Proposition proposition;
    proposition.variable = std::string(current().text);
    proposition.column = current().column;
    ++pos_;
    if (!take("is")) {
      fail("expected `is` after the variable name");
      return std::nullopt;
    }
    while (!at_end()) {
      const auto hedge = hedge_from_string(current().text);
      if (!hedge) break;
      if (*hedge == Hedge::Any && !allow_any) {
        fail("expected a term; `any` is only allowed before `then`");
        return std::nullopt;
      }
      proposition.hedges.push_back(*hedge);
      ++pos_;
      if (*hedge == Hedge::Any) return proposition;
    }
    if (at_end() || is_keyword(current().text)) {
      fail("expected a hedge or a term name");
      return std::nullopt;
    }
    proposition.term = std::string(current().text);
    ++pos_;
    return proposition;
  }

  std::string_view file_;
  std::size_t line_;
  std::size_t end_column_;
  Diagnostics& diagnostics_;
  std::vector<Token> tokens_;
  static constexpr int kMaxNesting = 256;
  std::size_t pos_ = 0;
  bool failed_ = false;
  int nesting_ = 0;
  Rule rule_;
};

}  // namespace

std::optional<Rule> parse_rule(std::string_view text, std::string_view file, std::size_t line, std::size_t column,
                               Diagnostics& diagnostics) {
  return RuleParser(text, file, line, column, diagnostics).run();
}

}  // namespace fuzzygait::fuzzy
