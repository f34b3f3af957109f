#include "fuzzygait/motion/body_json.hpp"

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "fuzzygait/text_position.hpp"

namespace fuzzygait::motion {
namespace {

using Member = double body::SegmentLengths::*;
const std::array<std::pair<const char*, Member>, 6> kMembers = {{
    {"thigh_m", &body::SegmentLengths::thigh_m},
    {"shank_m", &body::SegmentLengths::shank_m},
    {"ankle_height_m", &body::SegmentLengths::ankle_height_m},
    {"heel_back_m", &body::SegmentLengths::heel_back_m},
    {"ball_forward_m", &body::SegmentLengths::ball_forward_m},
    {"toe_m", &body::SegmentLengths::toe_m},
}};
// The 3D body's widths and arms: written as the body has them (its proportions' where not given), optional
// when read (absent: from the proportions).
const std::array<std::pair<const char*, Member>, 4> kWidths = {{
    {"hip_width_m", &body::SegmentLengths::hip_width_m},
    {"shoulder_width_m", &body::SegmentLengths::shoulder_width_m},
    {"upper_arm_m", &body::SegmentLengths::upper_arm_m},
    {"forearm_m", &body::SegmentLengths::forearm_m},
}};

// Where a key's value starts ("thigh_m": 0.4 -> the 0), for diagnostics; the object's start when absent.
Diagnostic at_key(const std::string& file, std::string_view text, const std::string& key,
                  std::string message) {
  const std::string quoted = "\"" + key + "\"";
  std::size_t at = text.find(quoted);
  if (at == std::string_view::npos) return diagnostic_at(file, text, text.find('{'), std::move(message));
  at += quoted.size();
  while (at < text.size() &&
         (text[at] == ' ' || text[at] == '\t' || text[at] == '\n' || text[at] == '\r' || text[at] == ':')) {
    ++at;
  }
  return diagnostic_at(file, text, at, std::move(message));
}

// nlohmann's parser recurses per nesting level: a hostile "[[[[..." would overflow the stack.
constexpr std::size_t kMaxJsonDepth = 64;
std::optional<std::size_t> too_deep_at(std::string_view text) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string format_body_json(const body::SegmentLengths& body) {
  nlohmann::ordered_json json;
  for (const auto& [name, member] : kMembers) json[name] = body.*member;
  json["leg_length_m"] = body.leg_length_m();
  json["foot_length_m"] = body.foot_length_m();
  const body::UpperBody upper = body::upper_body_of(body);
  json["hip_width_m"] = upper.hip_width_m;
  json["shoulder_width_m"] = upper.shoulder_width_m;
  json["upper_arm_m"] = upper.upper_arm_m;
  json["forearm_m"] = upper.forearm_m;
  return json.dump(2) + "\n";
}

std::string write_body_json(const std::filesystem::path& path, const body::SegmentLengths& body) {
  return io::write_file_atomically(path, format_body_json(body));
}

Result<body::SegmentLengths> parse_body_json(std::string_view text, const std::string& file_name) {
  if (const auto deep = too_deep_at(text)) {
    return Diagnostics{
        diagnostic_at(file_name, text, *deep, "expected a flat JSON object (nesting deeper than 64 levels)")};
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    return Diagnostics{diagnostic_at(file_name, text, byte, "expected valid JSON (" + std::string(e.what()) + ")")};
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    return Diagnostics{
        {file_name, 1, 1, "expected a JSON object of finite numbers (" + std::string(e.what()) + ")"}};
  }
  if (!json.is_object())
    return Diagnostics{diagnostic_at(file_name, text, 0, "expected a JSON object of segment lengths")};
  Diagnostics errors;
  body::SegmentLengths body;
  for (const auto& [name, member] : kMembers) {
    const auto it = json.find(name);
    if (it == json.end()) {
      errors.push_back(
          at_key(file_name, text, name, std::string("expected a key \"") + name + "\" (metres)"));
    } else if (!it->is_number()) {
      errors.push_back(
          at_key(file_name, text, name, std::string("expected \"") + name + "\" to be a number (metres)"));
    } else {
      body.*member = it->get<double>();
    }
  }
  for (const auto& [name, member] : kWidths) {
    const auto it = json.find(name);
    if (it == json.end()) continue;
    if (!it->is_number()) {
      errors.push_back(
          at_key(file_name, text, name, std::string("expected \"") + name + "\" to be a number (metres)"));
    } else {
      body.*member = it->get<double>();
    }
  }
  if (!errors.empty()) return errors;
  // The body layer's plausible ranges, so a body.json accepts what the body builders accept.
  for (const Diagnostic& problem : body::check_segments(body)) {
    const std::string key = problem.message.substr(0, problem.message.find(':'));
    errors.push_back(at_key(file_name, text, key, problem.message));
  }
  if (!errors.empty()) return errors;
  return body;
}

Result<body::SegmentLengths> read_body_json(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_body_json(*text, path.string());
}

}  // namespace fuzzygait::motion
