// A set walked at a speed group's speed and step, judged against the group.
#include "fuzzygait/training/group_walk.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"

#include <vector>

namespace fuzzygait::training {
namespace {

// The probes' limits (tests/gait/walk_matrix_test.cpp: 5 mm into or 10 mm over the ground, 5 mm of toe
// clearance), with margins.
constexpr double kMostSegmentDriftM = 0.0005, kMostPenetrationM = 0.003, kMostFloatM = 0.007,
                 kMostSlideM = 0.0035;
// Four internal steps of 1/480 s a frame: frames a whole number of steps apart, so the pace between them
// shows the walk's, not the sampling's.
constexpr double kFramesPerSecond = 120.0;

}  // namespace

bool physically_clean(const motion::PhysicalChecks& k, double least_clearance_m) {
  return k.max_segment_deviation_m < kMostSegmentDriftM && k.max_penetration_m <= kMostPenetrationM &&
         k.max_support_float_m <= kMostFloatM && k.max_contact_slide_m <= kMostSlideM &&
         k.min_swing_toe_clearance_m >= least_clearance_m;
}

SmoothnessLimits smoothness_limits_for(const std::string& terrain_spec) {
  SmoothnessLimits limits;
  const auto nan = std::numeric_limits<double>::quiet_NaN();
  if (terrain_spec.rfind("slope:", 0) == 0) {
    // tests/gait holds the hip's vertical velocity on slopes up to 8 deg; steeper, only the knee's fold.
    // The pace: within 30 % of its mean (60 % down steep slopes, where the heel rises to keep it).
    const double degrees = std::atof(terrain_spec.c_str() + 6);
    limits = {nan, 0.4, std::abs(degrees) <= 8.0 ? 0.15 : nan, degrees < -10.0 ? 0.55 : 0.27, nan};
  } else if (terrain_spec.rfind("stairs:-", 0) == 0) {
    limits = {nan, 0.4, 0.32, 1.1, nan};  // slow on the flight against the level run-up's pace
  } else if (terrain_spec.rfind("stairs:", 0) == 0) {
    limits = {nan, 0.4, 0.42, 0.85, nan};
  }
  return limits;
}

double smoothness_excess(const GroupWalk& w, const SmoothnessLimits& limits) {
  const auto excess = [](double value, double limit) {
    return std::isnan(limit) || !(value > limit) ? 0.0 : (value - limit) / limit;
  };
  return excess(w.fastest_knee_fold_deg_per_s, limits.knee_fold_deg_per_s) + excess(w.knee_drop_deg, limits.knee_drop_deg) +
         excess(w.hip_vy_jump_m_per_s, limits.hip_vy_jump_m_per_s) + excess(w.pace_spread, limits.pace_spread) +
         excess(w.cadence_error, limits.cadence_error);
}

namespace {

GroupWalk walk_with(const gait::ControllerSet& set, const world::Terrain& terrain, const gait::WalkSettings& settings,
                    const motion::SpeedGroup& group, int steps);

}  // namespace

GroupWalk walk_group(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                     const motion::SpeedGroup& group, int steps, bool use_set_step) {
  gait::WalkSettings settings;
  settings.body = body::from_height(height_m);
  const double leg = settings.body.leg_length_m();
  settings.speed_m_per_s = group.speed * std::sqrt(gait::kGravityM_S2 * leg);
  if (!use_set_step) settings.step_length_m = group.step_leg_lengths * leg;
  return walk_with(set, terrain, settings, group, steps);
}

GroupWalk walk_default(const gait::ControllerSet& set, const world::Terrain& terrain, double height_m,
                       const motion::SpeedGroup& group, int steps) {
  gait::WalkSettings settings;
  settings.body = body::from_height(height_m);
  return walk_with(set, terrain, settings, group, steps);
}

bool keeps_winter(const GroupWalk& w) {
  const auto& c = w.winter;
  return w.walked && c.hip.rmse_deg <= 7.5 && c.knee.rmse_deg <= 9.5 && c.ankle.rmse_deg <= 7.5 && c.hip.r >= 0.92 &&
         c.knee.r >= 0.92 && c.ankle.r >= 0.65 && w.stance_percent >= 56.0 && w.stance_percent <= 67.0;
}

namespace {

GroupWalk walk_with(const gait::ControllerSet& set, const world::Terrain& terrain, const gait::WalkSettings& settings,
                    const motion::SpeedGroup& group, int steps) {
  GroupWalk judged;
  judged.leg_length_m = settings.body.leg_length_m();
  auto gait = gait::Gait::build(settings, terrain, set);
  if (!gait) return judged;
  judged.step_m = gait->step_length_m();
  judged.speed_m_per_s = judged.step_m / gait->step_period_s();
  judged.tempo_steps_per_min = 60.0 / gait->step_period_s();
  // The walk stepped here rather than by simulate_walk: the hip's vertical velocity and the landings are
  // judged per internal step, the clip sampled as simulate_walk samples it.
  gait::WalkResult walk;
  walk.clip.fps = kFramesPerSecond;
  walk.clip.body = gait->body();
  auto workspace = gait->controllers().make_workspace();
  auto state = gait->start({});
  const double time_limit = 2.0 * gait->step_period_s() * (steps + 2) + 2.0;
  std::size_t next_frame = 0;
  std::vector<double> landings;
  double y = state.hip.y, vy = 0.0, t = 0.0;
  walk.min_x = walk.max_x = state.hip.x;
  while (walk.steps_taken < steps && state.time_s < time_limit) {
    gait->step(state, workspace);
    const double v = (state.hip.y - y) / (state.time_s - t);
    if (state.time_s > 1.0) judged.hip_vy_jump_m_per_s = std::max(judged.hip_vy_jump_m_per_s, std::abs(v - vy));
    y = state.hip.y, vy = v, t = state.time_s;
    if (state.landed) {
      walk.steps_taken = static_cast<int>(state.steps);
      landings.push_back(state.time_s);
    }
    walk.stalled = walk.stalled || state.stalled != 0;
    while (state.time_s >= static_cast<double>(next_frame) / kFramesPerSecond - gait::kFrameTimeToleranceS) {
      auto frame = gait->frame(state);
      frame.time_s = static_cast<double>(next_frame++) / kFramesPerSecond;
      for (const auto& points : frame.legs) {
        walk.min_x = std::min({walk.min_x, points.heel.x, points.toe.x, points.knee.x});
        walk.max_x = std::max({walk.max_x, points.heel.x, points.toe.x, points.knee.x});
      }
      walk.clip.frames.push_back(frame);
    }
  }
  std::vector<double> periods;
  for (std::size_t k = 3; k < landings.size(); ++k) periods.push_back(landings[k] - landings[k - 1]);
  if (!periods.empty())
    judged.cadence_error = std::abs(gait->step_period_s() / motion::median(periods) - 1.0);
  std::vector<double> paces;
  for (std::size_t f = 1; f < walk.clip.frames.size(); ++f) {
    const auto& a = walk.clip.frames[f - 1];
    const auto& b = walk.clip.frames[f];
    if (a.time_s >= 1.5) paces.push_back((b.root.x - a.root.x) * kFramesPerSecond);
  }
  double mean_pace = 0.0;
  for (double v : paces) mean_pace += v / static_cast<double>(paces.size());
  for (double v : paces) judged.pace_spread = std::max(judged.pace_spread, std::abs(v / mean_pace - 1.0));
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
  judged.winter = motion::compare_joint_curves(curves, motion::winter2009_stride());
  for (int side = 0; side < 2; ++side) {
    const auto knee = motion::joint_series(walk.clip, side, motion::Joint::kKnee);
    const auto& frames = walk.clip.frames;
    for (const auto& stride : side == 0 ? left : right) {
      const auto from = knee.begin() + static_cast<std::ptrdiff_t>(stride.toe_off_frame);
      const auto peak = std::max_element(from, knee.begin() + static_cast<std::ptrdiff_t>(stride.end_frame));
      for (auto k = from; k + 1 <= peak; ++k)
        judged.fastest_knee_fold_deg_per_s = std::max(judged.fastest_knee_fold_deg_per_s, (k[1] - k[0]) * kFramesPerSecond);
      // Pre-swing: back from toe off while both feet are down.
      std::size_t pre_swing = stride.toe_off_frame;
      while (pre_swing > 0 && frames[pre_swing - 1].legs[side].contact && frames[pre_swing - 1].legs[1 - side].contact)
        --pre_swing;
      double highest = knee[pre_swing];
      for (auto k = knee.begin() + static_cast<std::ptrdiff_t>(pre_swing); k <= peak; ++k) {
        highest = std::max(highest, *k);
        judged.knee_drop_deg = std::max(judged.knee_drop_deg, highest - *k);
      }
    }
  }
  const motion::TerrainPolyline ground(terrain.vertices_between(walk.min_x - 0.5, walk.max_x + 0.5));
  judged.checks = motion::check_physics(walk.clip, ground);
  return judged;
}

}  // namespace
}  // namespace fuzzygait::training
