#pragma once
// Line and column of a byte offset in a text: parsers (nlohmann-json among them) report byte offsets,
// editors and users want file:line:column.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait {

struct TextPosition {
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in bytes
};

// Offsets past the end map to the end.
inline TextPosition text_position(std::string_view text, std::size_t offset) {
  TextPosition at;
  const std::size_t end = offset < text.size() ? offset : text.size();
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++at.line;
      at.column = 1;
    } else {
      ++at.column;
    }
  }
  return at;
}

inline Diagnostic diagnostic_at(const std::string& file, std::string_view text, std::size_t offset,
                                std::string message) {
  const TextPosition at = text_position(text, offset);
  return {file, at.line, at.column, std::move(message)};
}

}  // namespace fuzzygait
