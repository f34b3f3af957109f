#pragma once
// A controller set walked at a speed group's dimensionless speed and step length (Schwartz 2008) and judged
// against the group: the one computation behind the speed sweep's test, its table in the docs and the
// style fit (style_fit.hpp).
#include <string>

#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/speed_groups.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::training {

struct GroupWalk {
  bool walked = false;            // every step taken, no stall
  double stance_percent = 0.0;    // median of both legs' stance shares
  double pelvis_excursion_m = 0.0;
  double leg_length_m = 0.0;
  double fastest_knee_fold_deg_per_s = 0.0;  // from toe off to the swing knee's peak, over the strides
  double step_m = 0.0, tempo_steps_per_min = 0.0, speed_m_per_s = 0.0;
  motion::GroupComparison curves;
  motion::PhysicalChecks checks;
};

// The walk's physical checks (tests/gait), with margins: rigid segments, no foot point more than 3 mm in the
// ground, a supporting foot within 7 mm of it, planted feet still to 3.5 mm, the toes this high in swing.
bool physically_clean(const motion::PhysicalChecks& checks, double least_clearance_m = 0.007);

// Walks `steps` steps of a `height_m` body (anthropometry) on `terrain` at the group's v / sqrt(g L) and s / L
// (or, with use_set_step, at the group speed with the step the set's style controller chooses), from
// standing, and judges the steady strides against the group's curves.
GroupWalk walk_group(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                     const motion::SpeedGroup& group, int steps = 14, bool use_set_step = false);

}  // namespace fuzzygait::training
