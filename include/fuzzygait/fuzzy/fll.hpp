#pragma once
// FLL, fuzzylite's text format: reader (every problem reported with file:line:column and what was
// expected) and canonical writer (every digit needed to read back the same doubles).
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

// `file_name` only names the text in messages.
Result<Engine> read_fll(std::string_view text, std::string_view file_name);
Result<Engine> read_fll_file(const std::filesystem::path& path);

// Canonical FLL: fixed key order, every key written, numbers in their shortest round-trip form.
std::string write_fll(const Engine& engine);

// `original` (an FLL text) with each term line's shape replaced by `engine`'s term of the same variable
// and name, and every other line (comments, rules, keys) kept as the author wrote it: a trained file stays
// its animator's file. The canonical write_fll(engine) where the original does not have the engine's
// variables and terms, or would not read back as the engine.
std::string write_fll_over(std::string_view original, const Engine& engine);

// Semantic problems of a description (unknown names in rules, wrong parameter counts, bad formulas,
// missing operators a rule needs...). read_fll reports these too; Controller::build refuses them.
Diagnostics check_engine(const Engine& engine, std::string_view file_name);

// Numbers as FLL spells them: shortest round-trip decimal, `nan`, `inf`, `-inf`.
std::string format_number(double value);
// Accepts what fuzzylite reads: decimal or scientific, `nan`, `inf`, `+inf`, `-inf`; refuses literals
// beyond the range of doubles (1e999) rather than rounding them to infinity or zero.
std::optional<double> parse_number(std::string_view text);

// A rule's text from its parsed form (canonical spacing, parentheses only where needed).
std::string rule_text(const Rule& rule);

}  // namespace fuzzygait::fuzzy
