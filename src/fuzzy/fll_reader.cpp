// FLL reader: line based `key: value` pairs in sections (Engine, InputVariable, OutputVariable, RuleBlock).
// Keeps reading after a problem so that one run reports all of them.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "file_text.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "rule_parser.hpp"

namespace fuzzygait::fuzzy {
namespace {

struct Word {
  std::string_view text;
  std::size_t column = 0;  // 1-based
};

std::vector<Word> split_words(std::string_view text, std::size_t first_column) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    words.push_back({text.substr(start, i - start), first_column + start});
  }
  return words;
}

std::string_view trim(std::string_view text, std::size_t* leading = nullptr) {
  std::size_t start = 0;
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  std::size_t end = text.size();
  while (end > start && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  if (leading) *leading = start;
  return text.substr(start, end - start);
}

enum class Section { None, Engine, Input, Output, RuleBlock };

class Reader {
 public:
  Reader(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  Result<Engine> run() {
    std::size_t line_number = 0;
    std::size_t start = 0;
    while (start <= text_.size()) {
      std::size_t end = text_.find('\n', start);
      if (end == std::string_view::npos) end = text_.size();
      ++line_number;
      if (end - start > kMaxLineLength) {
        error(line_number, kMaxLineLength + 1, "line too long (at most " + std::to_string(kMaxLineLength) +
                                                   " characters)");
        skipped_line_ = true;
      } else {
        read_line(text_.substr(start, end - start), line_number);
      }
      start = end + 1;
    }
    if (!seen_engine_ && !skipped_line_)  // a skipped line may have held it
      error(1, 1, "expected `Engine: NAME` to begin the file, found " +
                      std::string(text_.find_first_not_of(" \t\r\n") == std::string_view::npos ? "an empty file"
                                                                                             : "no engine"));
    // A line the reader already complained about is not reported again by the semantic checks.
    std::vector<std::size_t> reported;
    for (const auto& d : diagnostics_) reported.push_back(d.line);
    for (auto& d : check_engine(engine_, file_))
      if (std::find(reported.begin(), reported.end(), d.line) == reported.end()) diagnostics_.push_back(std::move(d));
    if (diagnostics_.size() > kMaxReported) {
      const std::size_t more = diagnostics_.size() - kMaxReported;
      diagnostics_.resize(kMaxReported);
      diagnostics_.push_back({std::string(file_), 0, 0, "... and " + std::to_string(more) + " more problems"});
    }
    if (!diagnostics_.empty()) return diagnostics_;
    return std::move(engine_);
  }

 private:
  void error(std::size_t line, std::size_t column, std::string message) {
    diagnostics_.push_back({std::string(file_), line, column, std::move(message)});
  }

  void read_line(std::string_view raw, std::size_t line) {
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const auto c = static_cast<unsigned char>(raw[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f) {
        error(line, i + 1, "unexpected control character (code " + std::to_string(c) + "); FLL is text");
        skipped_line_ = true;
        return;
      }
    }
    const std::size_t hash = raw.find('#');
    if (hash != std::string_view::npos) raw = raw.substr(0, hash);
    std::size_t indent = 0;
    const std::string_view content = trim(raw, &indent);
    if (content.empty()) return;
    const std::size_t colon = content.find(':');
    if (colon == std::string_view::npos) {
      error(line, indent + 1, "expected `key: value`, found `" + std::string(content) + "`");
      return;
    }
    const std::string_view key = trim(content.substr(0, colon));
    std::size_t value_offset = 0;
    const std::string_view value = trim(content.substr(colon + 1), &value_offset);
    const std::size_t value_column = indent + colon + 1 + value_offset + 1;
    read_pair(key, value, line, indent + 1, value_column);
  }

  void read_pair(std::string_view key, std::string_view value, std::size_t line, std::size_t key_column,
                 std::size_t value_column) {
    if (key == "Engine") {
      if (seen_engine_) error(line, key_column, "expected one `Engine:` per file, found a second");
      seen_engine_ = true;
      section_ = Section::Engine;
      engine_.name = std::string(value);
      return;
    }
    const bool section = key == "InputVariable" || key == "OutputVariable" || key == "RuleBlock";
    if (section && !seen_engine_) {
      error(line, key_column, "expected `Engine: NAME` before `" + std::string(key) + ":`");
      seen_engine_ = true;  // reported once
    }
    if (key == "InputVariable" || key == "OutputVariable") {
      if (!check_name(value, line, value_column, "a variable name")) value = "";
      if (key == "InputVariable") {
        section_ = Section::Input;
        engine_.inputs.emplace_back();
        engine_.inputs.back().name = std::string(value);
        engine_.inputs.back().line = line;
      } else {
        section_ = Section::Output;
        engine_.outputs.emplace_back();
        engine_.outputs.back().name = std::string(value);
        engine_.outputs.back().line = line;
      }
      return;
    }
    if (key == "RuleBlock") {
      section_ = Section::RuleBlock;
      engine_.rule_blocks.emplace_back();
      engine_.rule_blocks.back().name = std::string(value);
      engine_.rule_blocks.back().line = line;
      return;
    }
    switch (section_) {
      case Section::None:
        error(line, key_column, "expected a section (`Engine:`, `InputVariable:`, `OutputVariable:` or "
                                "`RuleBlock:`), found `" + std::string(key) + ":`");
        return;
      case Section::Engine:
        if (key == "description") {
          engine_.description = std::string(value);
        } else {
          unknown_key(key, line, key_column, "Engine", "`description`");
        }
        return;
      case Section::Input:
        read_variable_pair(engine_.inputs.back(), key, value, line, key_column, value_column, false);
        return;
      case Section::Output:
        read_output_pair(engine_.outputs.back(), key, value, line, key_column, value_column);
        return;
      case Section::RuleBlock:
        read_rule_block_pair(engine_.rule_blocks.back(), key, value, line, key_column, value_column);
        return;
    }
  }

  void unknown_key(std::string_view key, std::size_t line, std::size_t column, std::string_view section,
                   std::string_view expected) {
    error(line, column, "unknown key `" + std::string(key) + "` in " + std::string(section) + "; expected " +
                            std::string(expected));
  }

  bool check_name(std::string_view name, std::size_t line, std::size_t column, std::string_view what) {
    bool valid = !name.empty();
    for (const char c : name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) valid = false;
    if (!valid)
      error(line, column, "expected " + std::string(what) + " (letters, digits, `_` or `.`), found `" +
                              std::string(name) + "`");
    return valid;
  }

  std::optional<bool> read_bool(std::string_view value, std::size_t line, std::size_t column) {
    if (value == "true") return true;
    if (value == "false") return false;
    error(line, column, "expected `true` or `false`, found `" + std::string(value) + "`");
    return std::nullopt;
  }

  std::optional<double> read_number(const Word& word, std::size_t line, std::string_view what) {
    const auto number = parse_number(word.text);
    if (!number)
      error(line, word.column, "expected " + std::string(what) + " (a number), found `" + std::string(word.text) + "`");
    return number;
  }

  bool read_common_variable_pair(Variable& variable, std::string_view key, std::string_view value, std::size_t line,
                                 std::size_t value_column) {
    if (key == "description") {
      variable.description = std::string(value);
    } else if (key == "enabled") {
      if (const auto flag = read_bool(value, line, value_column)) variable.enabled = *flag;
    } else if (key == "lock-range") {
      if (const auto flag = read_bool(value, line, value_column)) variable.lock_range = *flag;
    } else if (key == "range") {
      read_range(variable, value, line, value_column);
    } else if (key == "term") {
      read_term(variable, value, line, value_column);
    } else {
      return false;
    }
    return true;
  }

  void read_variable_pair(Variable& variable, std::string_view key, std::string_view value, std::size_t line,
                          std::size_t key_column, std::size_t value_column, bool) {
    if (!read_common_variable_pair(variable, key, value, line, value_column))
      unknown_key(key, line, key_column, "InputVariable",
                  "`description`, `enabled`, `range`, `lock-range` or `term`");
  }

  void read_output_pair(OutputVariable& output, std::string_view key, std::string_view value, std::size_t line,
                        std::size_t key_column, std::size_t value_column) {
    if (read_common_variable_pair(output, key, value, line, value_column)) return;
    if (key == "aggregation") {
      if (const auto norm = s_norm_from_string(value)) {
        output.aggregation = *norm;
      } else {
        error(line, value_column, "expected an S-norm (Maximum, AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum, "
                                  "HamacherSum, NilpotentMaximum, NormalizedSum, UnboundedSum) or `none`, found `" +
                                      std::string(value) + "`");
      }
    } else if (key == "defuzzifier") {
      read_defuzzifier(output, value, line, value_column);
    } else if (key == "default") {
      const auto words = split_words(value, value_column);
      if (words.size() != 1) {
        error(line, value_column, "expected one number (the default value), found `" + std::string(value) + "`");
      } else if (const auto number = read_number(words[0], line, "the default value")) {
        output.default_value = *number;
      }
    } else if (key == "lock-previous") {
      if (const auto flag = read_bool(value, line, value_column)) output.lock_previous = *flag;
    } else {
      unknown_key(key, line, key_column, "OutputVariable",
                  "`description`, `enabled`, `range`, `lock-range`, `aggregation`, `defuzzifier`, `default`, "
                  "`lock-previous` or `term`");
    }
  }

  void read_range(Variable& variable, std::string_view value, std::size_t line, std::size_t value_column) {
    const auto words = split_words(value, value_column);
    if (words.size() != 2) {
      error(line, value_column, "expected two numbers (minimum maximum), found `" + std::string(value) + "`");
      return;
    }
    const auto minimum = read_number(words[0], line, "the range minimum");
    const auto maximum = read_number(words[1], line, "the range maximum");
    if (minimum) variable.minimum = *minimum;
    if (maximum) variable.maximum = *maximum;
  }

  void read_term(Variable& variable, std::string_view value, std::size_t line, std::size_t value_column) {
    const auto words = split_words(value, value_column);
    if (words.size() < 2) {
      error(line, value_column, "expected `term: NAME TYPE parameters...`, found `" + std::string(value) + "`");
      return;
    }
    Term term;
    term.line = line;
    if (check_name(words[0].text, line, words[0].column, "a term name")) term.name = std::string(words[0].text);
    const auto type = term_type_from_string(words[1].text);
    if (!type) {
      error(line, words[1].column, "expected a term type (Bell, Binary, Concave, Constant, Cosine, Discrete, Function, "
                                   "Gaussian, GaussianProduct, Linear, PiShape, Ramp, Rectangle, SShape, Sigmoid, "
                                   "SigmoidDifference, SigmoidProduct, Spike, Trapezoid, Triangle, ZShape), found `" +
                                       std::string(words[1].text) + "`");
      return;
    }
    term.type = *type;
    if (term.type == TermType::Function) {
      const std::size_t offset = words.size() > 2 ? words[2].column - value_column : value.size();
      term.formula = std::string(trim(value.substr(offset)));
      if (term.formula.empty()) error(line, value_column + value.size(), "expected a formula after `Function`");
      variable.terms.push_back(std::move(term));
      return;
    }
    bool numbers_ok = true;
    for (std::size_t i = 2; i < words.size(); ++i) {
      const auto number = read_number(words[i], line, "a term parameter");
      if (number) term.parameters.push_back(*number);
      numbers_ok = numbers_ok && number.has_value();
    }
    if (numbers_ok) split_height(term, words, line);
    variable.terms.push_back(std::move(term));
  }

  // The optional last parameter of a shape is its height (fuzzylite writes it only when it is not 1).
  void split_height(Term& term, const std::vector<Word>& words, std::size_t line) {
    const std::size_t given = term.parameters.size();
    const std::size_t column = words.size() > 2 ? words[2].column : words[1].column + words[1].text.size();
    const std::string type_name(to_string(term.type));
    if (term.type == TermType::Linear) return;
    if (term.type == TermType::Discrete) {
      if (given < 2) {
        error(line, column, "expected at least one pair `x y` for a Discrete term, found " + std::to_string(given) +
                                " number(s)");
      } else if (given % 2 == 1) {
        term.height = term.parameters.back();
        term.parameters.pop_back();
      }
      return;
    }
    const std::size_t needed = *parameter_count(term.type);
    const bool takes_height = term.type != TermType::Constant;
    if (given == needed + 1 && takes_height) {
      term.height = term.parameters.back();
      term.parameters.pop_back();
    } else if (given != needed) {
      error(line, column, "expected " + std::to_string(needed) + (takes_height ? " (or " + std::to_string(needed + 1) +
                                                                      " with a height)" : std::string()) +
                              " parameters for a " + type_name + " term, found " + std::to_string(given));
    }
  }

  void read_defuzzifier(OutputVariable& output, std::string_view value, std::size_t line, std::size_t value_column) {
    const auto words = split_words(value, value_column);
    const auto type = words.empty() ? std::nullopt : defuzzifier_from_string(words[0].text);
    if (!type) {
      error(line, value_column, "expected a defuzzifier (Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, "
                                "LargestOfMaximum, WeightedAverage, WeightedSum) or `none`, found `" +
                                    std::string(value) + "`");
      return;
    }
    Defuzzifier defuzzifier;
    defuzzifier.type = *type;
    if (words.size() > 2 || (words.size() == 2 && defuzzifier.type == DefuzzifierType::None)) {
      error(line, words.back().column, "unexpected `" + std::string(words.back().text) + "` after the defuzzifier");
      return;
    }
    if (words.size() == 2 && defuzzifier.is_integral()) {
      const auto resolution = parse_number(words[1].text);
      if (!resolution || *resolution < 1 || *resolution > 1e7 || *resolution != std::floor(*resolution)) {
        error(line, words[1].column, "expected a resolution (a whole number from 1 to 10000000), found `" +
                                         std::string(words[1].text) + "`");
        return;
      }
      defuzzifier.resolution = static_cast<int>(*resolution);
    } else if (words.size() == 2) {
      const auto weighted = weighted_type_from_string(words[1].text);
      if (!weighted) {
        error(line, words[1].column, "expected Automatic, TakagiSugeno or Tsukamoto, found `" +
                                         std::string(words[1].text) + "`");
        return;
      }
      defuzzifier.weighted_type = *weighted;
    }
    output.defuzzifier = defuzzifier;
  }

  void read_rule_block_pair(RuleBlock& block, std::string_view key, std::string_view value, std::size_t line,
                            std::size_t key_column, std::size_t value_column) {
    if (key == "description") {
      block.description = std::string(value);
    } else if (key == "enabled") {
      if (const auto flag = read_bool(value, line, value_column)) block.enabled = *flag;
    } else if (key == "conjunction" || key == "implication") {
      const auto norm = t_norm_from_string(value);
      if (!norm) {
        error(line, value_column, "expected a T-norm (Minimum, AlgebraicProduct, BoundedDifference, DrasticProduct, "
                                  "EinsteinProduct, HamacherProduct, NilpotentMinimum) or `none`, found `" +
                                      std::string(value) + "`");
      } else {
        (key == "conjunction" ? block.conjunction : block.implication) = *norm;
      }
    } else if (key == "disjunction") {
      const auto norm = s_norm_from_string(value);
      if (!norm) {
        error(line, value_column, "expected an S-norm (Maximum, AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum, "
                                  "HamacherSum, NilpotentMaximum, NormalizedSum, UnboundedSum) or `none`, found `" +
                                      std::string(value) + "`");
      } else {
        block.disjunction = *norm;
      }
    } else if (key == "activation") {
      read_activation(block, value, line, value_column);
    } else if (key == "rule") {
      if (auto rule = parse_rule(value, file_, line, value_column, diagnostics_)) block.rules.push_back(std::move(*rule));
    } else {
      unknown_key(key, line, key_column, "RuleBlock",
                  "`description`, `enabled`, `conjunction`, `disjunction`, `implication`, `activation` or `rule`");
    }
  }

  void read_activation(RuleBlock& block, std::string_view value, std::size_t line, std::size_t value_column) {
    const auto words = split_words(value, value_column);
    const auto type = words.empty() ? std::nullopt : activation_from_string(words[0].text);
    if (!type) {
      error(line, value_column, "expected an activation method (General, First, Last, Highest, Lowest, Proportional, "
                                "Threshold) or `none`, found `" + std::string(value) + "`");
      return;
    }
    Activation activation;
    activation.type = *type;
    std::size_t next = 1;
    const auto take_count = [&]() {
      if (next >= words.size()) return;
      const auto count = parse_number(words[next].text);
      if (!count || *count < 0 || *count != std::floor(*count) || *count > 1e9) {
        error(line, words[next].column, "expected a number of rules (a whole number), found `" +
                                            std::string(words[next].text) + "`");
      } else {
        activation.number_of_rules = static_cast<int>(*count);
      }
      ++next;
    };
    const auto take_threshold = [&]() {
      if (next >= words.size()) return;
      if (const auto threshold = read_number(words[next], line, "a threshold")) activation.threshold = *threshold;
      ++next;
    };
    const std::size_t given = words.size() - 1;
    // fuzzylite 6 refuses other counts: First/Last take none or both, Highest/Lowest exactly one.
    const bool first_or_last = activation.type == ActivationType::First || activation.type == ActivationType::Last;
    const bool ranked = activation.type == ActivationType::Highest || activation.type == ActivationType::Lowest;
    if ((first_or_last && given != 0 && given != 2) || (ranked && given != 1)) {
      error(line, value_column, std::string("expected `") + std::string(to_string(activation.type)) +
                                    (ranked ? " NUMBER_OF_RULES`" : "` or `" + std::string(to_string(activation.type)) +
                                                                        " NUMBER_OF_RULES THRESHOLD`") +
                                    ", found `" + std::string(value) + "`");
      return;
    }
    switch (activation.type) {
      case ActivationType::First: case ActivationType::Last:
        take_count();
        take_threshold();
        break;
      case ActivationType::Highest: case ActivationType::Lowest:
        take_count();
        break;
      case ActivationType::Threshold:
        if (next < words.size()) {
          if (const auto comparison = comparison_from_string(words[next].text)) {
            activation.comparison = *comparison;
            ++next;
          }
        }
        take_threshold();
        break;
      default:
        break;
    }
    if (next < words.size()) {
      error(line, words[next].column, "unexpected `" + std::string(words[next].text) + "` after the activation method");
      return;
    }
    block.activation = activation;
  }

  static constexpr std::size_t kMaxLineLength = 65536;
  static constexpr std::size_t kMaxReported = 100;  // then "... and N more"
  std::string_view text_;
  std::string_view file_;
  bool seen_engine_ = false;
  bool skipped_line_ = false;
  Engine engine_;
  Section section_ = Section::None;
  Diagnostics diagnostics_;
};

}  // namespace

Result<Engine> read_fll(std::string_view text, std::string_view file_name) { return Reader(text, file_name).run(); }

Result<Engine> read_fll_file(const std::filesystem::path& path) {
  auto text = read_file_text(path);
  if (!text) return text.errors();
  return read_fll(*text, path.string());
}

}  // namespace fuzzygait::fuzzy
