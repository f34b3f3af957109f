// The swinging leg: hangs from the hip, its joints moving through the key poses of swing (knee lift,
// toes up for clearance, reach for the footstep) toward the planned contact pose, with a clearance reflex
// that lifts the foot when it comes too near the ground on its way.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double lerp(double a, double b, double t) { return a + (b - a) * std::clamp(t, 0.0, 1.0); }

}  // namespace

void Gait::begin_swing_stage(CharacterState& s, int dof, int stage) const noexcept {
  const auto& leg = s.legs[1 - s.lead];
  const double T = step_period_;
  const double now = s.step_time_s;
  const double t0 = s.toe_off_time_s;
  const double swing_time = std::max(T - t0, 0.2 * T);
  // Going up stairs the foot must rise over the nosing early: the knee lifts higher (its end position for
  // ascent is the contact knee plus the lift) and the thigh reaches forward sooner.
  const bool ascent = s.target.landing == LandingPoint::kBall && s.target.point.y > leg.pivot.y + 0.05;
  const double t_hip = t0 + (ascent ? 0.45 : style_.hip_peak_share) * swing_time;
  const double t_knee = t0 + style_.knee_peak_share * swing_time;
  const double t_ankle = t0 + style_.ankle_clear_share * swing_time;
  const double t_ball = t0 + 0.3 * swing_time;
  const double retraction = degrees_to_radians(ascent ? 12.0 : style_.hip_retraction_deg);
  const double knee_peak = std::min(
      limits_.max.knee, std::max(degrees_to_radians(style_.knee_swing_peak_deg) * knee_lift_,
                                 s.plan.lead.knee + degrees_to_radians(ascent ? 30.0 : 15.0) * knee_lift_));
  Move m;
  switch (dof) {
    case kSwingHip:
      m = stage == 0 ? make_move(ControllerId::kHipSwing, leg.angles.hip, s.plan.lead.hip + retraction, now, t_hip, 0.0)
                     : make_move(ControllerId::kHipSwing, leg.angles.hip, s.plan.lead.hip, now, T, kNaN);
      break;
    case kSwingKnee:
      m = stage == 0 ? make_move(ControllerId::kKneeLift, leg.angles.knee, knee_peak, now, t_knee, kNaN)
                     : make_move(ControllerId::kKneeReach, leg.angles.knee, s.plan.lead.knee, now, T, kNaN);
      break;
    case kSwingAnkle: {
      if (stage == 0) {
        // Level the sole (toes a little up) for the middle of the swing, from the pose expected then.
        const double hip_then = lerp(leg.angles.hip, s.plan.lead.hip + retraction, (t_ankle - t0) / (t_hip - t0));
        const double knee_then = lerp(knee_peak, s.plan.lead.knee, (t_ankle - t_knee) / (T - t_knee));
        const double shank_then = hip_then - s.trunk_pitch - knee_then;
        const double surface = s.target.surface_angle_rad;
        const double ankle = surface + degrees_to_radians(style_.swing_sole_toes_up_deg) - shank_then;
        m = make_move(ControllerId::kAnkleSwing, leg.angles.ankle, std::clamp(ankle, limits_.min.ankle, limits_.max.ankle),
                      now, t_ankle, kNaN);
      } else {
        m = make_move(ControllerId::kAnkleSwing, leg.angles.ankle, s.plan.lead.ankle, now, T, kNaN);
      }
      break;
    }
    default:
      m = stage == 0 ? make_move(ControllerId::kBallSwing, leg.angles.ball, 0.0, now, t_ball, kNaN)
                     : make_move(ControllerId::kBallSwing, leg.angles.ball, s.plan.lead.ball, now, T, kNaN);
      break;
  }
  m.stage = static_cast<std::uint8_t>(stage);
  s.swing[static_cast<std::size_t>(dof)] = m;
}

void Gait::advance_swing(CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept {
  auto& a = s.legs[1 - s.lead].angles;
  for (int dof = 0; dof < 4; ++dof) {
    auto& m = s.swing[static_cast<std::size_t>(dof)];
    if (m.stage == 0 && s.step_time_s >= m.key_time) begin_swing_stage(s, dof, 1);
  }
  a.hip = std::clamp(advance_move(s.swing[kSwingHip], a.hip, ws, dt), limits_.min.hip, limits_.max.hip);
  a.knee = std::clamp(advance_move(s.swing[kSwingKnee], a.knee, ws, dt), limits_.min.knee, limits_.max.knee);
  a.ankle = std::clamp(advance_move(s.swing[kSwingAnkle], a.ankle, ws, dt), limits_.min.ankle, limits_.max.ankle);
  a.ball = std::clamp(advance_move(s.swing[kSwingBall], a.ball, ws, dt), limits_.min.ball, limits_.max.ball);
  if (s.step_time_s > step_period_) {
    reach_for_ground(s, dt);
  } else {
    guard_clearance(s, dt);
  }
}

// Lowest clearance of the swing foot's heel, ball, toe and ankle over the ground under them; a riser just
// ahead (ground rising steeper than any walkable slope) counts as ground already.
double Gait::swing_clearance(const CharacterState& s, double lookahead) const noexcept {
  const auto p = body::leg_points(body_, s.hip, s.trunk_pitch, s.legs[1 - s.lead].angles);
  double lowest = std::numeric_limits<double>::infinity();
  for (Vec2 q : {p.heel, p.ball, p.toe, p.ankle}) {
    const double under = terrain_->height_at(q.x);
    const double ahead = terrain_->height_at(q.x + lookahead);
    const double ground = ahead - under > 0.5 * lookahead ? ahead : under;
    lowest = std::min(lowest, q.y - ground);
  }
  return lowest;
}

// The clearance reflex: while the foot is on its way, keep its lowest point toe_clearance above the
// ground, tapering off over the last part of the swing (in time and in distance) so that it can land.
void Gait::guard_clearance(CharacterState& s, double dt) const noexcept {
  auto& a = s.legs[1 - s.lead].angles;
  const auto p = body::leg_points(body_, s.hip, s.trunk_pitch, a);
  const double landing_x = s.target.landing == LandingPoint::kHeel ? p.heel.x : p.ball.x;
  const double distance_to_go = s.target.point.x - landing_x;
  const double swing_time = std::max(step_period_ - s.toe_off_time_s, 0.2 * step_period_);
  const double time_to_go = (step_period_ - s.step_time_s) / swing_time;
  const double taper = std::min(std::clamp(distance_to_go / (0.25 * step_length_), 0.0, 1.0),
                                std::clamp((time_to_go - 0.1) / 0.15, 0.0, 1.0));
  const double wanted = toe_clearance_ * taper;
  if (wanted <= 0.0) return;
  constexpr double kLookahead = 0.08;
  const double clearance = swing_clearance(s, kLookahead);
  if (clearance >= wanted) return;
  // Move hip, knee and ankle along the gradient of the clearance, as fast as the deficit asks.
  constexpr double kProbe = 1e-3;
  constexpr double kMaxRate = 12.0;  // rad/s
  std::array<double, 3> gradient{};
  double norm = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    CharacterState probe = s;
    auto& b = probe.legs[1 - s.lead].angles;
    (j == 0 ? b.hip : j == 1 ? b.knee : b.ankle) += kProbe;
    gradient[j] = (swing_clearance(probe, kLookahead) - clearance) / kProbe;
    norm += gradient[j] * gradient[j];
  }
  norm = std::sqrt(norm);
  if (norm < 1e-9) return;
  const double rate = kMaxRate * std::min(1.0, (wanted - clearance) / wanted);
  a.hip = std::clamp(a.hip + rate * dt * gradient[0] / norm, limits_.min.hip, limits_.max.hip);
  a.knee = std::clamp(a.knee + rate * dt * gradient[1] / norm, limits_.min.knee, limits_.max.knee);
  a.ankle = std::clamp(a.ankle + rate * dt * gradient[2] / norm, limits_.min.ankle, limits_.max.ankle);
}

// Late for the landing (the tempo's time is up): reach down for the footstep, a little below it, so the
// foot finds the ground within a few steps.
void Gait::reach_for_ground(CharacterState& s, double dt) const noexcept {
  auto& leg = s.legs[1 - s.lead];
  const double pitch = body::sole_pitch(s.trunk_pitch, leg.angles);
  Vec2 goal = s.target.point;
  goal.y -= 0.02;
  const Vec2 ankle = s.target.landing == LandingPoint::kHeel ? body::ankle_from_heel(body_, goal, pitch)
                                                             : body::ankle_from_ball(body_, goal, pitch);
  const auto ik = body::solve_leg_ik(body_, s.hip, s.trunk_pitch, ankle, pitch, leg.angles.ball);
  constexpr double kRate = 3.0;  // rad/s
  auto toward = [&](double& angle, double goal_angle) { angle += std::clamp(goal_angle - angle, -kRate * dt, kRate * dt); };
  toward(leg.angles.hip, ik.angles.hip);
  toward(leg.angles.knee, ik.angles.knee);
  toward(leg.angles.ankle, ik.angles.ankle);
  leg.angles = body::clamp_to_limits(leg.angles, limits_);
}

// How deep the swing foot's lowest point (heel, ball or toe) is below the surface; `point` gets
// 0 heel, 1 ball, 2 toe.
double Gait::landing_depth(const CharacterState& s, int* point) const noexcept {
  const auto p = body::leg_points(body_, s.hip, s.trunk_pitch, s.legs[1 - s.lead].angles);
  const std::array<Vec2, 3> q{p.heel, p.ball, p.toe};
  double deepest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double depth = terrain_->height_at(q[static_cast<std::size_t>(i)].x) - q[static_cast<std::size_t>(i)].y;
    if (depth > deepest) {
      deepest = depth;
      if (point != nullptr) *point = i;
    }
  }
  return deepest;
}

}  // namespace fuzzygait::gait
