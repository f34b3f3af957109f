#include "fuzzygait/world/terrain_spec.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace fuzzygait::world {
namespace {

constexpr const char* kExpected = "expected flat, slope:DEG or stairs:RISE:RUN:COUNT";

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// The whole text as a finite number ("+8" allowed, "8x", "nan", "inf" and "" not).
std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<int> parse_count(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

Result<SceneDescription> failure(std::string_view spec, const std::string& message) {
  return Diagnostics{{"", 0, 0, "terrain \"" + std::string(spec) + "\": " + message}};
}

// Approach flat, the segment, validated with the same rules as a scene file; all problems in one message,
// since a command line shows one line per bad argument.
Result<SceneDescription> scene_with(std::string_view spec, const SceneSegment& segment) {
  std::string message;
  for (const auto& p : check_segment(segment))
    message += (message.empty() ? "" : "; ") + p.field + ": " + p.message;
  if (!message.empty()) return failure(spec, message);
  SceneDescription scene;
  scene.segments = {flat_segment(kSpecApproachM), segment};
  return scene;
}

Result<SceneDescription> parse_slope(std::string_view spec, const std::vector<std::string_view>& parts) {
  if (parts.size() != 2)
    return failure(spec, "expected slope:DEG, e.g. slope:8 (uphill) or slope:-5 (downhill)");
  const auto degrees = parse_number(parts[1]);
  if (!degrees)
    return failure(spec, "DEG must be a number of degrees, got \"" + std::string(parts[1]) + "\"");
  return scene_with(spec, slope_segment(*degrees, kSpecSlopeLengthM));
}

Result<SceneDescription> parse_stairs(std::string_view spec, const std::vector<std::string_view>& parts) {
  if (parts.size() != 4) {
    return failure(spec,
                   "expected stairs:RISE:RUN:COUNT (metres, metres, steps), e.g. stairs:0.17:0.28:10, got " +
                       std::to_string(parts.size() - 1) + " value(s)");
  }
  const auto rise = parse_number(parts[1]);
  const auto run = parse_number(parts[2]);
  const auto count = parse_count(parts[3]);
  std::string message;
  if (!rise) message += "RISE must be a number of metres, got \"" + std::string(parts[1]) + "\"; ";
  if (!run) message += "RUN must be a number of metres, got \"" + std::string(parts[2]) + "\"; ";
  if (!count) message += "COUNT must be a whole number of steps, got \"" + std::string(parts[3]) + "\"; ";
  if (!message.empty()) return failure(spec, message.substr(0, message.size() - 2));
  return scene_with(spec, stairs_segment(*rise, *run, *count));
}

}  // namespace

Result<SceneDescription> parse_terrain_spec(std::string_view spec) {
  if (spec.empty()) return failure(spec, std::string("empty; ") + kExpected);
  const auto parts = split(spec, ':');
  if (parts[0] == "flat") {
    if (parts.size() != 1) return failure(spec, "flat takes no values; " + std::string(kExpected));
    return SceneDescription{};
  }
  if (parts[0] == "slope") return parse_slope(spec, parts);
  if (parts[0] == "stairs") return parse_stairs(spec, parts);
  return failure(spec, "unknown terrain \"" + std::string(parts[0]) + "\"; " + kExpected);
}

}  // namespace fuzzygait::world
