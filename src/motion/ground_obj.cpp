#include "fuzzygait/motion/ground_obj.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

void append_vertex(std::string& out, double x, double y, double z) {
  char buffer[112];
  const int n = std::snprintf(buffer, sizeof buffer, "v %.6f %.6f %.6f\n", x == 0.0 ? 0.0 : x, y == 0.0 ? 0.0 : y,
                              z == 0.0 ? 0.0 : z);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

GroundMesh ground_mesh(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg) {
  assert(profile.size() >= 2 && half_width_m > 0.0);
  GroundMesh mesh;
  // Vertex 2i is profile[i] on the left edge (z = -half_width), 2i + 1 on the right edge.
  const double across = half_width_m * std::tan(degrees_to_radians(cross_slope_deg));
  mesh.vertices.reserve(2 * profile.size());
  for (const Vec2 v : profile) {
    mesh.vertices.push_back({v.x, v.y + across, -half_width_m});
    mesh.vertices.push_back({v.x, v.y - across, half_width_m});
  }
  // Each piece of the profile is a quad of two triangles, wound counter-clockwise seen from the side its
  // normal (-dy, dx, 0) points to: up on ground that runs forward, and out of the step on a riser (toward
  // the walker going up, ahead going down).
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    if (profile[i].x == profile[i + 1].x && profile[i].y == profile[i + 1].y) continue;  // no area
    const auto left = static_cast<std::uint32_t>(2 * i), right = left + 1, next_left = left + 2, next_right = left + 3;
    mesh.triangles.push_back({left, right, next_right});
    mesh.triangles.push_back({left, next_right, next_left});
  }
  return mesh;
}

std::string format_ground_obj(std::span<const Vec2> profile, double half_width_m, double cross_slope_deg) {
  return format_ground_obj(ground_mesh(profile, half_width_m, cross_slope_deg),
                           "the terrain profile extruded across the walk");
}

GroundMesh level_ground_mesh(double x0, double x1, double z0, double z1, double height_m) {
  GroundMesh mesh;
  mesh.vertices = {{x0, height_m, z0}, {x0, height_m, z1}, {x1, height_m, z1}, {x1, height_m, z0}};
  // Counter-clockwise seen from above (+y): the normal points up.
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

GroundMesh level_ground_under(const Motion3d& motion, double height_m, double margin_m) {
  double x0 = 0, x1 = 0, z0 = 0, z1 = 0;
  bool any = false;
  for (const auto& frame : motion.points) {
    for (const Vec3& p : frame) {
      x0 = any ? std::min(x0, p.x) : p.x;
      x1 = any ? std::max(x1, p.x) : p.x;
      z0 = any ? std::min(z0, p.z) : p.z;
      z1 = any ? std::max(z1, p.z) : p.z;
      any = true;
    }
  }
  return level_ground_mesh(x0 - margin_m, x1 + margin_m, z0 - margin_m, z1 + margin_m, height_m);
}

std::string format_ground_obj(const GroundMesh& mesh, std::string_view what) {
  std::string out = "# fuzzygait ground: ";
  out.append(what).append("; metres, x forward, y up, z to the right\no ground\n");
  for (const Vec3& v : mesh.vertices) append_vertex(out, v.x, v.y, v.z);
  // OBJ counts vertices from 1.
  for (const auto& t : mesh.triangles)
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return out;
}

std::string write_ground_obj(const std::filesystem::path& path, const GroundMesh& mesh, std::string_view what) {
  return io::write_file_atomically(path, format_ground_obj(mesh, what));
}

std::string write_ground_obj(const std::filesystem::path& path, std::span<const Vec2> profile, double half_width_m,
                             double cross_slope_deg) {
  return io::write_file_atomically(path, format_ground_obj(profile, half_width_m, cross_slope_deg));
}

namespace {

constexpr double kMaxCoordinateM = 1e6;
// 4 million of each is a ground of 1 cm cells over 20 x 20 m, past what a walk needs and well inside a
// 32-bit index.
constexpr std::size_t kMaxVertices = 4'000'000;
constexpr std::size_t kMaxTriangles = 4'000'000;
constexpr std::size_t kMaxReported = 50;
// Read and ignored: names, groups, smoothing, normals, texture and parameter coordinates, materials, lines
// and points.
constexpr std::array<std::string_view, 10> kIgnoredKeywords = {"o",  "g",      "s",      "vn", "vt",
                                                               "vp", "usemtl", "mtllib", "l",  "p"};

// A face corner's index: an integer other than 0, nothing else.
bool parse_index(std::string_view text, std::int64_t& index) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  return error == std::errc() && end == text.data() + text.size();
}

struct ObjReader {
  const std::string& file;
  Diagnostics& errors;
  GroundMesh mesh;

  void report(std::size_t line, std::size_t column, std::string message) {
    if (errors.size() < kMaxReported) errors.push_back({file, line, column, std::move(message)});
  }

  static std::string found(std::string_view text) {
    return ", found '" + std::string(text.substr(0, 40)) + "'";
  }

  // The column just after a line's last word, where a missing one belongs.
  static std::size_t end_column(const std::vector<detail::TextField>& words) {
    return words.back().column + words.back().text.size();
  }

  // False once there are too many vertices (reading stops).
  bool read_vertex(std::size_t line, const std::vector<detail::TextField>& words) {
    if (mesh.vertices.size() == kMaxVertices) {
      report(line, words[0].column, "too many vertices (at most 4000000 expected)");
      return false;
    }
    // A bad vertex still takes its place, so that the faces after it are judged against the right count.
    std::array<double, 3> xyz{};
    if (words.size() < 4) {
      report(line, end_column(words),
             "expected 3 numbers x y z after 'v', found " + std::to_string(words.size() - 1));
    }
    for (std::size_t i = 1; i < words.size(); ++i) {
      double value = 0.0;
      if (!detail::parse_number(words[i].text, value)) {
        const char* what = i == 1 ? " for x" : i == 2 ? " for y" : i == 3 ? " for z" : i == 4 ? " for w" : "";
        report(line, words[i].column, std::string("expected a finite number") + what + found(words[i].text));
      } else if (i <= 3 && !(std::abs(value) <= kMaxCoordinateM)) {
        report(line, words[i].column,
               "expected a coordinate within 1e6 m of the origin" + found(words[i].text));
      } else if (i <= 3) {
        xyz[i - 1] = value;
      }
    }
    mesh.vertices.push_back({xyz[0], xyz[1], xyz[2]});
    return true;
  }

  // The 0-based vertex of a corner `a`, `a/t`, `a//n` or `a/t/n`, or its problem reported and false.
  bool read_corner(std::size_t line, const detail::TextField& word, std::uint32_t& vertex) {
    const std::string_view text = word.text;
    const std::size_t slash = text.find('/');
    std::int64_t index = 0, other = 0;
    bool form = parse_index(text.substr(0, slash), index);
    if (form && slash != std::string_view::npos) {
      const std::string_view rest = text.substr(slash + 1);
      const std::size_t second = rest.find('/');
      const std::string_view texture = rest.substr(0, second);
      if (second == std::string_view::npos) {
        form = parse_index(texture, other) && other != 0;
      } else {
        const std::string_view normal = rest.substr(second + 1);
        form = (texture.empty() || (parse_index(texture, other) && other != 0)) &&
               parse_index(normal, other) && other != 0;
      }
    }
    if (!form) {
      report(line, word.column,
             "expected a face corner a, a/t, a//n or a/t/n of indices other than 0" + found(text));
      return false;
    }
    const auto count = static_cast<std::int64_t>(mesh.vertices.size());
    if (index == 0) {
      report(line, word.column, "expected a vertex index other than 0 (OBJ counts from 1)" + found(text));
      return false;
    }
    if (index > count || index < -count) {
      report(line, word.column,
             count == 0 ? "expected a vertex ('v' line) before the first face" + found(text)
                        : "expected a vertex index from 1 to " + std::to_string(count) + " or from -" +
                              std::to_string(count) + " to -1 (the vertices so far)" + found(text));
      return false;
    }
    vertex = static_cast<std::uint32_t>(index > 0 ? index - 1 : count + index);
    return true;
  }

  // False once there are too many triangles (reading stops).
  bool read_face(std::size_t line, const std::vector<detail::TextField>& words) {
    if (words.size() < 4) {
      report(line, end_column(words),
             "expected at least 3 vertices after 'f', found " + std::to_string(words.size() - 1));
      return true;
    }
    const std::size_t triangles = words.size() - 3;
    if (triangles > kMaxTriangles - mesh.triangles.size()) {
      report(line, words[0].column, "too many triangles (at most 4000000 expected)");
      return false;
    }
    std::vector<std::uint32_t>& corners = face_corners;
    corners.resize(words.size() - 1);
    bool ok = true;
    for (std::size_t i = 1; i < words.size(); ++i) ok = read_corner(line, words[i], corners[i - 1]) && ok;
    if (!ok) return true;
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
      mesh.triangles.push_back({corners[0], corners[i], corners[i + 1]});
    return true;
  }

  // False once reading stops.
  bool read_line(const detail::TextLine& line) {
    std::string_view text = line.text;
    text = text.substr(0, text.find('#'));
    detail::split_words(text, line_words);
    if (line_words.empty()) return true;
    const std::string_view keyword = line_words[0].text;
    if (keyword == "v") return read_vertex(line.number, line_words);
    if (keyword == "f") return read_face(line.number, line_words);
    for (const std::string_view ignored : kIgnoredKeywords) {
      if (keyword == ignored) return true;
    }
    report(line.number, line_words[0].column,
           "expected a keyword v, f, o, g, s, vn, vt, vp, usemtl, mtllib, l or p" + found(keyword));
    return true;
  }

  // Scratch, kept from line to line.
  std::vector<detail::TextField> line_words;
  std::vector<std::uint32_t> face_corners;
};

}  // namespace

Result<GroundMesh> parse_ground_obj(std::string_view text, std::string_view file_name) {
  const std::string file(file_name);
  Diagnostics errors;
  ObjReader reader{file, errors, {}, {}, {}};
  std::size_t start = 0;
  detail::TextLine line;
  while (detail::next_line(text, start, line)) {
    if (!reader.read_line(line)) return errors;
  }
  if (reader.mesh.triangles.empty() && errors.empty()) {
    // Where a face would go: after the last line.
    const bool ended = text.empty() || text.back() == '\n';
    errors.push_back({file, ended ? line.number + 1 : line.number, ended ? 1 : line.text.size() + 1,
                      "expected at least one face ('f a b c'), found none"});
  }
  if (!errors.empty()) return errors;
  return std::move(reader.mesh);
}

Result<GroundMesh> read_ground_obj(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_ground_obj(*text, path.string());
}

}  // namespace fuzzygait::motion
