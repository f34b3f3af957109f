#pragma once
// What the C API's opaque handles are, and how a C++ failure becomes an fg_error. Private to src/capi.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzygait.h"
#include "fuzzygait/gait/body3d.hpp"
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
  fuzzygait::gait::Body3d body3d;  // the 3D body, posed at the end of every advance
  fuzzygait::gait::Body3dState state3d;
  fuzzygait::motion::SkeletonPose pose3d;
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
// A 3D pose from its parts: rotations x, y, z, w per joint; the Hips; the points, x, y, z each.
void fill_pose_3d(double time_s, const double* rotations, const double* root, const double* points,
                  std::uint8_t contacts, fg_pose3d& out);
void fill_rest_offsets(const motion::AnimatedSkeleton& skeleton, fg_vec3* out);
// Poses the character's 3D body at the end of its last advance (walk.cpp).
void pose_3d(fg_character& character) noexcept;

}  // namespace fuzzygait::capi
