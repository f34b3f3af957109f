#pragma once
// The command line's short terrain specs:
//   flat                    level ground
//   slope:DEG               2 m flat, then a slope of DEG degrees (+ up, - down) that goes on for 1000 m
//   stairs:RISE:RUN:COUNT   2 m flat, COUNT steps of RISE m (- goes down) and RUN m, then level ground
// A malformed spec gives one diagnostic (no file, no line) saying what was expected.
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/world/scene.hpp"

namespace fuzzygait::world {

inline constexpr double kSpecApproachM = 2.0;  // flat before the slope or the stairs
inline constexpr double kSpecSlopeLengthM = 1000.0;

Result<SceneDescription> parse_terrain_spec(std::string_view spec);

}  // namespace fuzzygait::world
