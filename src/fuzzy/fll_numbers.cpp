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
  if (ec == std::errc::result_out_of_range) {
    // Overflow reads as infinity and underflow as zero, as strtod does.
    const bool negative = text.front() == '-';
    const bool tiny = text.find_first_of("eE") != std::string_view::npos &&
                      text.find("e-") != std::string_view::npos;
    if (end != text.data() + text.size()) return std::nullopt;
    return tiny ? 0.0 : (negative ? -kInf : kInf);
  }
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace fuzzygait::fuzzy
