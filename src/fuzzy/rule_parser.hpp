#pragma once
// Rule syntax (`if A is [hedges] T and (B is ... or ...) then OUT is [hedges] T and ... [with W]`),
// parsed without the engine: names are resolved later by check_engine.
#include <cstddef>
#include <optional>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

// `column` is the 1-based column where `text` starts in its line; diagnostics name file, line and column.
std::optional<Rule> parse_rule(std::string_view text, std::string_view file, std::size_t line, std::size_t column,
                               Diagnostics& diagnostics);

}  // namespace fuzzygait::fuzzy
