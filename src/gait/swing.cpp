// The swinging leg hangs from the hip and carries its foot from where it left the ground to its footstep.
// The controllers decide the timing and spacing of four degrees of freedom: progress along the way (hip
// controller), the lift above the straight line (knee lift, then knee reach), the sole's pitch (ankle) and
// the toes (ball). Geometry decides the rest: the lift is high enough to keep the toe clearance over the
// ground on the way (stairs: over the nosing), and the leg's angles follow by IK from the hip, so the foot
// lands on its footstep at the tempo's time, coming down onto it rather than skimming the ground.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kPathSamples = 24;
// How far ahead of (and behind) its points the clearance reflex looks at the ground under the swing foot.
constexpr double kSwingLookM = 0.05;
// How far either side of a foot point lift_for_clearance takes the ground as the point's.
constexpr double kPathLookM = 0.03;

// How much of its peak the lift still has at path progress p (the reach down is spread over the second half).
double lift_share(double p) { return p <= 0.5 ? 1.0 : std::max(0.0, (1.0 - p) / 0.5); }

Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }

// The swing ankle the lift's plan expects at way p: as its moves go, to the swing's angle by p_clear, then on to
// the contact angle, which its controller (fast from the start) reaches well before the landing. On stairs the
// plan takes whichever leaves the toes lower, this or an ankle that is only neutral by 0.6 of the way and at the
// contact angle on landing: the nosings leave no room for a reflex that lifts late.
struct PlannedAnkle {
  double toe_off, swing, contact, p_clear;
  bool on_stairs;
  double at(double p) const noexcept {
    const double p_contact = 0.75 + 0.25 * p_clear;
    double angle = p < p_clear     ? toe_off + (swing - toe_off) * p / p_clear
                   : p < p_contact ? swing + (contact - swing) * (p - p_clear) / (p_contact - p_clear)
                                   : contact;
    if (on_stairs) {
      const double slow_ankle = p < 0.6 ? toe_off * (1.0 - p / 0.6) : contact * (p - 0.6) / 0.4;
      angle = std::min(angle, slow_ankle);
    }
    return angle;
  }
};

}  // namespace

// The swing ankle's way at progress p, before the lift: a straight line, except going down to ground
// well below (stairs down), where the foot first travels forward, easing down toward the last edge's
// height (swing_edge_y), until its heel is past that edge, and then goes down, as walkers do, instead of
// cutting the corner of the nosing and needing a lift that folds the leg.
Vec2 Gait::swing_path(const CharacterState& s, double p) const noexcept {
  const Vec2 d = s.swing_to - s.swing_from;
  if (s.swing_drop_at < 0.0) return s.swing_from + d * p;
  const double x = s.swing_from.x + d.x * p;
  if (p <= s.swing_drop_at && s.swing_drop_at > 0.0) {
    const double t = p / s.swing_drop_at;
    return {x, s.swing_from.y + (s.swing_edge_y - s.swing_from.y) * t * t};
  }
  const double t = (p - s.swing_drop_at) / (1.0 - s.swing_drop_at);
  return {x, s.swing_edge_y + (s.swing_to.y - s.swing_edge_y) * t * t};  // eased: no jolt at the edge
}

// What the clearance of one sample on the swing's way reads that does not depend on the lift: computed
// once per swing, not once per pass.
struct Gait::PathSample {
  Vec2 base;           // swing_path at p: the ankle before the lift
  Vec2 hip;            // the hip expected then
  SinCos ankle;        // the ankle the plan expects then (PlannedAnkle)
  double share;        // lift_share(p)
  double landing_x;    // points past this are over the tread the foot lands on (up stairs; +inf elsewhere)
};

// Onto a tread above the one the foot leaves.
bool Gait::swings_up_stairs(const CharacterState& s) const noexcept {
  return terrain_->features()[s.target.feature].type == world::FeatureType::kTread &&
         s.swing_to.y > s.swing_from.y + kStepEdgeM;
}

// The swing ankle's angle after push off (its first move's end): the style's, up stairs the stairs' (toes
// up over the nosing). A foot that leaves with the ankle flexed further (stairs down) keeps it: pointing the
// toes there would drop them onto the nosing they swing back over.
double Gait::swing_ankle_aim(const CharacterState& s) const noexcept {
  const double aim = swings_up_stairs(s) ? style_.stair_ascent_swing_ankle_deg : style_.swing_sole_toes_up_deg;
  return std::max(degrees_to_radians(aim), s.swing_value[kSwingAnkle]);
}

// The lift needed above the straight path so that heel, ball and toe stay toe_clearance over the ground,
// for a foot pitched between its lift-off and landing pitch. Two passes: the second looks again with the
// first's lift (the foot then pitches with the shank), unless the first needed none, when it would find
// exactly the same.
double Gait::lift_for_clearance(const CharacterState& s) const noexcept {
  std::array<PathSample, kPathSamples> samples;
  std::size_t count = 0;
  // Early in the swing the way lags the clock (the thigh gathers speed): about half the time's share.
  const double p_lifted = 0.5 * style_.knee_peak_share;
  const double toe_off_ankle = s.swing_value[kSwingAnkle];
  const auto& features = terrain_->features();
  const bool on_stairs = features[s.target.feature].type == world::FeatureType::kTread ||
                         features[terrain_->feature_index_at(s.swing_from.x)].type == world::FeatureType::kTread;
  // Up stairs the ankle's aim already holds the toes up over the nosing; the cautious model, pointed toes
  // and a shank the lift tilts back, would ask for more lift, which tilts it further.
  const bool up = swings_up_stairs(s);
  const PlannedAnkle ankle{toe_off_ankle, swing_ankle_aim(s), s.plan.lead.ankle, 0.5 * style_.ankle_clear_share,
                           on_stairs && !up};
  // Over the tread it lands on the foot is coming down onto it: the clearance asked there tapers with the
  // lift. Asked in full late in the swing, where the lift's share is small, it would multiply the peak.
  const double landing_x = up ? features[s.target.feature].x_begin : std::numeric_limits<double>::infinity();
  for (int i = 1; i < kPathSamples; ++i) {
    const double p = static_cast<double>(i) / kPathSamples;
    if (p > 0.97) break;
    // Until the lift is up the toes are leaving the ground, and the clearance reflex keeps them off it:
    // planned for, the foot still pitched from push off would ask for the lift of a folded knee. Not on
    // stairs, where the toes leaving a tread swing back over its nosing going down, and must be over the
    // next riser soon going up.
    if (p < p_lifted && !on_stairs) continue;
    samples[count++] = {swing_path(s, p), lerp(s.hip, s.plan.hip, p), sincos(ankle.at(p)), lift_share(p), landing_x};
  }
  double lift = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    double needed = 0.0;
    for (std::size_t i = 0; i < count; ++i) needed = std::max(needed, lift_needed_at(s, samples[i], lift));
    lift = std::max(lift, needed);
    if (lift == 0.0) break;
  }
  return lift;
}

// The lift one sample needs (at its share of the peak), with the foot placed by IK under `lift`.
double Gait::lift_needed_at(const CharacterState& s, const PathSample& sample, double lift) const noexcept {
  Vec2 ankle = sample.base;
  ankle.y += lift * sample.share;
  // The sole's pitch is the shank's angle plus the ankle's: the shank's direction (sin t, -cos t) turned
  // by the ankle, without an angle (46 samples a swing).
  const Vec2 shank = body::shank_direction(body_, sample.hip, s.trunk_pitch, ankle);
  const double sin_t = shank.x, cos_t = -shank.y;
  const SinCos v{sin_t * sample.ankle.cos + cos_t * sample.ankle.sin,
                 cos_t * sample.ankle.cos - sin_t * sample.ankle.sin};
  const Vec2 d{v.cos, v.sin}, n{-v.sin, v.cos};
  const Vec2 sole = n * (-body_.ankle_height_m);
  const std::array<Vec2, 3> points{sole - d * body_.heel_back_m, sole + d * body_.ball_forward_m,
                                   sole + d * (body_.ball_forward_m + body_.toe_m)};
  const Vec2 base = sample.base;
  const std::array<double, 3> xs{base.x + points[0].x, base.x + points[1].x, base.x + points[2].x};
  const GroundSpan span = ground_span(std::min({xs[0], xs[1], xs[2]}) - kPathLookM,
                                      std::max({xs[0], xs[1], xs[2]}) + kPathLookM);
  double need = -1e9;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = xs[k];
    const double ground =
        std::max({ground_in(span, x), ground_in(span, x + kPathLookM), ground_in(span, x - kPathLookM)});
    const double clearance = x > sample.landing_x ? toe_clearance_ * sample.share : toe_clearance_;
    need = std::max(need, ground + clearance - (base.y + points[k].y));
  }
  return need / std::max(sample.share, 0.15);
}

void Gait::begin_swing_stage(CharacterState& s, int dof, int stage, double now) const noexcept {
  const double T = step_period_;
  const double t0 = s.toe_off_time_s;
  const double swing_time = std::max(T - t0, 0.2 * T);
  const double t_lift = t0 + style_.knee_peak_share * swing_time;
  const double t_pitch = t0 + style_.ankle_clear_share * swing_time;
  const double t_ball = t0 + 0.3 * swing_time;
  // The lift is down by the style's share of the swing (1: at the tempo's time, as the shipped sets do).
  const double t_reach = style_.knee_reach_share < 1.0 ? std::max(now, t0 + style_.knee_reach_share * swing_time) : T;
  const auto value = [&](int k) { return s.swing_value[static_cast<std::size_t>(k)]; };
  Move m;
  switch (dof) {
    case kSwingProgress:
      m = make_move(ControllerId::kHipSwing, value(kSwingProgress), 1.0, now, T, kNaN);
      break;
    case kSwingLift:
      m = stage == 0 ? make_move(ControllerId::kKneeLift, value(kSwingLift), s.swing_lift_peak, now, t_lift, kNaN)
                     : make_move(ControllerId::kKneeReach, value(kSwingLift), 0.0, now, t_reach, kNaN);
      break;
    case kSwingAnkle:
      // The swing angle (swing_ankle_aim) by the style's share of the swing, then the contact angle.
      m = stage == 0 ? make_move(ControllerId::kAnkleSwing, value(kSwingAnkle), swing_ankle_aim(s), now, t_pitch, kNaN)
                     : make_move(ControllerId::kAnkleSwing, value(kSwingAnkle), s.plan.lead.ankle, now, T, kNaN);
      break;
    default:
      m = stage == 0 ? make_move(ControllerId::kBallSwing, s.legs[1 - s.lead].angles.ball, 0.0, now, t_ball, kNaN)
                     : make_move(ControllerId::kBallSwing, s.legs[1 - s.lead].angles.ball, s.plan.lead.ball, now, T, kNaN);
      break;
  }
  m.stage = static_cast<std::uint8_t>(stage);
  if (dof == kSwingProgress) m.stage = 1;  // one move, lift-off to landing
  s.swing[static_cast<std::size_t>(dof)] = m;
}

void Gait::begin_swing(CharacterState& s) const noexcept {
  auto& leg = s.legs[1 - s.lead];
  const auto p = body::leg_points(body_, s.hip, s.trunk_pitch, leg.angles);
  s.swing_from = p.ankle;
  s.swing_to = s.target.landing == LandingPoint::kHeel
                   ? body::ankle_from_heel(body_, {s.target.point.x, s.target.point.y - kLandingAimM}, s.plan.lead_sole_pitch)
                   : body::ankle_from_ball(body_, {s.target.point.x, s.target.point.y - kLandingAimM}, s.plan.lead_sole_pitch);
  s.swing_value = {0.0, 0.0, leg.angles.ankle};
  s.swing_drop_at = -1.0;
  s.swing_edge_y = s.swing_from.y;
  const double run = s.swing_to.x - s.swing_from.x;
  if (s.target.point.y < terrain_->height_at(p.ball.x) - kStepEdgeM && run > 0.0) {
    const double edge_x = terrain_->features()[s.target.feature].x_begin;
    constexpr double kPastEdgeM = 0.01;
    s.swing_drop_at = std::clamp((edge_x + body_.heel_back_m + kPastEdgeM - s.swing_from.x) / run, 0.0, 0.95);
    // Over the tread between (the stance foot's), the foot need not stay as high as the tread it left: by
    // the last edge it is most of the way down to that edge's height. Held up there to the edge, the knee
    // folded past 115 deg under a pelvis going down; all the way down, it reached the tread late and stretched.
    constexpr double kDownByEdge = 0.75;
    const double edge_y = terrain_->height_at(edge_x - kPastEdgeM);
    s.swing_edge_y = s.swing_from.y - kDownByEdge * std::max(0.0, terrain_->height_at(p.ball.x) - edge_y);
  }
  const double style_lift = 0.03 * body_.leg_length_m() * knee_lift_;
  s.swing_lift_peak = std::max(style_lift, lift_for_clearance(s));
  for (int dof = 0; dof < 4; ++dof) begin_swing_stage(s, dof, 0, s.step_time_s);
}

Gait::SwingFoot Gait::place_swing_leg(CharacterState& s) const noexcept {
  auto& leg = s.legs[1 - s.lead];
  const double progress = s.swing_value[kSwingProgress];
  Vec2 ankle = swing_path(s, progress);
  ankle.y += s.swing_value[kSwingLift];
  if (style_.heel_strike_knee_deg > 0.0 && progress > 0.5 && s.step_time_s <= step_period_) {
    // Terminal swing in a style that lands on a flexed knee: the knee unfolds no further than that, the
    // foot on the hip's line to its way (a little short of it) until the pelvis comes close enough.
    const double knee = degrees_to_radians(style_.heel_strike_knee_deg);
    const double span = std::sqrt(body_.thigh_m * body_.thigh_m + body_.shank_m * body_.shank_m +
                                  2.0 * body_.thigh_m * body_.shank_m * std::cos(knee));
    const Vec2 reach = ankle - s.hip;
    const double distance = std::sqrt(dot(reach, reach));
    if (distance > span) ankle = s.hip + reach * (span / distance);
  }
  auto angles = body::solve_leg_ik(body_, s.hip, s.trunk_pitch, ankle, 0.0, leg.angles.ball).angles;
  angles.ankle = s.swing_value[kSwingAnkle];
  leg.angles = body::clamp_to_limits(angles, limits_);
  return swing_foot(s);
}

Gait::SwingFoot Gait::swing_foot(const CharacterState& s) const noexcept {
  SwingFoot foot;
  foot.points = body::leg_points(body_, s.hip, s.trunk_pitch, s.legs[1 - s.lead].angles);
  const body::LegPoints& p = foot.points;
  foot.around = ground_span(std::min({p.heel.x, p.ball.x, p.toe.x, p.ankle.x}) - kSwingLookM,
                            std::max({p.heel.x, p.ball.x, p.toe.x, p.ankle.x}) + kSwingLookM);
  foot.ground = {ground_in(foot.around, p.heel.x), ground_in(foot.around, p.ball.x),
                 ground_in(foot.around, p.toe.x)};
  return foot;
}

Gait::GroundSpan Gait::ground_span(double lo, double hi) const noexcept {
  GroundSpan span{nullptr, lo, hi};
  const std::size_t first = terrain_->feature_index_at(lo);
  if (first == terrain_->feature_index_at(hi)) span.piece = &terrain_->features()[first];
  return span;
}

double Gait::ground_off_span(double x) const noexcept {
  return terrain_->height_at(x);
}

constexpr double kArrivedProgress = 0.97;

Gait::SwingFoot Gait::advance_swing(CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept {
  for (int dof = 1; dof < 4; ++dof) {
    auto& m = s.swing[static_cast<std::size_t>(dof)];
    // As in stance: the stage begins at the start of this step, where the state is.
    if (m.stage == 0 && s.step_time_s >= m.key_time) begin_swing_stage(s, dof, 1, s.step_time_s - dt);
  }
  for (std::size_t k = 0; k < 3; ++k) s.swing_value[k] = advance_move(s.swing[k], s.swing_value[k], ws, dt);
  auto& ball = s.legs[1 - s.lead].angles.ball;
  ball = std::clamp(advance_move(s.swing[kSwingBall], ball, ws, dt), limits_.min.ball, limits_.max.ball);
  // A heel arrived above its footstep before the tempo's time is up (the pelvis lower than planned, on a
  // steep slope with long thighs): reach down now rather than hover a few mm above the ground. Not on a
  // forefoot landing (stairs): there the foot may still be passing a nosing.
  const bool arrived = s.target.landing == LandingPoint::kHeel && s.swing_value[kSwingProgress] > kArrivedProgress;
  if (s.step_time_s > step_period_ || arrived) reach_for_ground(s, dt);
  SwingFoot foot = place_swing_leg(s);
  guard_clearance(s, dt, foot);
  keep_out_of_ground(s, foot);
  return foot;
}

// In the first half of the swing no foot point may be in the ground (there it is never a landing): a toe
// still bent from push off would dig in as the foot lifts. Raise the swing path by the depth, a few passes
// since the foot turns with the shank as the ankle rises.
void Gait::keep_out_of_ground(CharacterState& s, SwingFoot& foot) const noexcept {
  if (s.swing_value[kSwingProgress] >= 0.5) return;
  for (int pass = 0; pass < 16; ++pass) {
    const double depth = landing_depth(foot, nullptr);
    if (depth <= 0.0) return;
    s.swing_value[kSwingLift] += 1.5 * depth + 1e-8;
    foot = place_swing_leg(s);
  }
}

// The ground the footstep lies on, extended along its own line (a slope keeps rising, a tread stays level).
double Gait::footstep_ground(const CharacterState& s, double x) const noexcept {
  // Level footsteps (flat ground, every tread) need no tangent: asked several times a step.
  const double angle = s.target.surface_angle_rad;
  const double slope = angle == 0.0 ? 0.0 : std::tan(angle);
  return s.target.point.y + slope * (x - s.target.point.x);
}

// Lowest clearance of the swing foot's heel, ball, toe and ankle over the ground under them; a riser just
// ahead (ground rising steeper than any walkable slope) counts as ground already, and so, with lookbehind,
// does an edge just behind (the toes leaving a tread over its nosing swing back over it as the knee folds).
double Gait::swing_clearance(const SwingFoot& foot, double lookahead, double lookbehind) const noexcept {
  const body::LegPoints& p = foot.points;
  const std::array<Vec2, 4> points{p.heel, p.ball, p.toe, p.ankle};
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 q = points[k];
    const double under = k < foot.ground.size() ? foot.ground[k] : ground_in(foot.around, q.x);
    const double ahead = ground_in(foot.around, q.x + lookahead);
    double ground = ahead - under > 0.5 * lookahead ? ahead : under;
    if (lookbehind > 0.0) {
      const double behind = ground_in(foot.around, q.x - lookbehind);
      if (behind - under > 0.5 * lookbehind) ground = std::max(ground, behind);
    }
    lowest = std::min(lowest, q.y - ground);
  }
  return lowest;
}

// The clearance reflex: while the foot is on its way, keep its lowest point toe_clearance above the
// ground by lifting it more, tapering off near the footstep so that it can land.
void Gait::guard_clearance(CharacterState& s, double dt, SwingFoot& foot) const noexcept {
  const double progress = s.swing_value[kSwingProgress];
  // Near the footstep the reflex lets go so the foot can land, but never over ground higher than the
  // footstep (an edge or nosing the foot must still pass).
  const body::LegPoints& points = foot.points;
  const std::array<Vec2, 3> feet{points.heel, points.ball, points.toe};
  bool over_higher_ground = false;
  for (std::size_t k = 0; k < feet.size(); ++k) {
    over_higher_ground = over_higher_ground || foot.ground[k] > footstep_ground(s, feet[k].x) + kStepEdgeM;
  }
  const double taper = over_higher_ground ? 1.0 : std::clamp((0.92 - progress) / 0.12, 0.0, 1.0);
  const double wanted = toe_clearance_ * taper;
  // A heel landing lets go of the heel only: the toes, still pointing down while the knee unfolds, keep
  // half the clearance until the heel is down (uphill, they would otherwise brush the slope ahead).
  // Not once the foot is reaching for the ground (late, or arrived): then the heel must come down.
  const bool reaching = s.step_time_s > step_period_ || progress > kArrivedProgress;
  const double forefoot_wanted =
      s.target.landing == LandingPoint::kHeel && !reaching ? toe_clearance_ * std::max(taper, 0.5) : wanted;
  if (forefoot_wanted <= 0.0) return;
  // Early in the swing the foot may drift back over the edge it left (stairs down).
  const double lookbehind = progress < 0.3 ? kSwingLookM : 0.0;
  const double clearance = swing_clearance(foot, kSwingLookM, lookbehind);
  // Over the ground right under them (foot.ground: heel, ball, toe): a riser ahead is the heel's to clear.
  const double forefoot = std::min(foot.points.ball.y - foot.ground[1], foot.points.toe.y - foot.ground[2]);
  const double deficit = std::max(wanted > 0.0 ? (wanted - clearance) / wanted : 0.0,
                                  (forefoot_wanted - forefoot) / forefoot_wanted);
  if (deficit <= 0.0) return;
  // m/s at the full deficit; faster before a riser ahead, which the foot must be over by the time it gets
  // there (a long step over short treads: the toes passed a nosing 4.9 mm over it at 1.5 m/s).
  constexpr double kLiftRate = 1.5, kRiserLiftRate = 2.0;
  const double under = std::min({foot.points.heel.y - foot.ground[0], forefoot});
  const double rate = clearance < under - 1e-9 ? kRiserLiftRate : kLiftRate;
  s.swing_value[kSwingLift] += rate * dt * std::min(1.0, deficit);
  foot = place_swing_leg(s);
}

// Late for the landing (the tempo's time is up): keep reaching down until the foot finds the ground.
void Gait::reach_for_ground(CharacterState& s, double dt) const noexcept {
  constexpr double kReachSpeed = 0.3;  // m/s
  s.swing_value[kSwingLift] -= kReachSpeed * dt;
  s.swing_value[kSwingProgress] = 1.0;
  if (s.step_time_s > step_period_ && s.legs[1 - s.lead].angles.knee < degrees_to_radians(1.0)) {
    // The leg is straight and still short of the ground (a long step down off stairs): point the toes.
    constexpr double kPointRate = 0.8;  // rad/s
    auto& ankle = s.swing[kSwingAnkle];
    ankle.to = std::max(std::min(ankle.to, s.swing_value[kSwingAnkle]) - kPointRate * dt, limits_.min.ankle);
    s.swing_value[kSwingAnkle] = ankle.to;
  }
}

// How deep the swing foot's lowest point (heel, ball or toe) is below the surface; `point` gets
// 0 heel, 1 ball, 2 toe.
double Gait::landing_depth(const SwingFoot& foot, int* point) const noexcept {
  const body::LegPoints& p = foot.points;
  const std::array<Vec2, 3> q{p.heel, p.ball, p.toe};
  double deepest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double depth = foot.ground[static_cast<std::size_t>(i)] - q[static_cast<std::size_t>(i)].y;
    if (depth > deepest) {
      deepest = depth;
      if (point != nullptr) *point = i;
    }
  }
  return deepest;
}

}  // namespace fuzzygait::gait
