// Numbers in FLL: shortest round-trip decimals out, fuzzylite's spellings in.
#include <charconv>
#include <cmath>
#include <string>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";  // also -0: FLL has no negative zero
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ec == std::errc{} ? end : buffer);
}

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  // A literal beyond the doubles (1e999, 1e-999) is refused: whoever means infinity writes `inf`.
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace fuzzygait::fuzzy
