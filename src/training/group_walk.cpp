// A set walked at a speed group's speed and step, judged against the group.
#include "fuzzygait/training/group_walk.hpp"

#include <algorithm>
#include <cmath>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"

namespace fuzzygait::training {
namespace {

// The probes' limits (tests/gait/walk_matrix_test.cpp: 5 mm into or 10 mm over the ground, 5 mm of toe
// clearance), with margins.
constexpr double kMostSegmentDriftM = 0.0005, kMostPenetrationM = 0.003, kMostFloatM = 0.007,
                 kMostSlideM = 0.0035;
constexpr double kFramesPerSecond = 100.0;

}  // namespace

bool physically_clean(const motion::PhysicalChecks& k, double least_clearance_m) {
  return k.max_segment_deviation_m < kMostSegmentDriftM && k.max_penetration_m <= kMostPenetrationM &&
         k.max_support_float_m <= kMostFloatM && k.max_contact_slide_m <= kMostSlideM &&
         k.min_swing_toe_clearance_m >= least_clearance_m;
}

GroupWalk walk_group(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                     const motion::SpeedGroup& group, int steps, bool use_set_step) {
  GroupWalk judged;
  gait::WalkSettings settings;
  settings.body = body::from_height(height_m);
  const double leg = settings.body.leg_length_m();
  judged.leg_length_m = leg;
  judged.speed_m_per_s = group.speed * std::sqrt(gait::kGravityM_S2 * leg);
  settings.speed_m_per_s = judged.speed_m_per_s;
  if (!use_set_step) settings.step_length_m = group.step_leg_lengths * leg;
  auto gait = gait::Gait::build(settings, terrain, set);
  if (!gait) return judged;
  judged.step_m = gait->step_length_m();
  judged.tempo_steps_per_min = 60.0 / gait->step_period_s();
  const auto walk = gait::simulate_walk(*gait, {steps, kFramesPerSecond, {}});
  const auto events = motion::events_from_contacts(walk.clip);
  const auto left = motion::strides_of(events.legs[0], 0), right = motion::strides_of(events.legs[1], 1);
  if (left.empty() || right.empty()) return judged;
  const auto curves = motion::average(motion::mean_joint_curves(walk.clip, 0, left),
                                      motion::mean_joint_curves(walk.clip, 1, right));
  const auto metrics = motion::measure_gait(walk.clip, events);
  judged.walked = walk.steps_taken >= steps && !walk.stalled;
  judged.stance_percent = 50.0 * (metrics.stance_fraction[0] + metrics.stance_fraction[1]);
  judged.pelvis_excursion_m = metrics.pelvis_vertical_excursion_m;
  judged.curves = motion::compare_with_group(curves, group);
  for (int side = 0; side < 2; ++side) {
    const auto knee = motion::joint_series(walk.clip, side, motion::Joint::kKnee);
    for (const auto& stride : side == 0 ? left : right) {
      const auto from = knee.begin() + static_cast<std::ptrdiff_t>(stride.toe_off_frame);
      const auto peak = std::max_element(from, knee.begin() + static_cast<std::ptrdiff_t>(stride.end_frame));
      for (auto k = from; k + 1 <= peak; ++k)
        judged.fastest_knee_fold_deg_per_s = std::max(judged.fastest_knee_fold_deg_per_s, (k[1] - k[0]) * kFramesPerSecond);
    }
  }
  const motion::TerrainPolyline ground(terrain.vertices_between(walk.min_x - 0.5, walk.max_x + 0.5));
  judged.checks = motion::check_physics(walk.clip, ground);
  return judged;
}

}  // namespace fuzzygait::training
