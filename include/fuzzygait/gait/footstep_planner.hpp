#pragma once
// Where the swinging foot lands next: the requested step ahead of the supporting foot, moved so that the
// whole foot rests on one piece of ground. On stairs one step per tread, the foot in the middle of the
// part of the tread it may use: going up, the toes clear of the next riser (the heel may overhang the
// tread's back edge, it is in the air); going down, the heel clear of the riser behind (the toes may
// overhang the nosing; on a tread shorter than heel to ball the ball goes near the nosing and the foot
// stands on it heel up, Gait::resting_pitch). On a slope the sole lies along the surface; a foot never
// straddles a kink.
#include <cstddef>
#include <cstdint>

#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::gait {

enum class LandingPoint : std::uint8_t { kHeel, kBall };

struct Footstep {
  Vec2 point;                 // where the landing point touches the surface
  LandingPoint landing = LandingPoint::kHeel;  // heel strike, or forefoot first (stairs)
  std::uint8_t padding_[7]{};  // named and zeroed: a CharacterState's bytes are all defined (character.hpp)
  double heel_x = 0.0;        // the heel's x once the foot is flat
  double surface_angle_rad = 0.0;  // of the ground the foot rests on
  std::size_t feature = 0;    // index into Terrain::features()
};

struct FootstepRules {
  double edge_margin_m = 0.02;   // heel or toe tip from a riser, or the foot from a kink
  double ball_margin_m = 0.03;   // the ball at least this far onto a tread
  double min_step_share = 0.3;   // of the requested step, except onto a tread
  double max_step_share = 1.35;
  bool stay_above_drop = false;  // a footstep on this level (short of a drop ahead), not down onto a tread
};

// The foot lying flat on `terrain.features()[feature]`, heel at heel_x: allowed heel positions.
struct HeelRange {
  double lo = 0.0, hi = 0.0;
  bool empty() const { return !(lo <= hi); }
};
HeelRange allowed_heel_range(const world::Terrain& terrain, std::size_t feature, const body::SegmentLengths& body,
                             const FootstepRules& rules = {});

// A foot resting flat with its heel at heel_x: its landing point and feature.
Footstep footstep_at(const world::Terrain& terrain, double heel_x, const body::SegmentLengths& body,
                     bool forefoot_first);

// The next footstep after a supporting foot whose heel is at stance_heel_x (foot flat).
Footstep plan_footstep(const world::Terrain& terrain, const body::SegmentLengths& body, double stance_heel_x,
                       double step_length_m, const FootstepRules& rules = {});

}  // namespace fuzzygait::gait
