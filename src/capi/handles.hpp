#pragma once
// What the C API's opaque handles are, and how a C++ failure becomes an fg_error. Private to src/capi.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzygait.h"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/crowd.hpp"
#include "fuzzygait/world/terrain.hpp"

// Handles hold shared ownership of what they were made from, so a plugin may destroy them in any order.
struct fg_controller_set {
  std::shared_ptr<const fuzzygait::gait::ControllerSet> set;
};

struct fg_terrain {
  std::shared_ptr<const fuzzygait::world::Terrain> terrain;
};

struct fg_character {
  std::shared_ptr<const fuzzygait::gait::ControllerSet> set;
  std::shared_ptr<const fuzzygait::world::Terrain> terrain;
  fuzzygait::gait::Gait gait;
  fuzzygait::gait::ControllerSet::Workspace workspace;
  fuzzygait::gait::CharacterState state;
  double until_s = 0.0;  // the clock the character has been asked to reach
};

struct fg_crowd {
  std::vector<std::shared_ptr<const fuzzygait::gait::ControllerSet>> sets;
  std::vector<std::shared_ptr<const fuzzygait::world::Terrain>> terrains;
  std::optional<fuzzygait::gait::Crowd> crowd;             // set once built
  std::unique_ptr<fuzzygait::gait::CrowdThreads> threads;  // null: the caller's thread alone
};

namespace fuzzygait::capi {

void clear_error(fg_error* error);
// Fills `error` (when not null) with the status and message, the message cut to fit.
void set_error(fg_error* error, fg_status status, const std::string& message);
void set_error(fg_error* error, fg_status status, const Diagnostics& problems);
// The status and message of the exception being handled (inside a catch block).
void set_error_from_exception(fg_error* error);

// WalkSettings from the C settings: body from height or from the three lengths, every problem reported.
Result<gait::WalkSettings> walk_settings(const fg_walk_settings& settings);
gait::StartPose start_pose(const fg_walk_settings& settings);
// Adds "start_x_m: expected ..." when the start is not on the terrain.
void check_start(const fg_walk_settings& settings, const world::Terrain& terrain, Diagnostics& problems);
void fill_pose(const motion::Frame& frame, std::uint32_t heel_strikes, fg_pose& out);

}  // namespace fuzzygait::capi
