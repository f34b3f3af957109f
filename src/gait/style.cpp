// style.json: a flat object of named numbers overriding a Style's defaults.
#include "fuzzygait/gait/style.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fuzzygait/text_position.hpp"

namespace fuzzygait::gait {
namespace {

using StyleKey = StyleMember;

constexpr std::array kStyleKeys{
    StyleKey{"tempo_steps_per_min", &Style::tempo_steps_per_min, 20.0, 250.0},
    StyleKey{"step_length_leg_lengths", &Style::step_length_leg_lengths, 0.2, 1.5},
    StyleKey{"knee_lift", &Style::knee_lift, 0.3, 2.0},
    StyleKey{"toe_clearance_m", &Style::toe_clearance_m, 0.005, 0.2},
    StyleKey{"double_support_share", &Style::double_support_share, 0.05, 0.45},
    StyleKey{"heel_rise_share", &Style::heel_rise_share, 0.3, 0.95},
    StyleKey{"knee_peak_share", &Style::knee_peak_share, 0.1, 0.6},
    StyleKey{"knee_reach_share", &Style::knee_reach_share, 0.6, 1.0},
    StyleKey{"hip_peak_share", &Style::hip_peak_share, 0.2, 0.9},
    StyleKey{"ankle_clear_share", &Style::ankle_clear_share, 0.1, 0.9},
    StyleKey{"knee_loading_deg", &Style::knee_loading_deg, 0.0, 45.0},
    StyleKey{"knee_midstance_deg", &Style::knee_midstance_deg, 0.0, 30.0},
    StyleKey{"knee_swing_peak_deg", &Style::knee_swing_peak_deg, 20.0, 110.0},
    StyleKey{"lead_knee_contact_deg", &Style::lead_knee_contact_deg, 0.0, 30.0},
    StyleKey{"heel_strike_knee_deg", &Style::heel_strike_knee_deg, 0.0, 30.0},
    StyleKey{"trail_knee_contact_deg", &Style::trail_knee_contact_deg, 0.0, 40.0},
    StyleKey{"heel_strike_ankle_deg", &Style::heel_strike_ankle_deg, -20.0, 20.0},
    StyleKey{"toe_off_heel_rise_deg", &Style::toe_off_heel_rise_deg, 0.0, 60.0},
    StyleKey{"toe_off_knee_deg", &Style::toe_off_knee_deg, 0.0, 70.0},
    StyleKey{"max_heel_rise_deg", &Style::max_heel_rise_deg, 10.0, 70.0},
    StyleKey{"hip_retraction_deg", &Style::hip_retraction_deg, 0.0, 15.0},
    StyleKey{"swing_sole_toes_up_deg", &Style::swing_sole_toes_up_deg, -10.0, 20.0},
    StyleKey{"contact_split", &Style::contact_split, 0.2, 0.8},
    StyleKey{"climb_contact_split", &Style::climb_contact_split, 0.2, 0.8},
    StyleKey{"trunk_pitch_deg", &Style::trunk_pitch_deg, -10.0, 20.0},
    StyleKey{"trunk_pitch_per_grade", &Style::trunk_pitch_per_grade, 0.0, 1.0},
    StyleKey{"stair_ascent_trunk_deg", &Style::stair_ascent_trunk_deg, 0.0, 20.0},
    StyleKey{"stair_ascent_double_support_share", &Style::stair_ascent_double_support_share, 0.05, 0.45},
    StyleKey{"stair_ascent_contact_knee_deg", &Style::stair_ascent_contact_knee_deg, 0.0, 110.0},
    StyleKey{"stair_ascent_swing_ankle_deg", &Style::stair_ascent_swing_ankle_deg, -10.0, 30.0},
};

// Where "key" first appears as a key in the text (good enough for a flat object).
std::size_t key_offset(std::string_view text, const std::string& key) {
  const auto at = text.find("\"" + key + "\"");
  return at == std::string_view::npos ? 0 : at;
}

std::string format_double(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

std::span<const StyleMember> style_members() { return kStyleKeys; }

const StyleMember* find_style_member(std::string_view name) {
  for (const auto& k : kStyleKeys) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

Result<Style> read_style_json(std::string_view text, const std::string& file_name, const Style& defaults,
                              std::vector<std::string>* keys_given) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Diagnostics{diagnostic_at(file_name, text, e.byte > 0 ? e.byte - 1 : 0,
                                 std::string("not valid JSON: ") + e.what())};
  }
  if (!root.is_object()) {
    return Diagnostics{diagnostic_at(file_name, text, 0, "expected an object of style parameters, e.g. {\"knee_lift\": 1.2}")};
  }
  Style style = defaults;
  Diagnostics problems;
  for (const auto& [key, value] : root.items()) {
    const StyleKey* known = find_style_member(key);
    const auto where = key_offset(text, key);
    if (known == nullptr) {
      problems.push_back(diagnostic_at(file_name, text, where, "unknown style parameter \"" + key + "\""));
      continue;
    }
    if (!value.is_number()) {
      problems.push_back(diagnostic_at(file_name, text, where, key + ": expected a number"));
      continue;
    }
    const double v = value.get<double>();
    if (!std::isfinite(v) || v < known->min || v > known->max) {
      problems.push_back(diagnostic_at(file_name, text, where,
                                   key + ": expected " + format_double(known->min) + " to " +
                                       format_double(known->max) + ", got " + format_double(v)));
      continue;
    }
    style.*(known->member) = v;
    if (keys_given != nullptr) keys_given->push_back(key);
  }
  if (!problems.empty()) return problems;
  return style;
}

std::string write_style_json(const Style& style) {
  std::vector<std::string> every;
  for (const auto& k : kStyleKeys) every.emplace_back(k.name);
  return write_style_json(style, every);
}

std::string write_style_json(const Style& style, std::span<const std::string> keys) {
  std::ostringstream json;
  json.precision(17);
  json << "{";
  const char* separator = "\n";
  for (const auto& k : kStyleKeys) {
    if (std::find(keys.begin(), keys.end(), k.name) == keys.end()) continue;
    std::array<char, 32> number{};
    const auto end = std::to_chars(number.data(), number.data() + number.size(), style.*(k.member)).ptr;
    json << separator << "  \"" << k.name << "\": " << std::string_view(number.data(), end - number.data());
    separator = ",\n";
  }
  json << "\n}\n";
  return json.str();
}

Result<Style> read_style_file(const std::filesystem::path& path, const Style& defaults) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostics{{path.string(), 0, 0, "cannot open the style file"}};
  std::ostringstream text;
  text << in.rdbuf();
  return read_style_json(text.str(), path.string(), defaults);
}

}  // namespace fuzzygait::gait
