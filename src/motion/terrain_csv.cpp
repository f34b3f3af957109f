#include "fuzzygait/motion/terrain_csv.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::size_t kMaxVertices = 10'000'000;
constexpr std::size_t kMaxReported = 50;
constexpr std::size_t kMaxLineLength = 4096;

}  // namespace

TerrainPolyline::TerrainPolyline(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  assert(!vertices_.empty());
  assert(std::is_sorted(vertices_.begin(), vertices_.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; }));
}

TerrainPolyline TerrainPolyline::flat(double height_m) {
  return TerrainPolyline({{0.0, height_m}});
}

double TerrainPolyline::height_at(double x) const {
  const auto by_x = [](double value, Vec2 v) { return value < v.x; };
  // First vertex strictly right of x, and first vertex at or right of x.
  const auto right = std::upper_bound(vertices_.begin(), vertices_.end(), x, by_x);
  const auto at = std::lower_bound(vertices_.begin(), vertices_.end(), x,
                                   [](Vec2 v, double value) { return v.x < value; });
  if (at != right) {  // one or more vertices exactly at x: a riser reads its higher side
    double top = at->y;
    for (auto it = at; it != right; ++it) top = std::max(top, it->y);
    return top;
  }
  if (right == vertices_.begin()) return vertices_.front().y;
  if (right == vertices_.end()) return vertices_.back().y;
  const Vec2 a = *(right - 1);
  const Vec2 b = *right;
  const double t = (x - a.x) / (b.x - a.x);
  return a.y + t * (b.y - a.y);
}

std::string format_terrain_csv(std::span<const Vec2> vertices) {
  std::string out = "x,y\n";
  char buffer[96];
  for (const Vec2 v : vertices) {
    const int n =
        std::snprintf(buffer, sizeof buffer, "%.6f,%.6f\n", v.x == 0.0 ? 0.0 : v.x, v.y == 0.0 ? 0.0 : v.y);
    if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
  }
  return out;
}

std::string write_terrain_csv(const std::filesystem::path& path, std::span<const Vec2> vertices) {
  return io::write_file_atomically(path, format_terrain_csv(vertices));
}

Result<TerrainPolyline> parse_terrain_csv(std::string_view text, const std::string& file_name) {
  const auto lines = detail::split_lines(text);
  if (lines.empty() || lines.front().text != "x,y") {
    return Diagnostics{{file_name, 1, 1, "expected the terrain.csv header 'x,y'"}};
  }
  if (lines.size() > kMaxVertices + 1) {
    return Diagnostics{{file_name, 0, 0, "too many vertices (at most 10000000 expected)"}};
  }
  Diagnostics errors;
  const auto report = [&](std::size_t line, std::size_t column, std::string message) {
    if (errors.size() < kMaxReported) errors.push_back({file_name, line, column, std::move(message)});
  };
  std::vector<Vec2> vertices;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& line = lines[i];
    if (line.text.empty() && i + 1 == lines.size()) break;
    if (line.text.size() > kMaxLineLength) {
      report(line.number, 0, "line too long (at most 4096 characters expected)");
      continue;
    }
    const auto fields = detail::split_commas(line.text);
    if (fields.size() != 2) {
      report(line.number, 0,
             "expected 2 comma-separated columns x,y, found " + std::to_string(fields.size()));
      continue;
    }
    Vec2 v;
    bool ok = true;
    for (std::size_t c = 0; c < 2; ++c) {
      if (!detail::parse_number(fields[c].text, c == 0 ? v.x : v.y)) {
        report(line.number, fields[c].column,
               std::string("expected a number for ") + (c == 0 ? "x" : "y") + ", found '" +
                   std::string(fields[c].text.substr(0, 40)) + "'");
        ok = false;
      }
    }
    if (!ok) continue;
    if (!vertices.empty() && v.x < vertices.back().x) {
      report(line.number, fields[0].column, "expected x in increasing order (a riser repeats the x)");
    }
    vertices.push_back(v);
  }
  if (vertices.empty() && errors.empty()) report(2, 0, "expected at least one vertex");
  if (!errors.empty()) return errors;
  return TerrainPolyline(std::move(vertices));
}

Result<TerrainPolyline> read_terrain_csv(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_terrain_csv(*text, path.string());
}

}  // namespace fuzzygait::motion
