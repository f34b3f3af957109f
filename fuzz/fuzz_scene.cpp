// Fuzzes the scene JSON reader. Invariants: a failure has at least one diagnostic naming the file; an
// accepted scene always builds a terrain (the reader and the builder share their checks), whose profile
// is finite and ordered in x.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace {

using namespace fuzzygait;
using fuzzing::require;

void check_terrain(const world::Terrain& terrain) {
  const auto vertices = terrain.vertices();
  require(!vertices.empty(), "a terrain without vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    require(std::isfinite(vertices[i].x) && std::isfinite(vertices[i].y), "a terrain vertex is not finite");
    if (i > 0) require(vertices[i].x >= vertices[i - 1].x, "terrain vertices are not in order of x");
  }
  const double end = terrain.scene_end_x();
  for (const double x : {-10.0, 0.0, 0.37, 0.5 * end, end, end + 1.0}) {
    require(std::isfinite(terrain.height_at(x)), "a terrain height is not finite");
    require(std::isfinite(terrain.signed_distance({x, 0.25})), "a signed distance is not finite");
  }
  const auto polyline = terrain.vertices_between(-1.0, 3.0);
  require(polyline.size() >= 2, "a polyline over [-1, 3] has fewer than two vertices");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto scene = world::read_scene_json(text, "fuzz.json");
  if (!scene) {
    require(!scene.errors().empty(), "a rejected scene has no diagnostic");
    for (const auto& d : scene.errors()) require(d.file == "fuzz.json", "a diagnostic does not name the file");
    return 0;
  }
  const auto terrain = world::Terrain::build(*scene);
  require(terrain.ok(), "an accepted scene does not build a terrain");
  check_terrain(*terrain);
  return 0;
}
