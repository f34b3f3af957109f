#pragma once
// A controller set walked at a speed group's dimensionless speed and step length (Schwartz 2008) and judged
// against the group: the one computation behind the speed sweep's test, its table in the docs and the
// style fit (style_fit.hpp).
#include <string>

#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/motion/speed_groups.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::training {

struct GroupWalk {
  bool walked = false;            // every step taken, no stall
  double stance_percent = 0.0;    // median of both legs' stance shares
  double pelvis_excursion_m = 0.0;
  double leg_length_m = 0.0;
  // How smoothly it moves (what tests/gait holds the shipped sets to), after the start from standing:
  double fastest_knee_fold_deg_per_s = 0.0;  // from toe off to the swing knee's peak, over the strides
  double knee_drop_deg = 0.0;        // the knee's largest fall from pre-swing to its swing peak
  double hip_vy_jump_m_per_s = 0.0;  // the hip's vertical velocity, largest change between internal steps
  double pace_spread = 0.0;          // the hip's forward speed between frames: largest |v / mean - 1|
  double cadence_error = 0.0;        // median time between landings against the tempo's: |ratio - 1|
  double step_m = 0.0, tempo_steps_per_min = 0.0, speed_m_per_s = 0.0;
  motion::GroupComparison curves;
  motion::CurveComparison winter;  // the same curves against Winter's (2009) stride
  motion::PhysicalChecks checks;
};

// The walk's physical checks (tests/gait), with margins: rigid segments, no foot point more than 3 mm in the
// ground, a supporting foot within 7 mm of it, planted feet still to 3.5 mm, the toes this high in swing.
bool physically_clean(const motion::PhysicalChecks& checks, double least_clearance_m = 0.007);

// How smoothly a walk must move: each figure of GroupWalk at most this (NaN: not judged). The defaults are
// level ground's, within what tests/gait holds the shipped sets to (800 deg/s, 0.5 deg, 0.15 m/s, 12 %, 2.5 %).
struct SmoothnessLimits {
  double knee_fold_deg_per_s = 760.0;
  double knee_drop_deg = 0.4;
  double hip_vy_jump_m_per_s = 0.13;
  double pace_spread = 0.10;
  double cadence_error = 0.02;
};
// Ground a walk is judged on: slopes and stairs have their own limits (steeper ground folds the knee faster,
// a landing on a stair joins two legs' courses in one step; the pace changes where the flight begins).
SmoothnessLimits smoothness_limits_for(const std::string& terrain_spec);
// The share by which the walk exceeds its limits, summed over the figures (0: within every one).
double smoothness_excess(const GroupWalk& walk, const SmoothnessLimits& limits);

// Walks `steps` steps of a `height_m` body (anthropometry) on `terrain` at the group's v / sqrt(g L) and s / L
// (or, with use_set_step, at the group speed with the step the set's style controller chooses), from
// standing, and judges the steady strides against the group's curves.
GroupWalk walk_group(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                     const motion::SpeedGroup& group, int steps = 14, bool use_set_step = false);
// The walk a set makes when asked for no speed (style.json's step length and tempo), judged the same way.
GroupWalk walk_default(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                       const motion::SpeedGroup& group, int steps = 14);
// Winter's limits on that walk (tests/gait/winter_support.hpp), with margins: hip RMSE 7.5 deg, knee 9.5,
// ankle 7.5; r 0.92, 0.92, 0.65; stance 56-67 %.
bool keeps_winter(const GroupWalk& walk);

}  // namespace fuzzygait::training
