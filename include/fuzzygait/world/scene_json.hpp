#pragma once
// Reads a scene file:
//   {"segments": [{"type": "flat", "length": 2.5}, {"type": "slope", "degrees": 8, "length": 3},
//                 {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 10}]}
// Every problem is reported with file:line:column and the path of the value ("segments[2].degrees"):
// syntax errors, wrong types, missing or unknown or repeated keys, values out of range (check_segment),
// nesting deeper than kMaxSceneJsonDepth and files larger than kMaxSceneFileBytes.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/world/scene.hpp"

namespace fuzzygait::world {

inline constexpr std::size_t kMaxSceneFileBytes = 16u * 1024u * 1024u;
inline constexpr int kMaxSceneJsonDepth = 64;

// `file_name` is used in the diagnostics only.
Result<SceneDescription> read_scene_json(std::string_view text, const std::string& file_name);
Result<SceneDescription> read_scene_file(const std::filesystem::path& path);

}  // namespace fuzzygait::world
