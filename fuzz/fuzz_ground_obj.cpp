// Fuzzes the Wavefront OBJ reader (ground.obj). Invariants beyond "no crash, no leak, no undefined
// behaviour": a refused file has diagnostics naming the file, a line and a column; an accepted mesh has at
// least one triangle, at most 4 million vertices and triangles, every index a vertex, every coordinate finite
// within 1e6 m, and written again as plain `v` and `f` lines it reads back to the same mesh.
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/motion/ground_obj.hpp"

namespace {

void append_shortest(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  fuzzygait::fuzzing::require(error == std::errc(), "a read coordinate cannot be written");
  out.append(" ").append(buffer.data(), end);
}

std::string format_again(const fuzzygait::motion::GroundMesh& mesh) {
  std::string out;
  for (const auto& v : mesh.vertices) {
    out += "v";
    append_shortest(out, v.x);
    append_shortest(out, v.y);
    append_shortest(out, v.z);
    out += "\n";
  }
  for (const auto& t : mesh.triangles) {
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) +
           "\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fuzzygait;
  using fuzzing::require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto mesh = motion::parse_ground_obj(text, "fuzz.obj");
  if (!mesh) {
    require(!mesh.errors().empty(), "a rejected file has no diagnostic");
    for (const auto& d : mesh.errors()) {
      require(d.file == "fuzz.obj", "a diagnostic does not name the file");
      require(d.line > 0 && d.column > 0, "a diagnostic does not name a line and column");
    }
    return 0;
  }
  require(!mesh->triangles.empty(), "an accepted mesh has no triangle");
  require(mesh->vertices.size() <= 4'000'000 && mesh->triangles.size() <= 4'000'000,
          "an accepted mesh has more than 4 million vertices or triangles");
  for (const auto& v : mesh->vertices) {
    for (const double c : {v.x, v.y, v.z})
      require(std::isfinite(c) && std::abs(c) <= 1e6, "a coordinate is not finite within 1e6 m");
  }
  for (const auto& t : mesh->triangles) {
    for (const std::uint32_t i : t) require(i < mesh->vertices.size(), "a triangle's index is not a vertex");
  }
  const auto again = motion::parse_ground_obj(format_again(*mesh), "again.obj");
  require(again.ok(), "a mesh written again does not read back");
  require(again->triangles == mesh->triangles, "a mesh read back has other triangles");
  require(again->vertices.size() == mesh->vertices.size(), "a mesh read back has another vertex count");
  for (std::size_t i = 0; i < mesh->vertices.size(); ++i) {
    const auto a = mesh->vertices[i], b = again->vertices[i];
    require(a.x == b.x && a.y == b.y && a.z == b.z, "a mesh read back has other vertices");
  }
  return 0;
}
