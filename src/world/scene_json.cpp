#include "fuzzygait/world/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "json_locations.hpp"

namespace fuzzygait::world {
namespace {

using detail::JsonLocations;
using nlohmann::json;

struct FieldSpec {
  const char* key;
  const char* what;  // for "missing key" messages
};

constexpr FieldSpec kLength{"length", "the horizontal length in metres"};
constexpr FieldSpec kDegrees{"degrees", "the inclination in degrees, + up, - down"};
constexpr FieldSpec kRise{"rise", "the step height in metres, + up, - down"};
constexpr FieldSpec kRun{"run", "the tread depth in metres"};
constexpr FieldSpec kCount{"count", "the number of steps"};

// Non-printable and non-ASCII bytes as \xNN, so a message never carries raw bytes to a terminal.
std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 15];
    }
  }
  return out;
}

// Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105329) on "literal" + std::string here.
std::string in_quotes(std::string_view text) {
  std::string out(1, '"');
  out += printable(text);
  out += '"';
  return out;
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 2, column 3: syntax error ..." without
// the tag and the position (our diagnostic gives the position itself).
std::string parse_reason(std::string what) {
  if (!what.empty() && what.front() == '[') {
    const std::size_t tag_end = what.find("] ");
    if (tag_end != std::string::npos) what.erase(0, tag_end + 2);
  }
  if (what.rfind("parse error", 0) == 0) {
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos) what.erase(0, colon + 2);
  }
  return printable(what);
}

class SceneReader {
 public:
  SceneReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  Result<SceneDescription> read() {
    if (text_.size() > kMaxSceneFileBytes) {
      return Diagnostics{{file_, 0, 0,
                          "the file is " + std::to_string(text_.size()) +
                              " bytes; scene files may be at most " +
                              std::to_string(kMaxSceneFileBytes / (1024 * 1024)) + " MiB"}};
    }
    // nlohmann recurses once per nesting level: a deep enough text would overflow the stack.
    if (const auto deep = detail::find_excess_depth(text_, kMaxSceneJsonDepth)) {
      add_at(*deep, "nesting deeper than " + std::to_string(kMaxSceneJsonDepth) +
                        " levels; a scene is an object holding an array of segment objects");
      return finish();
    }
    json root;
    if (!parse(root)) return finish();
    locations_ = detail::locate_json_values(text_);
    for (const auto& [path, where] : locations_.duplicate_keys) {
      add_at(where.key, path + ": repeated key; each key may appear once in an object");
    }
    read_root(root);
    return finish();
  }

 private:
  bool parse(json& root) {
    try {
      root = json::parse(text_.begin(), text_.end());
      return true;
    } catch (const json::parse_error& e) {
      add_at(e.byte > 0 ? e.byte - 1 : 0, parse_reason(e.what()));
    } catch (const json::exception& e) {
      // Number overflow ("1e999") carries no position: point at the number's text if it can be found.
      const std::string what = e.what();
      const std::size_t open = what.find('\''), close = what.rfind('\'');
      std::size_t at = 0;
      if (open != std::string::npos && close > open) {
        at = text_.find(what.substr(open + 1, close - open - 1));
        if (at == std::string_view::npos) at = 0;
      }
      add_at(at, "number out of range: " + parse_reason(what));
    }
    return false;
  }

  void read_root(const json& root) {
    if (!root.is_object()) {
      add("", false, std::string("expected an object {\"segments\": [...]}, got ") + root.type_name());
      return;
    }
    for (const auto& [key, value] : root.items()) {
      if (key != "segments" && key != "cross_slope_deg" && key != "path")
        add(key, true,
            "unknown key " + in_quotes(key) + "; a scene has \"segments\", \"cross_slope_deg\" and \"path\"");
    }
    if (const auto cross = root.find("cross_slope_deg"); cross != root.end()) {
      if (!cross->is_number()) {
        add("cross_slope_deg", false,
            std::string("expected a number (the ground's tilt across the walk in degrees, + falling to the right), "
                        "got ") +
                cross->type_name());
      } else if (const std::string wrong = check_cross_slope(cross->get<double>()); !wrong.empty()) {
        add("cross_slope_deg", false, wrong);
      } else {
        scene_.cross_slope_deg = cross->get<double>();
      }
    }
    const auto segments = root.find("segments");
    if (segments == root.end()) {
      add("", false, "missing key \"segments\" (an array of flat, slope and stairs segments)");
      return;
    }
    if (!segments->is_array()) {
      add("segments", false, std::string("expected an array of segments, got ") + segments->type_name());
      return;
    }
    bool all_valid = true;
    for (std::size_t i = 0; i < segments->size(); ++i) all_valid &= read_segment((*segments)[i], i);
    if (const std::string size = check_scene_size(scene_); all_valid && !size.empty())
      add("segments", false, size);
    if (const auto path = root.find("path"); path != root.end()) read_path(*path, all_valid);
  }

  // The waypoints, each {"x": M, "z": M} with an optional "radius"; then the path as a whole (check_path)
  // and the level ground it needs, each problem at the waypoint or key it concerns.
  void read_path(const json& path, bool segments_valid) {
    if (!path.is_array()) {
      add("path", false, std::string("expected an array of waypoints such as [{\"x\": 0, \"z\": 0}, {\"x\": 5, "
                                     "\"z\": 2}], got ") + path.type_name());
      return;
    }
    if (path.size() > kMaxPathWaypoints) {
      add("path", false, "expected at most " + std::to_string(kMaxPathWaypoints) + " waypoints, got " +
                             std::to_string(path.size()));
      return;
    }
    bool all_valid = true;
    std::vector<PathWaypoint> waypoints;
    for (std::size_t i = 0; i < path.size(); ++i) {
      PathWaypoint waypoint;
      if (read_waypoint(path[i], detail::element_path("path", i), waypoint)) {
        waypoints.push_back(waypoint);
      } else {
        all_valid = false;
      }
    }
    if (!all_valid) return;
    for (const PathProblem& problem : check_path(waypoints)) {
      if (problem.waypoint == kWholePath) {
        add("path", false, problem.message);
        continue;
      }
      const std::string at = detail::element_path("path", problem.waypoint);
      const bool given = problem.field.empty() || path[problem.waypoint].contains(problem.field);
      add(given && !problem.field.empty() ? at + "." + problem.field : at, false,
          problem.field.empty() || given ? problem.message : problem.field + ": " + problem.message);
    }
    scene_.path = std::move(waypoints);
    if (!segments_valid) return;
    for (const std::string& wrong : check_level_for_path(scene_)) {
      const std::size_t colon = wrong.find(": ");
      add(wrong.substr(0, colon), false, wrong.substr(colon + 2));
    }
  }

  bool read_waypoint(const json& j, const std::string& path, PathWaypoint& waypoint) {
    if (!j.is_object()) {
      add(path, false, std::string("expected a waypoint object such as {\"x\": 5, \"z\": 2, \"radius\": 1}, got ") +
                           j.type_name());
      return false;
    }
    bool ok = true;
    for (const auto& item : j.items()) {
      const std::string& key = item.key();
      if (key == "x" || key == "z" || key == "radius") continue;
      add(detail::child_path(path, key), true,
          "unknown key " + in_quotes(key) + " for a waypoint; expected x, z and radius");
      ok = false;
    }
    const std::pair<const char*, double*> fields[] = {
        {"x", &waypoint.x_m}, {"z", &waypoint.z_m}, {"radius", &waypoint.radius_m}};
    for (const auto& [key, value] : fields) {
      const auto it = j.find(key);
      const std::string_view name = key;
      if (it == j.end()) {
        if (name != "radius") {
          add(path, false, std::string("missing key \"") + key + "\" (metres, world " + key + ")");
          ok = false;
        }
        continue;
      }
      if (!it->is_number()) {
        add(path + "." + key, false,
            std::string("expected a number (") + (name == "radius" ? "the corner's radius" : "metres") + "), got " +
                it->type_name());
        ok = false;
        continue;
      }
      *value = it->get<double>();
    }
    return ok;
  }

  // Adds the segment to scene_ and returns true when it is valid; else reports every problem.
  bool read_segment(const json& j, std::size_t index) {
    const std::string path = detail::element_path("segments", index);
    if (!j.is_object()) {
      add(path, false,
          std::string("expected a segment object such as {\"type\": \"flat\", \"length\": 2}, got ") +
              j.type_name());
      return false;
    }
    const auto type = j.find("type");
    if (type == j.end()) {
      add(path, false, "missing key \"type\" (flat, slope or stairs)");
      return false;
    }
    const std::string type_path = path + ".type";
    if (!type->is_string()) {
      add(type_path, false,
          std::string("expected a string: flat, slope or stairs, got ") + type->type_name());
      return false;
    }
    const std::string& name = type->get_ref<const std::string&>();
    if (name == "flat") return read_fields(j, path, flat_segment(0.0), {kLength});
    if (name == "slope") return read_fields(j, path, slope_segment(0.0, 0.0), {kDegrees, kLength});
    if (name == "stairs") return read_fields(j, path, stairs_segment(0.0, 0.0, 0), {kRise, kRun, kCount});
    add(type_path, false, "unknown segment type " + in_quotes(name) + "; expected flat, slope or stairs");
    return false;
  }

  bool read_fields(const json& j, const std::string& path, SceneSegment segment,
                   std::initializer_list<FieldSpec> fields) {
    const bool keys_ok = check_keys(j, path, to_string(segment.type), fields);
    bool values_ok = true;
    for (const FieldSpec& field : fields) values_ok &= read_field(j, path, field, segment);
    if (!values_ok) return false;
    for (const auto& problem : check_segment(segment))
      add(path + "." + problem.field, false, problem.message);
    if (!keys_ok || !check_segment(segment).empty()) return false;
    scene_.segments.push_back(segment);
    return true;
  }

  bool check_keys(const json& j, const std::string& path, const char* type,
                  std::initializer_list<FieldSpec> fields) {
    std::string expected = "type";
    for (const FieldSpec& f : fields) expected += std::string(", ") + f.key;
    bool ok = true;
    for (const auto& item : j.items()) {
      const std::string& key = item.key();
      const bool known = key == "type" || std::any_of(fields.begin(), fields.end(),
                                                      [&](const FieldSpec& f) { return key == f.key; });
      if (known) continue;
      add(detail::child_path(path, key), true,
          "unknown key " + in_quotes(key) + " for a " + type + " segment; expected " + expected);
      ok = false;
    }
    return ok;
  }

  bool read_field(const json& j, const std::string& path, const FieldSpec& field, SceneSegment& segment) {
    const auto it = j.find(field.key);
    const std::string field_path = path + "." + field.key;
    if (it == j.end()) {
      add(path, false, std::string("missing key \"") + field.key + "\" (" + field.what + ")");
      return false;
    }
    if (!it->is_number()) {
      add(field_path, false, std::string("expected a number (") + field.what + "), got " + it->type_name());
      return false;
    }
    const std::string_view key = field.key;
    if (key == kCount.key) return read_count(*it, field_path, segment);
    const double value = it->get<double>();
    if (key == kLength.key) segment.length_m = value;
    if (key == kDegrees.key) segment.slope_deg = value;
    if (key == kRise.key) segment.rise_m = value;
    if (key == kRun.key) segment.run_m = value;
    return true;
  }

  bool read_count(const json& value, const std::string& path, SceneSegment& segment) {
    const double count = value.get<double>();
    if (std::floor(count) != count) {
      std::ostringstream text;
      text << "expected a whole number of steps, got " << count;
      add(path, false, text.str());
      return false;
    }
    // Saturated so that a huge count reads as "too many", never wraps around into range.
    segment.count = count > kMaxStairCount ? kMaxStairCount + 1 : (count < 0 ? -1 : static_cast<int>(count));
    if (segment.count == kMaxStairCount + 1 || segment.count == -1) {
      std::ostringstream text;
      text << "expected 1 to " << kMaxStairCount << " steps, got " << value.dump();
      add(path, false, text.str());
      return false;
    }
    return true;
  }

  void add(const std::string& path, bool at_key, const std::string& message) {
    const auto where = locations_.find(path);
    add_at(at_key ? where.key : where.value,
           (path.empty() ? std::string() : printable(path) + ": ") + message);
  }

  void add_at(std::size_t offset, const std::string& message) { problems_.push_back({offset, message}); }

  Result<SceneDescription> finish() {
    if (problems_.empty()) return std::move(scene_);
    std::stable_sort(problems_.begin(), problems_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Diagnostics diagnostics;
    for (const auto& [offset, message] : problems_) {
      const auto at = detail::line_column(text_, offset);
      diagnostics.push_back({file_, at.line, at.column, message});
    }
    return diagnostics;
  }

  std::string_view text_;
  const std::string& file_;
  JsonLocations locations_;
  SceneDescription scene_;
  std::vector<std::pair<std::size_t, std::string>> problems_;
};

}  // namespace

Result<SceneDescription> read_scene_json(std::string_view text, const std::string& file_name) {
  return SceneReader(text, file_name).read();
}

Result<SceneDescription> read_scene_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Diagnostics{{name, 0, 0, "is a folder, expected a scene file"}};
  if (!std::filesystem::exists(path, ec)) return Diagnostics{{name, 0, 0, "cannot open: no such file"}};
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxSceneFileBytes) {
    return Diagnostics{{name, 0, 0,
                        "the file is " + std::to_string(size) + " bytes; scene files may be at most " +
                            std::to_string(kMaxSceneFileBytes / (1024 * 1024)) + " MiB"}};
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostics{{name, 0, 0, "cannot open for reading"}};
  // Read at most one byte past the limit: a pipe or a device such as /dev/zero has no size to check first.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxSceneFileBytes && in.read(chunk, sizeof chunk).gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return Diagnostics{{name, 0, 0, "cannot read"}};
  if (text.size() > kMaxSceneFileBytes) {
    return Diagnostics{{name, 0, 0,
                        "the file is larger than " + std::to_string(kMaxSceneFileBytes / (1024 * 1024)) +
                            " MiB, the limit for scene files"}};
  }
  return read_scene_json(text, name);
}

}  // namespace fuzzygait::world
