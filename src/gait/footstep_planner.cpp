// The footstep planner: the requested step, moved onto ground the whole foot can rest on.
#include "fuzzygait/gait/footstep_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fuzzygait::gait {
namespace {

constexpr double kLevelTolerance = 1e-9;

// Horizontal extent of a flat foot on ground inclined by `angle`: heel to ball, heel to toe tip.
double heel_to_ball_x(const body::SegmentLengths& b, double angle) { return (b.heel_back_m + b.ball_forward_m) * std::cos(angle); }
double heel_to_toe_x(const body::SegmentLengths& b, double angle) { return b.foot_length_m() * std::cos(angle); }

}  // namespace

HeelRange allowed_heel_range(const world::Terrain& terrain, std::size_t feature, const body::SegmentLengths& body,
                             const FootstepRules& rules) {
  const auto features = terrain.features();
  const auto& f = features[feature];
  const double to_ball = heel_to_ball_x(body, f.angle_rad);
  const double to_toe = heel_to_toe_x(body, f.angle_rad);
  HeelRange range{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  if (feature > 0) {
    const auto& prev = features[feature - 1];
    if (prev.y_end > f.y_begin + kLevelTolerance) {
      range.lo = f.x_begin + rules.edge_margin_m;  // a riser up behind: keep the heel out of it
    } else if (prev.y_end < f.y_begin - kLevelTolerance) {
      range.lo = f.x_begin + rules.ball_margin_m - to_ball;  // a drop behind: the heel may overhang
    } else if (std::abs(prev.angle_rad - f.angle_rad) > kLevelTolerance) {
      range.lo = f.x_begin + rules.edge_margin_m;  // a kink: the whole foot on this piece
    }
  }
  if (feature + 1 < features.size()) {
    const auto& next = features[feature + 1];
    if (next.y_begin > f.y_end + kLevelTolerance) {
      range.hi = f.x_end - rules.edge_margin_m - to_toe;  // a riser up ahead: toes clear of it
    } else if (next.y_begin < f.y_end - kLevelTolerance) {
      range.hi = f.x_end - rules.ball_margin_m - to_ball;  // a drop ahead: the toes may overhang
    } else if (std::abs(next.angle_rad - f.angle_rad) > kLevelTolerance) {
      range.hi = f.x_end - rules.edge_margin_m - to_toe;
    }
  }
  return range;
}

Footstep footstep_at(const world::Terrain& terrain, double heel_x, const body::SegmentLengths& body,
                     bool forefoot_first) {
  Footstep step;
  // The feature under the ball decides: on an ascending tread the heel overhangs the lower one.
  const double angle_guess = terrain.surface_angle_at(heel_x);
  const double ball_x = heel_x + heel_to_ball_x(body, angle_guess);
  step.feature = terrain.feature_index_at(ball_x);
  step.surface_angle_rad = terrain.features()[step.feature].angle_rad;
  step.heel_x = heel_x;
  step.landing = forefoot_first ? LandingPoint::kBall : LandingPoint::kHeel;
  const double x = forefoot_first ? heel_x + heel_to_ball_x(body, step.surface_angle_rad) : heel_x;
  // The foot lies on its own feature's line (at a riser's x the terrain's answer is the higher side).
  const auto& f = terrain.features()[step.feature];
  const double y = std::isfinite(f.x_begin) ? f.y_begin + std::tan(f.angle_rad) * (x - f.x_begin) : f.y_end;
  step.point = {x, std::isfinite(y) ? y : terrain.height_at(x)};
  return step;
}

Footstep plan_footstep(const world::Terrain& terrain, const body::SegmentLengths& body, double stance_heel_x,
                       double step_length_m, const FootstepRules& rules) {
  const auto features = terrain.features();
  const double angle = terrain.surface_angle_at(stance_heel_x + 0.5 * step_length_m);
  // Downhill, walkers shorten their steps (about 0.45 L at 15-17 degrees, gait_facts.md); so they do
  // stepping off stairs.
  if (angle < 0.0) step_length_m *= std::max(0.6, 1.0 + 1.5 * angle);
  const std::size_t under_stance = terrain.feature_index_at(stance_heel_x + heel_to_ball_x(body, angle));
  const bool drop_ahead = under_stance + 1 < features.size() &&
                          features[under_stance + 1].y_begin < features[under_stance].y_end - kLevelTolerance;
  const double off_stairs = features[under_stance].type == world::FeatureType::kTread && drop_ahead ? 0.65 : 1.0;
  const double nominal = stance_heel_x + off_stairs * step_length_m * std::cos(angle);
  const double min_x = stance_heel_x + rules.min_step_share * step_length_m;
  const double max_x = stance_heel_x + rules.max_step_share * step_length_m;
  const std::size_t stance_feature = terrain.feature_index_at(stance_heel_x + heel_to_ball_x(body, angle));
  const std::size_t last = terrain.feature_index_at(max_x + body.foot_length_m());

  const bool stance_on_tread = features[stance_feature].type == world::FeatureType::kTread;
  double best = nominal;
  double best_distance = std::numeric_limits<double>::infinity();
  bool onto_tread = false;
  for (std::size_t i = stance_feature; i <= last && i < features.size(); ++i) {
    auto range = allowed_heel_range(terrain, i, body, rules);
    if (range.empty() && features[i].type == world::FeatureType::kTread) {
      // A tread hardly longer than the foot (a tall walker, a short run): the foot goes on it with less
      // margin rather than striding over it.
      FootstepRules tight = rules;
      tight.edge_margin_m *= 0.25;
      tight.ball_margin_m *= 0.25;
      range = allowed_heel_range(terrain, i, body, tight);
      const bool down = i > 0 && features[i - 1].y_end > features[i].y_begin + kLevelTolerance;
      if (range.empty() && down && features[i].x_end - features[i].x_begin > 2.0 * rules.ball_margin_m) {
        // Going down, a tread shorter than heel to ball: the foot stands on its ball near the nosing, the
        // toes over the edge and the heel held up clear of the riser behind (Gait::resting_pitch).
        range.lo = range.hi = features[i].x_end - rules.ball_margin_m - heel_to_ball_x(body, features[i].angle_rad);
      }
    }
    if (range.empty()) continue;
    if (rules.stay_above_drop && i != stance_feature && features[i].y_begin < features[i - 1].y_end - kLevelTolerance &&
        std::isfinite(best_distance)) {
      break;  // asked to stop at the edge: the best footstep on this level is the step
    }
    if (features[i].type == world::FeatureType::kTread && i != stance_feature) {
      // One step per tread: the first tread ahead, the foot in the middle of its usable part. On the
      // stairs it is the only choice; on the approach, only if it is nearer the requested step.
      const double lo = std::max(range.lo, stance_heel_x + 0.1 * step_length_m);
      // The last tread runs on into level ground (no edge ahead): its middle is nowhere, so the foot
      // goes where the step asks, but clear of the riser behind.
      // At the foot of stairs the forefoot lands first, maybe a little short, and the heel then comes
      // down behind the ball: there is room, so keep it well clear of the last riser.
      constexpr double kFootOfStairsMarginM = 0.05;
      const bool foot_of_stairs = !std::isfinite(range.hi) && features[i].y_begin < features[i - 1].y_end;
      const double mid = std::isfinite(range.hi) ? 0.5 * (lo + range.hi)
                                                 : std::max({lo, nominal, foot_of_stairs ? features[i].x_begin + kFootOfStairsMarginM : lo});
      // Onto stairs going down, stop at the edge first unless that step would be very short: the first
      // tread is then one short step down rather than a long stride into the drop.
      const bool down = features[i].y_begin < features[i - 1].y_end;
      const bool edge_is_fine = std::isfinite(best_distance) && best - stance_heel_x >= 0.45 * step_length_m;
      if (lo <= range.hi && mid <= stance_heel_x + 1.1 * step_length_m &&
          (stance_on_tread || (down ? !edge_is_fine : std::abs(mid - nominal) < best_distance))) {
        best = mid;
        onto_tread = true;
      }
      break;
    }
    const double lo = std::max(range.lo, min_x);
    const double hi = std::min(range.hi, max_x);
    if (lo > hi) continue;
    const double candidate = std::clamp(nominal, lo, hi);
    if (std::abs(candidate - nominal) < best_distance) {
      best_distance = std::abs(candidate - nominal);
      best = candidate;
    }
  }
  // Forefoot first onto a tread and when stepping down off one (Riener 2002).
  auto step = footstep_at(terrain, best, body, onto_tread);
  if (!onto_tread && stance_on_tread && step.point.y < features[stance_feature].y_end - kLevelTolerance) {
    step = footstep_at(terrain, best, body, true);
  }
  return step;
}

}  // namespace fuzzygait::gait
