// The IEC 61131-7 Fuzzy Control Language, read as fuzzylite 6 imports it (its command line is the oracle:
// `fuzzylite -i F.fcl -if fcl -of fll`): the blocks are checked statement by statement, with file:line:column
// for every problem, then written as the FLL they stand for and read by the FLL reader, whose checks they
// pass too (its findings are named at the FCL line and column they came from). Where fuzzylite quietly
// ignores what it cannot read (a LOCK it does not know, a parameter past the height, rules spelt IF ... THEN
// in the standard's upper case, which it never fires) this reader reads the standard's meaning or refuses,
// naming it.
#include <array>
#include <cctype>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fcl_names.hpp"
#include "fcl_text.hpp"
#include "fuzzygait/fuzzy/fcl.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

using fcl::Cursor;
using fcl::Statement;

struct Block {
  Statement header;
  std::string keyword,
      name;  // VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY or RULEBLOCK; its name if it has one
  std::vector<Statement> body;
};

std::optional<std::string> end_of(std::string_view keyword) {
  if (keyword == "VAR_INPUT" || keyword == "VAR_OUTPUT") return "END_VAR";
  if (keyword == "FUZZIFY") return "END_FUZZIFY";
  if (keyword == "DEFUZZIFY") return "END_DEFUZZIFY";
  if (keyword == "RULEBLOCK") return "END_RULEBLOCK";
  return std::nullopt;
}

struct Declaration {
  std::string name;
  Statement at;
  bool output = false;
};

// Where an FLL line came from: its FCL line, and for stretches of it copied from the FCL (fll column, fcl
// column) pairs; a column before the first stretch is named at `column`.
struct Origin {
  std::size_t line = 0, column = 0;
  std::vector<std::pair<std::size_t, std::size_t>> stretches;
};

// The standard spells rule keywords in upper case; fuzzylite's rules read them in lower case.
std::string lower_case_keywords(std::string text) {
  static const char* const kKeywords[] = {"IF", "THEN", "IS", "AND", "OR", "NOT", "WITH"};
  for (std::size_t i = 0; i < text.size();) {
    std::size_t j = i;
    while (j < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == '.'))
      ++j;
    if (j == i) {
      ++i;
      continue;
    }
    for (const char* k : kKeywords)
      if (text.compare(i, j - i, k) == 0 && std::char_traits<char>::length(k) == j - i)
        for (std::size_t c = i; c < j; ++c)
          text[c] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[c])));
    i = j;
  }
  return text;
}

// The variables a rule concludes on: each word before `is` after `then`.
std::vector<std::string> consequent_variables(const std::string& rule) {
  std::istringstream in(rule);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<std::string> out;
  bool after_then = false;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "then") after_then = true;
    if (after_then && words[i] == "is" && i > 0 && words[i - 1] != "then") out.push_back(words[i - 1]);
  }
  return out;
}

class Reader {
 public:
  Reader(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  Result<Engine> run() {
    const auto list = fcl::statements(text_, file_, problems_);
    if (problems_.empty()) split(list);
    if (problems_.empty()) translate();
    if (!problems_.empty()) return problems_;
    auto engine = read_fll(fll_.str(), file_);
    if (!engine) return located(engine.errors());
    return engine;
  }

 private:
  void error(std::size_t line, std::size_t column, std::string message) {
    problems_.push_back({std::string(file_), line, column, std::move(message)});
  }
  void error(const Statement& s, std::string message) { error(s.line, s.column, std::move(message)); }

  // The FCL passed its own checks; what the FLL reader finds is named where the FCL said it.
  Diagnostics located(const Diagnostics& from_fll) const {
    Diagnostics out;
    for (auto d : from_fll) {
      d.file = std::string(file_);
      if (d.line > 0 && d.line <= origin_.size()) {
        const Origin& o = origin_[d.line - 1];
        std::size_t column = o.column;
        for (const auto& [fll, fcl] : o.stretches)
          if (d.column >= fll) column = fcl + (d.column - fll);
        d.line = o.line;
        d.column = d.column == 0 ? 0 : column;
      } else {
        d.line = d.column = 0;
      }
      out.push_back(std::move(d));
    }
    return out;
  }

  void emit(const std::string& line, const Statement& from,
            std::vector<std::pair<std::size_t, std::size_t>> stretches = {}) {
    fll_ << line << "\n";
    origin_.push_back({from.line, from.column, std::move(stretches)});
  }

  // FUNCTION_BLOCK [name], then blocks until END_FUNCTION_BLOCK, then nothing but comments.
  void split(const std::vector<Statement>& list) {
    if (list.empty() || keyword_of(list[0]) != "FUNCTION_BLOCK") {
      error(list.empty() ? 1 : list[0].line, list.empty() ? 1 : list[0].column,
            "expected `FUNCTION_BLOCK NAME` to begin the file" +
                (list.empty() ? std::string(", found nothing") : ", found `" + list[0].text + "`"));
      return;
    }
    function_block_ = list[0];
    function_block_name_ = header_name(list[0], "FUNCTION_BLOCK", false);
    std::size_t i = 1;
    for (; i < list.size() && keyword_of(list[i]) != "END_FUNCTION_BLOCK";) {
      const Statement& s = list[i];
      const std::string keyword = keyword_of(s);
      const auto end = end_of(keyword);
      if (!end) {
        error(s,
              "expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or END_FUNCTION_BLOCK (in upper "
              "case), found `" +
                  s.text + "`");
        ++i;
        continue;
      }
      Block block{s, keyword, header_name(s, keyword, keyword == "FUZZIFY" || keyword == "DEFUZZIFY"), {}};
      for (++i; i < list.size() && keyword_of(list[i]) != *end; ++i) {
        const std::string inner = keyword_of(list[i]);
        if (end_of(inner) || inner == "END_FUNCTION_BLOCK") break;
        block.body.push_back(list[i]);
      }
      if (i < list.size() && keyword_of(list[i]) == *end) {
        if (list[i].text != *end)
          error(list[i], "expected nothing after " + *end + ", found `" + list[i].text + "`");
        ++i;
      } else {
        const std::string found = i < list.size() ? "`" + keyword_of(list[i]) + "`" : "the end of the file";
        const Statement& at = i < list.size() ? list[i] : list.back();
        error(at.line, i < list.size() ? at.column : at.column + at.text.size(),
              "expected " + *end + " (closing " + keyword + " at line " + std::to_string(s.line) +
                  ") before " + found);
      }
      blocks_.push_back(std::move(block));
    }
    if (i >= list.size()) {
      error(list.back().line, list.back().column + list.back().text.size(),
            "expected END_FUNCTION_BLOCK (closing FUNCTION_BLOCK at line " + std::to_string(list[0].line) +
                ") before the end of the file");
      return;
    }
    if (list[i].text != "END_FUNCTION_BLOCK")
      error(list[i], "expected nothing after END_FUNCTION_BLOCK, found `" + list[i].text + "`");
    if (i + 1 < list.size())
      error(list[i + 1],
            "expected nothing but comments after END_FUNCTION_BLOCK, found `" + list[i + 1].text + "`");
  }

  // `KEYWORD name`: a name FLL reads (letters, digits, `_`, `.`), required or not.
  std::string header_name(const Statement& s, const std::string& keyword, bool required) {
    Cursor c(s);
    c.take(keyword);
    const std::size_t column = c.column();
    std::string name = c.name();
    if (!c.at_end() || (required && name.empty()))
      error(s.line, column,
            "expected `" + keyword + (required ? " NAME" : " [NAME]") +
                "` (a name of letters, digits, `_` or `.`), found `" + s.text + "`");
    return name;
  }

  // VAR_INPUT / VAR_OUTPUT: `name : REAL`, one a line.
  void declare(const Block& block) {
    for (const auto& s : block.body) {
      Cursor c(s);
      const std::string name = c.name();
      if (name.empty() || !c.take(":")) {
        error(s, "expected `NAME : REAL` in " + block.keyword + ", found `" + s.text + "`");
        continue;
      }
      const std::size_t type_column = c.column();
      const std::string type = c.rest();
      if (type != "REAL") {
        error(s.line, type_column,
              "expected the type REAL (fuzzylite's variables are real numbers), found `" + type + "`");
        continue;
      }
      for (const auto& d : declarations_)
        if (d.name == name)
          error(s, name + " is declared twice (first at line " + std::to_string(d.at.line) + ")");
      declarations_.push_back({name, s, block.keyword == "VAR_OUTPUT"});
    }
  }

  const Declaration* declared(const std::string& name) const {
    for (const auto& d : declarations_)
      if (d.name == name) return &d;
    return nullptr;
  }

  // Which FUZZIFY or DEFUZZIFY block gives each variable its terms.
  void attach(const Block& block) {
    const bool output = block.keyword == "DEFUZZIFY";
    const Declaration* d = declared(block.name);
    if (!d) {
      error(block.header,
            block.name + " is not declared: expected it in " + (output ? "VAR_OUTPUT" : "VAR_INPUT"));
      return;
    }
    if (d->output != output) {
      error(block.header, block.name + " is declared in " + (d->output ? "VAR_OUTPUT" : "VAR_INPUT") +
                              ": its terms go in " + (d->output ? "DEFUZZIFY " : "FUZZIFY ") + block.name);
      return;
    }
    auto [it, fresh] = terms_of_.emplace(block.name, &block);
    if (!fresh)
      error(block.header, block.keyword + " " + block.name + " is given twice (first at line " +
                              std::to_string(it->second->header.line) + ")");
  }

  // RULEBLOCK's ACCU, where the standard puts it: the aggregation of every output its rules conclude on.
  void block_aggregations(const Block& block) {
    std::optional<std::pair<SNorm, std::size_t>> accu;
    for (const auto& s : block.body)
      if (keyword_of(s) == "ACCU")
        if (const auto n = norm_value(s, "ACCU", fcl::kSNorms, s_norm_from_string))
          accu = std::pair{*n, s.line};
    if (!accu) return;
    for (const auto& s : block.body) {
      if (keyword_of(s) != "RULE") continue;
      for (const auto& name : consequent_variables(lower_case_keywords(s.text))) {
        auto [it, fresh] = block_accu_.emplace(name, *accu);
        if (!fresh && it->second.first != accu->first)
          error(s, name + " is aggregated by ACCU at line " + std::to_string(it->second.second) +
                       " and by ACCU at line " + std::to_string(accu->second) + ", which differ");
      }
    }
  }

  template <typename T, std::size_t N, typename FromFll>
  std::optional<T> norm_value(const Statement& s, const std::string& key,
                              const std::array<fcl::Name<T>, N>& names, FromFll from_fll) {
    Cursor c(s);
    c.take(key);
    if (!c.take(":")) {
      error(s, "expected `" + key + " : NAME`, found `" + s.text + "`");
      return std::nullopt;
    }
    const std::size_t column = c.column();
    const std::string name = c.rest();
    const auto value = fcl::value_of(names, name, from_fll);
    if (!value) error(s.line, column, key + ": unknown `" + name + "`; expected " + fcl::names_list(names));
    return value;
  }

  void translate() {
    for (const auto& b : blocks_)
      if (b.keyword == "VAR_INPUT" || b.keyword == "VAR_OUTPUT") declare(b);
    for (const auto& b : blocks_)
      if (b.keyword == "FUZZIFY" || b.keyword == "DEFUZZIFY") attach(b);
    for (const auto& b : blocks_)
      if (b.keyword == "RULEBLOCK") block_aggregations(b);
    if (!problems_.empty()) return;
    emit("Engine: " + function_block_name_, function_block_);
    for (const auto& d : declarations_)
      if (!d.output) variable(d);
    for (const auto& d : declarations_)
      if (d.output) variable(d);
    for (const auto& b : blocks_)
      if (b.keyword == "RULEBLOCK") rule_block(b);
  }

  // What a FUZZIFY or DEFUZZIFY block has said so far, to refuse a key given twice and fill what it did not
  // say.
  struct Said {
    std::map<std::string, std::size_t> keys;  // key -> line
    const Statement* previous = nullptr;      // DEFAULT := ... | NC or LOCK : PREVIOUS
    const Statement* range_lock = nullptr;    // LOCK : RANGE
  };

  bool once(Said& said, const Statement& s, const std::string& key, const std::string& where) {
    auto [it, fresh] = said.keys.emplace(key, s.line);
    if (!fresh)
      error(s, key + " is given twice in " + where + " (first at line " + std::to_string(it->second) + ")");
    return fresh;
  }

  void variable(const Declaration& d) {
    const auto found = terms_of_.find(d.name);
    const Block* block = found == terms_of_.end() ? nullptr : found->second;
    const Statement& header = block ? block->header : d.at;
    const std::string where = (d.output ? "DEFUZZIFY " : "FUZZIFY ") + d.name;
    emit(std::string(d.output ? "OutputVariable: " : "InputVariable: ") + d.name, header);
    Said said;
    if (block)
      for (const auto& s : block->body) setting(s, d, where, said);
    const auto fill = [&](const std::string& key, const std::string& fll) {
      if (!said.keys.count(key)) emit(fll, header);
    };
    fill("ENABLED", "  enabled: true");
    fill("RANGE", "  range: -inf inf");
    if (!d.output) {
      emit("  lock-range: false", header);
      return;
    }
    if (!said.keys.count("ACCU")) {
      const auto from_block = block_accu_.find(d.name);
      emit("  aggregation: " + std::string(to_string(
                                   from_block == block_accu_.end() ? SNorm::None : from_block->second.first)),
           header);
    }
    fill("METHOD", "  defuzzifier: none");
    fill("DEFAULT", "  default: nan");
    emit(std::string("  lock-range: ") + (said.range_lock ? "true" : "false"),
         said.range_lock ? *said.range_lock : header);
    emit(std::string("  lock-previous: ") + (said.previous ? "true" : "false"),
         said.previous ? *said.previous : header);
  }

  void setting(const Statement& s, const Declaration& d, const std::string& where, Said& said) {
    const std::string key = keyword_of(s);
    if (key == "TERM") return term(s);
    if (key == "RANGE") {
      if (once(said, s, key, where)) range(s);
    } else if (key == "ENABLED") {
      if (once(said, s, key, where)) enabled(s);
    } else if (d.output && key == "METHOD") {
      if (once(said, s, key, where)) method(s);
    } else if (d.output && key == "ACCU") {
      if (once(said, s, key, where)) accumulation(s, d.name);
    } else if (d.output && key == "DEFAULT") {
      if (once(said, s, key, where)) default_value(s, said);
    } else if (d.output && key == "LOCK") {
      if (once(said, s, key, where)) locks(s, said);
    } else if (!d.output && key == "LOCK") {
      error(s,
            "LOCK in FUZZIFY: fuzzylite's FCL locks the range of outputs only (LOCK : RANGE in DEFUZZIFY)");
    } else {
      error(s, "expected " +
                   std::string(d.output ? "TERM, RANGE, METHOD, ACCU, DEFAULT, LOCK or ENABLED"
                                        : "TERM, RANGE or ENABLED") +
                   " in " + where + ", found `" + s.text + "`");
    }
  }

  // A number where the FCL has one: checked here, so that the problem is named at its column.
  std::optional<std::string> number(Cursor& c, const std::string& what) {
    const std::size_t column = c.column();
    const std::string text = c.number();
    if (!parse_number(text)) {
      error(c.line(), column,
            "expected " + what + " (a number), found `" + (text.empty() ? c.rest() : text) + "`");
      return std::nullopt;
    }
    return text;
  }

  // RANGE := (minimum .. maximum)
  void range(const Statement& s) {
    Cursor c(s);
    c.take("RANGE");
    const auto form = [&] { error(s, "expected `RANGE := (MINIMUM .. MAXIMUM)`, found `" + s.text + "`"); };
    if (!c.take(":=") || !c.take("(")) return form();
    const std::size_t min_column = c.column();
    const auto minimum = number(c, "the minimum");
    if (!minimum) return;
    if (!c.take("..")) return form();
    const std::size_t max_column = c.column();
    const auto maximum = number(c, "the maximum");
    if (!maximum) return;
    if (!c.take(")") || !c.at_end()) return form();
    emit("  range: " + *minimum + " " + *maximum, s,
         {{10, min_column}, {10 + minimum->size() + 1, max_column}});
  }

  void enabled(const Statement& s) {
    Cursor c(s);
    c.take("ENABLED");
    const bool colon = c.take(":");
    const std::string value = c.rest();
    if (!colon || (value != "TRUE" && value != "FALSE")) {
      error(s, "expected `ENABLED : TRUE` or `ENABLED : FALSE`, found `" + s.text + "`");
      return;
    }
    emit(std::string("  enabled: ") + (value == "TRUE" ? "true" : "false"), s);
  }

  void method(const Statement& s) {
    const auto type = norm_value(s, "METHOD", fcl::kDefuzzifiers, defuzzifier_from_string);
    if (!type) return;
    Defuzzifier d;
    d.type = *type;
    std::string fll(to_string(d.type));
    // FCL gives no resolution: fuzzylite samples integral defuzzifiers at 100 points, and infers what
    // weighted ones read from the terms (Automatic).
    if (d.is_integral()) fll += " 100";
    if (d.is_weighted()) fll += " Automatic";
    emit("  defuzzifier: " + fll, s);
  }

  void accumulation(const Statement& s, const std::string& output) {
    const auto norm = norm_value(s, "ACCU", fcl::kSNorms, s_norm_from_string);
    if (!norm) return;
    if (const auto b = block_accu_.find(output); b != block_accu_.end() && b->second.first != *norm)
      error(s, "ACCU here and ACCU in the RULEBLOCK at line " + std::to_string(b->second.second) +
                   " differ for " + output);
    emit("  aggregation: " + std::string(to_string(*norm)), s);
  }

  // DEFAULT := value [| NC], or the standard's DEFAULT := NC (no change: keep the last value, nan before
  // one).
  void default_value(const Statement& s, Said& said) {
    Cursor c(s);
    c.take("DEFAULT");
    const auto form = [&] {
      error(s, "expected `DEFAULT := VALUE`, `DEFAULT := VALUE | NC` or `DEFAULT := NC`, found `" + s.text +
                   "`");
    };
    if (!c.take(":=")) return form();
    if (c.take("NC")) {
      if (!c.at_end()) return form();
      emit("  default: nan", s);
      said.previous = &s;
      return;
    }
    const std::size_t column = c.column();
    const auto value = number(c, "the default value");
    if (!value) return;
    bool no_change = false;
    if (!c.at_end()) {
      if (!c.take("|") || !c.take("NC") || !c.at_end()) return form();
      no_change = true;
    }
    emit("  default: " + *value, s, {{12, column}});
    if (no_change) said.previous = &s;
  }

  // LOCK : PREVIOUS | RANGE (either or both): keep the last value when no rule fires; clamp into the range.
  void locks(const Statement& s, Said& said) {
    Cursor c(s);
    c.take("LOCK");
    bool previous = false, range = false, ok = c.take(":");
    while (ok) {
      if (!previous && c.take("PREVIOUS"))
        previous = true;
      else if (!range && c.take("RANGE"))
        range = true;
      else
        ok = false;
      if (!ok || c.at_end()) break;
      ok = c.take("|");
    }
    if (!ok || !c.at_end())
      return error(s, "expected `LOCK : PREVIOUS`, `LOCK : RANGE` or `LOCK : PREVIOUS | RANGE`, found `" +
                          s.text + "`");
    if (previous) said.previous = &s;
    if (range) said.range_lock = &s;
  }

  // TERM name := Shape parameters [height] | (x, y) (x, y)... [height] | value (a singleton) | Function
  // formula
  void term(const Statement& s) {
    Cursor c(s);
    c.take("TERM");
    const std::size_t name_column = c.column();
    const std::string name = c.name();
    if (name.empty() || !c.take(":="))
      return error(s, "expected `TERM NAME := SHAPE`, found `" + s.text + "`");
    const std::size_t shape_column = c.column();
    const std::string head = "  term: " + name + " ";
    if (c.take("(")) return points(s, c, head, name_column, shape_column);
    const std::string shape = c.rest();
    if (shape.empty()) return error(s.line, shape_column, "expected a shape after `:=`");
    if (parse_number(shape)) {
      emit(head + "Constant " + shape, s, {{9, name_column}, {head.size() + 10, shape_column}});
      return;
    }
    const Statement shape_only{shape, s.line, shape_column};
    const std::string type = Cursor(shape_only).name();
    if (!term_type_from_string(type)) {
      error(s.line, shape_column,
            "unknown term `" + (type.empty() ? shape : type) +
                "`; expected a shape (Triangle, "
                "Trapezoid, Gaussian, Bell, Sigmoid, Ramp, ... Function formula), a number (a singleton) or "
                "points "
                "(x, y) (x, y)...");
      return;
    }
    emit(head + shape, s, {{9, name_column}, {head.size() + 1, shape_column}});
  }

  // The standard's piecewise-linear form, which fuzzylite reads as Discrete; a lone number after it is a
  // height.
  void points(const Statement& s, Cursor& c, const std::string& head, std::size_t name_column,
              std::size_t shape_column) {
    std::string fll = head + "Discrete";
    std::vector<std::pair<std::size_t, std::size_t>> stretches{{9, name_column},
                                                               {head.size() + 1, shape_column}};
    const auto add = [&](std::size_t column, const std::string& text) {
      fll += " ";
      stretches.emplace_back(fll.size() + 1, column);
      fll += text;
    };
    const auto form = [&] {
      error(s, "expected points `(x, y) (x, y)...` (and a height if any), found `" + s.text + "`");
    };
    bool open = true;  // the first `(` is taken
    while (open) {
      std::size_t column = c.column();
      const auto x = number(c, "a point's x");
      if (!x) return;
      add(column, *x);
      if (!c.take(",")) return form();
      column = c.column();
      const auto y = number(c, "a point's membership y");
      if (!y) return;
      add(column, *y);
      if (!c.take(")")) return form();
      open = c.take("(");
    }
    if (!c.at_end()) {
      const std::size_t column = c.column();
      const auto height = number(c, "the height");
      if (!height) return;
      add(column, *height);
      if (!c.at_end()) return form();
    }
    emit(fll, s, std::move(stretches));
  }

  void rule_block(const Block& block) {
    emit("RuleBlock: " + block.name, block.header);
    Said said;
    const std::string where = "RULEBLOCK" + (block.name.empty() ? "" : " " + block.name);
    std::size_t rules = 0;
    for (const auto& s : block.body) {
      const std::string key = keyword_of(s);
      if (key == "RULE") {
        rule(s);
        ++rules;
      } else if (key == "ENABLED") {
        if (once(said, s, key, where)) enabled(s);
      } else if (key == "AND" || key == "OR" || key == "ACT") {
        if (once(said, s, key, where)) norm_line(s, key);
      } else if (key == "ACCU") {
        once(said, s, key, where);  // read with the outputs (block_aggregations)
      } else {
        error(s, "expected RULE, AND, OR, ACT, ACCU or ENABLED in " + where + ", found `" + s.text + "`");
      }
    }
    if (!said.keys.count("ENABLED")) emit("  enabled: true", block.header);
    if (!said.keys.count("AND")) emit("  conjunction: none", block.header);
    if (!said.keys.count("OR")) emit("  disjunction: none", block.header);
    if (!said.keys.count("ACT")) emit("  implication: none", block.header);
    emit("  activation: General", block.header);  // FCL has no activation: every rule fires
  }

  // AND and ACT are T-norms (ACT, the standard's activation, is the implication), OR an S-norm.
  void norm_line(const Statement& s, const std::string& key) {
    if (key == "OR") {
      if (const auto n = norm_value(s, key, fcl::kSNorms, s_norm_from_string))
        emit("  disjunction: " + std::string(to_string(*n)), s);
      return;
    }
    if (const auto n = norm_value(s, key, fcl::kTNorms, t_norm_from_string))
      emit(std::string(key == "AND" ? "  conjunction: " : "  implication: ") + std::string(to_string(*n)), s);
  }

  // RULE n : if ... then ... [with weight]
  void rule(const Statement& s) {
    Cursor c(s);
    c.take("RULE");
    c.name();  // the rule's number or label: FLL has none
    if (!c.take(":")) return error(s, "expected `RULE N : IF ... THEN ...`, found `" + s.text + "`");
    const std::size_t column = c.column();
    const std::string text = c.rest();
    if (text.empty()) return error(s.line, column, "expected a rule `IF ... THEN ...` after `:`");
    emit("  rule: " + lower_case_keywords(text), s, {{9, column}});
  }

  std::string_view text_, file_;
  Statement function_block_;
  std::string function_block_name_;
  std::vector<Block> blocks_;
  std::vector<Declaration> declarations_;
  std::map<std::string, const Block*> terms_of_;
  std::map<std::string, std::pair<SNorm, std::size_t>> block_accu_;  // output -> (RULEBLOCK's ACCU, its line)
  std::ostringstream fll_;
  std::vector<Origin> origin_;  // per FLL line written
  Diagnostics problems_;
};

}  // namespace

Result<Engine> read_fcl(std::string_view text, std::string_view file_name) {
  return Reader(text, file_name).run();
}

}  // namespace fuzzygait::fuzzy
