// Controller sets and terrains: what characters are made from, loaded once and shared.
#include <cmath>
#include <filesystem>
#include <limits>

#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "handles.hpp"

namespace {

using namespace fuzzygait;
using capi::set_error;

fg_controller_set* wrap(Result<gait::ControllerSet> loaded, fg_error* error) {
  if (!loaded) {
    set_error(error, FG_MALFORMED_INPUT, loaded.errors());
    return nullptr;
  }
  return new fg_controller_set{std::make_shared<const gait::ControllerSet>(std::move(loaded).value())};
}

fg_terrain* make_terrain(Result<world::SceneDescription> scene, fg_status status, fg_error* error) {
  if (!scene) {
    set_error(error, status, scene.errors());
    return nullptr;
  }
  auto terrain = world::Terrain::build(*scene);
  if (!terrain) {
    set_error(error, status, terrain.errors());
    return nullptr;
  }
  return new fg_terrain{std::make_shared<const world::Terrain>(std::move(terrain).value())};
}

}  // namespace

extern "C" {

fg_controller_set* fg_controller_set_load(const char* folder, fg_error* error) {
  capi::clear_error(error);
  try {
    if (!folder) {
      set_error(error, FG_INVALID_ARGUMENT, "fg_controller_set_load: folder is NULL");
      return nullptr;
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      set_error(error, FG_NOT_FOUND,
                std::string(folder) + ": no such folder (expected one holding hip_swing.fll, ...)");
      return nullptr;
    }
    return wrap(gait::ControllerSet::load(folder), error);
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

fg_controller_set* fg_controller_set_builtin(const char* name, fg_error* error) {
  capi::clear_error(error);
  try {
    if (!name) {
      set_error(error, FG_INVALID_ARGUMENT, "fg_controller_set_builtin: name is NULL");
      return nullptr;
    }
    if (!gait::ControllerSet::is_builtin(name)) {
      set_error(error, FG_NOT_FOUND,
                std::string(name) + ": no such built-in controller set (default, light, heavy)");
      return nullptr;
    }
    return wrap(gait::ControllerSet::load_builtin(name), error);
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

void fg_controller_set_destroy(fg_controller_set* set) {
  delete set;
}

fg_terrain* fg_terrain_from_spec(const char* spec, fg_error* error) {
  capi::clear_error(error);
  try {
    if (!spec) {
      set_error(error, FG_INVALID_ARGUMENT, "fg_terrain_from_spec: spec is NULL");
      return nullptr;
    }
    return make_terrain(world::parse_terrain_spec(spec), FG_INVALID_ARGUMENT, error);
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

fg_terrain* fg_terrain_load_scene(const char* path, fg_error* error) {
  capi::clear_error(error);
  try {
    if (!path) {
      set_error(error, FG_INVALID_ARGUMENT, "fg_terrain_load_scene: path is NULL");
      return nullptr;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      set_error(error, FG_NOT_FOUND, std::string(path) + ": no such scene file");
      return nullptr;
    }
    return make_terrain(world::read_scene_file(path), FG_MALFORMED_INPUT, error);
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

double fg_terrain_height_at(const fg_terrain* terrain, double x_m) {
  if (!terrain || !std::isfinite(x_m)) return std::numeric_limits<double>::quiet_NaN();
  return terrain->terrain->height_at(x_m);
}

void fg_terrain_destroy(fg_terrain* terrain) {
  delete terrain;
}

}  // extern "C"
