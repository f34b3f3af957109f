// The character's step: stance, double support, swing and the events between them.
#include "fuzzygait/gait/character.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fuzzygait::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// On time and this near the surface, the foot is down (the pelvis settles by at most this much).
constexpr double kLandingSnap = 0.0015;  // m
constexpr double kTrunkRate = 0.35;  // rad/s: the trunk leans in or out over a few steps, never jumps

// splitmix64: a portable, seedable stream for random start poses.
struct SplitMix {
  std::uint64_t state;
  double next_unit() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }
  double between(double lo, double hi) { return lo + (hi - lo) * next_unit(); }
};

// How far a foot hanging from a hip at (hip_x, 0) must rise so no point of it is below the ground: its
// deepest point's depth. On the level lead-in: minus its lowest y, bit for bit.
double foot_depth(const world::Terrain& terrain, double hip_x, const body::LegPoints& p) {
  return std::max({terrain.height_at(hip_x + p.heel.x) - p.heel.y, terrain.height_at(hip_x + p.ball.x) - p.ball.y,
                   terrain.height_at(hip_x + p.toe.x) - p.toe.y});
}

// The hip's x that stands both feet just behind x_m (their front 2 cm short of it) and, away from the
// default start on the level lead-in (x_m = 0, kept bit for bit), the supporting foot (the one nearest the
// ground) on one piece of ground, as it lies now and once rolled flat on its heel or ball: else moved back
// to end 2 cm short of the end of the piece under its back (a riser, a stair's edge, a change of slope).
double standing_hip_x(const world::Terrain& terrain, const body::SegmentLengths& body, double x_m,
                      const std::array<body::LegPoints, 2>& p) {
  constexpr double kMarginM = 0.02;
  double front = -std::numeric_limits<double>::infinity();
  for (const auto& q : p) front = std::max({front, q.heel.x, q.ball.x, q.toe.x});
  double hip_x = x_m + std::min(0.0, -kMarginM - front);
  if (x_m == 0.0) return hip_x;
  for (int tries = 0; tries < 4; ++tries) {  // moving back may bring the other foot down first
    const auto& q = foot_depth(terrain, hip_x, p[1]) > foot_depth(terrain, hip_x, p[0]) ? p[1] : p[0];
    auto depth_of = [&](Vec2 point) { return terrain.height_at(hip_x + point.x) - point.y; };
    const bool on_heel = depth_of(q.heel) > depth_of(q.ball);  // as Gait::start picks the pivot
    const double heel_to_ball = body.heel_back_m + body.ball_forward_m;
    const double back = std::min(q.heel.x, on_heel ? q.heel.x : q.ball.x - heel_to_ball);
    const double reach = std::max({q.ball.x, q.toe.x, on_heel ? q.heel.x + body.foot_length_m() : q.ball.x});
    const auto& piece = terrain.feature_at(hip_x + back);
    // A tread a little longer than the foot leaves it less than the margin, shared front and back; a foot
    // longer than its piece hangs over the piece's start.
    const double room = piece.x_end - piece.x_begin - (reach - back);
    const double piece_end = piece.x_end - std::clamp(0.5 * room, 0.0, kMarginM);
    if (hip_x + reach <= piece_end) break;
    hip_x = piece_end - reach;
    if (room < 0.0) break;
  }
  return hip_x;
}

}  // namespace

double start_x_limit_m(const world::Terrain& terrain) noexcept {
  return terrain.scene_end_x() > 0.0 ? terrain.scene_end_x() : kLevelStartLimitM;
}

std::string check_start_x(double x_m, const world::Terrain& terrain) {
  const double limit = start_x_limit_m(terrain);
  if (std::isfinite(x_m) && x_m >= 0.0 && x_m <= limit) return {};
  return "start x: expected metres along the terrain from 0 to " + std::to_string(limit) + ", got " +
         std::to_string(x_m);
}

Result<Gait> Gait::build(const WalkSettings& settings, const world::Terrain& terrain, const ControllerSet& controllers) {
  Diagnostics problems;
  auto limits = body::build_joint_limits(settings.limits);
  if (!limits) problems.insert(problems.end(), limits.errors().begin(), limits.errors().end());
  Gait gait;
  gait.body_ = settings.body;
  gait.terrain_ = &terrain;
  gait.controllers_ = &controllers;
  // Zero means the style's default; anything else must be a positive number.
  auto pick = [](double given, double fallback) { return given == 0.0 ? fallback : given; };
  auto positive = [&](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0)) problems.push_back({"", 0, 0, std::string(what) + ": expected a positive number"});
  };
  const double leg = settings.body.leg_length_m();
  const double speed = settings.speed_m_per_s;
  double step = settings.step_length_m, tempo = settings.tempo_steps_per_min;
  if (speed != 0.0) {
    positive(speed, "speed");
    if (step != 0.0 && tempo != 0.0)
      problems.push_back({"", 0, 0, "speed, step length and tempo: give at most two (the third follows)"});
    if (!problems.empty()) return problems;
    if (step == 0.0 && tempo == 0.0)
      step = controllers.style_at(gait::dimensionless_speed(speed, leg)).step_length_leg_lengths * leg;
    if (step == 0.0) step = speed * 60.0 / tempo;
    if (tempo == 0.0) tempo = speed * 60.0 / step;
  }
  const auto& defaults = controllers.style();
  gait.step_length_ = pick(step, defaults.step_length_leg_lengths * leg);
  tempo = pick(tempo, defaults.tempo_steps_per_min);
  gait.dt_ = settings.time_step_s;
  positive(gait.step_length_, "step length");
  positive(tempo, "tempo");
  positive(gait.dt_, "time step");
  if (!problems.empty()) return problems;
  gait.speed_ = gait::dimensionless_speed(gait.step_length_ * tempo / 60.0, leg);
  const Style style = controllers.style_at(gait.speed_);
  gait.style_ = style;
  gait.knee_lift_ = pick(settings.knee_lift, style.knee_lift);
  gait.toe_clearance_ = pick(settings.toe_clearance_m, style.toe_clearance_m);
  positive(gait.knee_lift_, "knee lift");
  positive(gait.toe_clearance_, "toe clearance");
  if (!problems.empty()) return problems;
  gait.limits_ = limits.value();
  gait.step_period_ = 60.0 / tempo;
  // Without a style controller that sets it, double support shrinks as the walk gets faster: stance 62 %
  // of the stride slow, 56 % very fast (Schwartz 2008); the style's share holds at the style's tempo.
  if (!controllers.follows_speed("double_support_share"))
    gait.style_.double_support_share =
        std::clamp(style.double_support_share * style.tempo_steps_per_min / tempo, 0.1, 0.36);
  return gait;
}

void Gait::plan_step(CharacterState& s) const noexcept {
  auto& lead = s.legs[s.lead];
  const double surface = terrain_->surface_angle_at(lead.pivot.x);
  const Vec2 along{std::cos(surface), std::sin(surface)};
  const double heel_to_ball = body_.heel_back_m + body_.ball_forward_m;
  // Where the supporting foot will lie flat: heel and ball.
  const Vec2 heel = lead.pivot_kind == Pivot::kHeel ? lead.pivot : lead.pivot - along * heel_to_ball;
  const Vec2 ball = heel + along * heel_to_ball;
  s.target = plan_footstep(*terrain_, body_, heel.x, step_length_);

  const bool ascending_stairs = s.target.landing == LandingPoint::kBall && s.target.point.y > ball.y + 0.02;
  s.trunk_target = degrees_to_radians(style_.trunk_pitch_deg) +
                   style_.trunk_pitch_per_grade * std::max(0.0, s.target.surface_angle_rad) +
                   (ascending_stairs ? degrees_to_radians(style_.stair_ascent_trunk_deg) : 0.0);
  ContactPoseRequest request;
  request.lead = s.target;
  request.lead.point.y -= kLandingAimM;
  // Down onto a tread shorter than heel to ball, the toes point further down so the heel meets no riser.
  request.lead_pitch_max = resting_pitch(s.target.point, s.target.surface_angle_rad) - kHeelClearRad;
  request.trail_ball = ball;
  request.climbing = terrain_->features()[s.target.feature].type == world::FeatureType::kTread ||
                     s.target.surface_angle_rad > degrees_to_radians(2.0);
  // A long foot on a short tread stays on its ball, heel up (resting_pitch): its key poses start from there.
  const double rest = lead.pivot_kind == Pivot::kBall ? resting_pitch(ball, surface) : surface;
  request.trail_surface_angle = rest;
  request.trunk_pitch = s.trunk_target;
  // A style that lands on a flexed knee plans the contact with at least that knee (the foot can reach).
  request.lead_knee = degrees_to_radians(std::max(style_.lead_knee_contact_deg, style_.heel_strike_knee_deg));
  // Up stairs the trailing leg, a riser lower, sets how high the pelvis can be at contact; planned that
  // high, it is out of reach as soon as the pelvis rises on and the foot hops off the tread. A pelvis low
  // over a flexed leading knee leaves the trailing foot its double support.
  if (ascending_stairs) {
    request.lead_knee = std::max(request.lead_knee, degrees_to_radians(style_.stair_ascent_contact_knee_deg));
  }
  request.trail_knee = degrees_to_radians(style_.trail_knee_contact_deg);
  request.max_heel_rise = degrees_to_radians(style_.max_heel_rise_deg);
  request.ankle_dorsiflexion_max = limits_.max.ankle - degrees_to_radians(3.0);
  s.plan = solve_contact_pose(body_, style_, request);
  if (s.target.point.y < ball.y - kStepEdgeM && s.plan.trail.ankle > limits_.max.ankle) {
    plan_shorter_step_down(s, request, heel.x, ball);
  }

  // Key poses of this stance: the pelvis moves on at an even pace toward where the landing needs it.
  const double T = step_period_;
  const double now = s.step_time_s;
  const double t_flat = std::max(style_.double_support_share * T, now + (s.steps == 0 ? 0.35 : 0.1) * T);
  const double t_rise = std::max(style_.heel_rise_share * T, t_flat + 0.05 * T);
  const double x0 = s.hip.x, x3 = s.plan.hip.x;
  const double share1 = (t_flat - now) / (T - now), share2 = (t_rise - now) / (T - now);
  s.pace = make_move(ControllerId::kAnkleStance, x0, x3, now, T, kNaN);
  s.pace_x = x0;
  s.pace_speed = (x3 - x0) / std::max(T - now, 2.0 * dt_);
  const Vec2 ankle_flat = body::ankle_from_ball(body_, ball, rest);
  const double knee_now = lead.angles.knee;
  // Going up, the stance knee straightens early so the pelvis rises before the swing foot must pass the
  // next nosing, but hardly before the trailing foot leaves: rising in double support, the pelvis would
  // pull that foot off its tread. Elsewhere the knee follows the key poses of level walking.
  const bool rising = s.plan.hip.y > s.hip.y + 0.05;
  const double knee_share1 = rising ? 0.1 : share1, knee_share2 = rising ? 0.9 : share2;
  const double knee1 = std::max(degrees_to_radians(style_.knee_loading_deg), knee_now + (s.plan.trail.knee - knee_now) * knee_share1);
  const double knee2 = std::max(degrees_to_radians(style_.knee_midstance_deg), knee_now + (s.plan.trail.knee - knee_now) * knee_share2);
  s.stance_keys = {ankle_for_hip_x(ankle_flat, rest, knee1, x0 + (x3 - x0) * share1, s.trunk_target), knee1,
                   ankle_for_hip_x(ankle_flat, rest, knee2, x0 + (x3 - x0) * share2, s.trunk_target), knee2};
  begin_stance_stage(s, 0, now);

  auto& trail = s.legs[1 - s.lead];
  const double double_support = ascending_stairs ? style_.stair_ascent_double_support_share : style_.double_support_share;
  s.toe_off_time_s = std::max(double_support * T, now);
  if (trail.phase == LegPhase::kPreSwing) {
    const double trail_surface = terrain_->surface_angle_at(trail.pivot.x);
    s.trail_rise = make_move(ControllerId::kHeelRise, trail.sole_pitch,
                             trail_surface - degrees_to_radians(style_.toe_off_heel_rise_deg), now, s.toe_off_time_s, kNaN);
    // Pre-swing knee flexion, when the style asks for it: from the knee at this contact to toe off.
    const bool flexes = style_.toe_off_knee_deg > 0.0;
    s.trail_knee_aim = flexes ? trail.angles.knee : 0.0;
    s.trail_knee = make_move(ControllerId::kKneeStance, s.trail_knee_aim,
                             flexes ? std::max(trail.angles.knee, degrees_to_radians(style_.toe_off_knee_deg)) : 0.0,
                             now, s.toe_off_time_s, kNaN);
  }
}

void Gait::toe_off(CharacterState& s) const noexcept {
  auto& trail = s.legs[1 - s.lead];
  trail.phase = LegPhase::kSwing;
  s.toe_off_time_s = s.step_time_s;
  begin_swing(s);
}

void Gait::land(CharacterState& s) const noexcept {
  const int swing_side = 1 - s.lead;
  auto& leg = s.legs[static_cast<std::size_t>(swing_side)];
  const auto p = body::leg_points(body_, s.hip, s.trunk_pitch, leg.angles);
  leg.sole_pitch = body::sole_pitch(s.trunk_pitch, leg.angles);
  const bool heel_first = p.heel.y - terrain_->height_at(p.heel.x) <=
                          std::min(p.ball.y - terrain_->height_at(p.ball.x), p.toe.y - terrain_->height_at(p.toe.x));
  if (heel_first) {
    leg.pivot_kind = Pivot::kHeel;
    leg.pivot = {p.heel.x, terrain_->height_at(p.heel.x)};
  } else {
    // Forefoot first: the toes settle flat on the tread and the ball takes the weight.
    const double surface = terrain_->surface_angle_at(p.ball.x);
    leg.pivot_kind = Pivot::kBall;
    leg.pivot = {p.ball.x, terrain_->height_at(p.ball.x)};
    leg.sole_pitch = std::min(leg.sole_pitch, surface);
    leg.angles.ball = surface - leg.sole_pitch;
  }
  leg.phase = LegPhase::kStance;

  auto& old = s.legs[s.lead];
  const double old_surface = terrain_->surface_angle_at(old.pivot.x);
  const bool ball_down = old.pivot_kind == Pivot::kBall || old.sole_pitch <= old_surface;
  old.phase = ball_down ? LegPhase::kPreSwing : LegPhase::kSwing;
  s.lead = static_cast<std::uint8_t>(swing_side);
  s.step_time_s = 0.0;
  s.knee_bump = 0.0;
  s.steps += 1;
  s.landed = 1;
  const double hip_y = s.hip.y;
  place_pelvis(s);
  plan_step(s);
  // The pelvis passes from the old stance leg to the new one: its height and vertical velocity carry on
  // through the loading response (the new leg's moves would make it bounce, ~0.4 m/s up in one step, and a
  // forefoot settling flat on a tread would drop it at once).
  begin_jolt(s, 0.0, s.stance[kStanceKnee].key_time, false);
  s.jolt_c0 = hip_y - s.hip.y;
  if (s.jolt_c0 != 0.0 && !raise_hip_by_knee(s, stance_ankle(s.legs[s.lead]), s.jolt_c0)) s.jolt_c0 = 0.0;
  if (old.phase == LegPhase::kSwing) {
    toe_off(s);
  } else {
    solve_trail(s);
  }
}

// From standing every joint is at rest: in the walk's first kInitiationEaseS its moves ease in, their speed
// rising from 0 with the time walked (over the first step of 1/480 s the fastest joint, the knee of the leg
// about to swing, turned at 1830-3160 deg/s, its heel rising at 0.6 m/s). Their key poses then come up to
// kInitiationEaseS / 2 late; the first toe off and landing keep their times.
constexpr double kInitiationEaseS = 0.08;

double Gait::moves_dt(const CharacterState& s, double dt) const noexcept {
  if (s.steps != 0 || !(s.time_s < kInitiationEaseS)) return dt;
  return dt * std::max(s.time_s, 0.0) / kInitiationEaseS;
}

void Gait::integrate(CharacterState& s, ControllerSet::Workspace& ws, double dt, SwingFoot* swung,
                     StepPoints* points) const noexcept {
  s.time_s += dt;
  s.step_time_s += dt;
  const double lean = s.trunk_target - s.trunk_pitch;
  s.trunk_pitch += std::clamp(lean, -kTrunkRate * dt, kTrunkRate * dt);
  const double hip_y_before = s.hip.y;
  s.legs[s.lead].angles.knee -= s.knee_bump;  // the knee's move goes on from its controller's value
  s.knee_bump = 0.0;
  const Vec2 ankle = advance_stance(s, ws, dt);
  place_pelvis(s, ankle);
  absorb_jolt(s, ankle, hip_y_before, dt);
  auto& trail = s.legs[1 - s.lead];
  if (trail.phase == LegPhase::kPreSwing) {
    const double move_dt = moves_dt(s, dt);
    trail.sole_pitch = advance_move(s.trail_rise, trail.sole_pitch, ws, move_dt);
    s.trail_knee_aim = advance_move(s.trail_knee, s.trail_knee_aim, ws, move_dt);
    // Where the pelvis, not the aim, has flexed the knee further (it sinks onto a slope down), the aim
    // holds that flexion: the heel then rises to keep it, and the knee folds on into the swing instead of
    // unfolding back to the aim while the foot is still down.
    if (s.trail_knee_aim > 0.0) {
      s.trail_knee_aim = std::max(s.trail_knee_aim, trail_aim_holding(trail.angles.knee));
    }
    solve_trail(s);  // toe off, when due, is the caller's (advance_double_support): it may split the step
    if (points != nullptr) points->swing_placed = false;
  } else {
    // The swing is the last thing the step changes of the swing leg, the hip and the trunk.
    const SwingFoot foot = advance_swing(s, ws, dt);
    if (swung != nullptr) *swung = foot;
    if (points != nullptr) *points = {foot.points, true};
  }
}

// How far the trailing leg is past what lets its ball stay down, by the two limits solve_trail toes off
// at: the leg's reach with the heel at its highest and the knee as pre-swing wants it (squared, as a share
// of the straight leg's), and the ankle's dorsiflexion limit there (radians). Negative while the foot can
// stay down; 0 at the limit.
double Gait::trail_overreach(const CharacterState& s) const noexcept {
  const auto& leg = s.legs[1 - s.lead];
  const double surface = terrain_->surface_angle_at(leg.pivot.x);
  const double lowest = surface - degrees_to_radians(style_.max_heel_rise_deg);
  const Vec2 ankle = body::ankle_from_ball(body_, leg.pivot, lowest);
  const Vec2 d = ankle - s.hip;
  const double straight_sq = (body_.thigh_m + body_.shank_m) * (body_.thigh_m + body_.shank_m);
  const double reach = (dot(d, d) - trail_reach_sq(s)) / straight_sq;
  const double cramp =
      body::solve_leg_ik(body_, s.hip, s.trunk_pitch, ankle, lowest, std::max(0.0, surface - lowest)).angles.ankle -
      limits_.max.ankle;
  return std::max(reach, cramp);
}

// A step of double support, toe off included, resolved inside the step as a landing is: the step is redone
// for the share of dt that reaches the toe off, the foot leaves, and the rest of the step swings, so the
// clock stays on the grid of whole steps. Caught only at the step's end, toe off would come up to a step
// late (17 ms at 1/60 s: the knee curve then lags Winter's) and, when the leg's reach forces it
// (solve_trail lowers toe_off_time_s), with the leg stretched past its reach. The planned toe off falls
// at its time; the forced one where the overreach, interpolated over the step, crosses zero.
void Gait::advance_double_support(CharacterState& s, ControllerSet::Workspace& ws, double dt,
                                  StepPoints* points) const noexcept {
  const double planned = s.toe_off_time_s;
  const CharacterState before = s;
  integrate(s, ws, dt, nullptr, points);
  if (!(s.step_time_s >= s.toe_off_time_s)) return;
  double share = 1.0;
  if (s.toe_off_time_s >= planned) {
    share = (planned - before.step_time_s) / dt;
  } else {
    const double e0 = trail_overreach(before), e1 = trail_overreach(s);
    // Already past the limit when the step began (a landing that leaves the trailing leg out of reach),
    // or no crossing to interpolate: toe off where the step ends.
    if (e0 < 0.0 && e1 > e0) share = -e0 / (e1 - e0);
  }
  if (!(share > 0.0 && share < 1.0)) {
    toe_off(s);
    return;
  }
  s = before;
  integrate(s, ws, dt * share, nullptr, points);
  toe_off(s);
  integrate(s, ws, dt * (1.0 - share), nullptr, points);
}

// A step, or the rest of one after an event, of whichever phase the trailing leg is in.
void Gait::advance(CharacterState& s, ControllerSet::Workspace& ws, double dt, StepPoints* points) const noexcept {
  if (s.legs[1 - s.lead].phase == LegPhase::kPreSwing) {
    advance_double_support(s, ws, dt, points);
  } else {
    integrate(s, ws, dt, nullptr, points);
  }
}

// A touch counts as the landing only near the footstep; elsewhere (a toe against a nosing) the clearance
// reflex lifts the foot on.
bool Gait::near_footstep(const CharacterState& s, const SwingFoot& foot) const noexcept {
  const body::LegPoints& p = foot.points;
  const double landing_x = s.target.landing == LandingPoint::kHeel ? p.heel.x : p.ball.x;
  if (s.step_time_s >= step_period_) return true;
  // Touching ground at another level (the edge above a stair, a nosing) is not the landing.
  int point = 0;
  landing_depth(foot, &point);
  const Vec2 touch = point == 0 ? p.heel : point == 1 ? p.ball : p.toe;
  const bool on_level = std::abs(terrain_->height_at(touch.x) - footstep_ground(s, touch.x)) < kStepEdgeM;
  const double early = s.target.landing == LandingPoint::kBall ? 0.15 : 0.5;  // of a foot length
  if (landing_x >= s.target.point.x - early * body_.foot_length_m()) return on_level;
  if (s.target.landing == LandingPoint::kHeel || !(s.target.point.y < s.legs[s.lead].pivot.y - kStepEdgeM)) return false;
  // Forefoot first down onto a tread, shorter of the footstep: the toes meet the tread wherever the ball
  // is over it, clear of the riser behind (the heel then stays up, Gait::resting_pitch).
  auto over_level = [&](double x) { return std::abs(terrain_->height_at(x) - footstep_ground(s, x)) < kStepEdgeM; };
  return on_level && over_level(p.ball.x) && over_level(p.ball.x - 0.1 * body_.foot_length_m());
}

void Gait::step(CharacterState& s, ControllerSet::Workspace& ws) const noexcept { step(s, ws, nullptr); }

void Gait::step(CharacterState& s, ControllerSet::Workspace& ws, StepPoints& points) const noexcept {
  step(s, ws, &points);
}

// Every path through the step ends with an integrate, which says whether it left the swing foot placed,
// or with a landing, after which it is not.
void Gait::step(CharacterState& s, ControllerSet::Workspace& ws, StepPoints* points) const noexcept {
  s.landed = 0;
  const auto& swing = s.legs[1 - s.lead];
  const bool may_land = swing.phase == LegPhase::kSwing &&
                        s.step_time_s >= s.toe_off_time_s + 0.5 * (step_period_ - s.toe_off_time_s);
  if (!may_land) {
    advance(s, ws, dt_, points);
    return;
  }
  const CharacterState before = s;
  // The swing leg swings through this step (it swung before it): `foot` is where the step placed it.
  SwingFoot foot;
  integrate(s, ws, dt_, &foot, points);
  const double depth = landing_depth(foot, nullptr);
  if (depth > 0.0 && near_footstep(s, foot)) {
    // Resolve the contact inside the step: redo it for the share of dt that brings the foot to the surface.
    const double height_before = -landing_depth(swing_foot(before), nullptr);
    const double share = height_before > 0.0 ? std::clamp(height_before / (height_before + depth), 0.0, 1.0) : 0.0;
    s = before;
    integrate(s, ws, dt_ * share);
    land(s);
    if (points != nullptr) points->swing_placed = false;
    // The rest of the step, in the new step's double support: the clock stays on the grid of whole steps
    // (dropped, every landing would put the walk up to a step behind its frames).
    if (share < 1.0) advance(s, ws, dt_ * (1.0 - share), points);
  } else if (s.step_time_s >= step_period_ && depth > -kLandingSnap) {
    land(s);
    if (points != nullptr) points->swing_placed = false;
  } else if (s.step_time_s > 1.5 * step_period_) {
    s.stalled = 1;  // the foot never reached the ground: put it down where it is
    land(s);
    if (points != nullptr) points->swing_placed = false;
  }
}

CharacterState Gait::start(const StartPose& pose) const {
  CharacterState s;
  s.trunk_pitch = s.trunk_target = degrees_to_radians(style_.trunk_pitch_deg);
  // Standing: thighs along the vertical, feet flat.
  for (auto& leg : s.legs) leg.angles.hip = s.trunk_pitch;
  if (pose.random) {
    SplitMix random{pose.seed};
    for (auto& leg : s.legs) {
      leg.angles = {random.between(limits_.min.hip, limits_.max.hip), random.between(limits_.min.knee, limits_.max.knee),
                    random.between(limits_.min.ankle, limits_.max.ankle), random.between(limits_.min.ball, limits_.max.ball)};
      // A foot can only stand on its heel or ball: keep the sole between toes well up and toes well down
      // (turning the ankle, within its limits), and the toes never below the ball.
      const double pitch = body::sole_pitch(s.trunk_pitch, leg.angles);
      const double standable = std::clamp(pitch, degrees_to_radians(-50.0), degrees_to_radians(35.0));
      leg.angles.ankle = std::clamp(leg.angles.ankle + standable - pitch, limits_.min.ankle, limits_.max.ankle);
      const double rest = standable - body::sole_pitch(s.trunk_pitch, leg.angles);  // what the ankle could not turn
      leg.angles.knee = std::clamp(leg.angles.knee - rest, limits_.min.knee, limits_.max.knee);
      // Nor bent down below the sole: the stance rolls the supporting foot flat, and toes bent down would
      // dig into the ground as it does.
      leg.angles.ball = std::clamp(std::max({leg.angles.ball, -body::sole_pitch(s.trunk_pitch, leg.angles), 0.0}),
                                   limits_.min.ball, limits_.max.ball);
    }
  }
  std::array<body::LegPoints, 2> p{};
  auto hang_legs = [&] {
    for (std::size_t side = 0; side < 2; ++side) p[side] = body::leg_points(body_, {0.0, 0.0}, s.trunk_pitch, s.legs[side].angles);
  };
  hang_legs();
  double hip_x = standing_hip_x(*terrain_, body_, pose.x_m, p);
  const double slope = terrain_->feature_at(hip_x + p[0].heel.x).angle_rad;
  if (!pose.random && slope != 0.0) {
    // Standing on a slope: the shanks stay vertical and the ankles lay the feet along the surface (which
    // moves the toes a little: place them again).
    for (auto& leg : s.legs) leg.angles.ankle = std::clamp(leg.angles.ankle + slope, limits_.min.ankle, limits_.max.ankle);
    hang_legs();
    hip_x = standing_hip_x(*terrain_, body_, pose.x_m, p);
  }
  // The supporting foot is the one that reaches the ground first as the body comes down; none below it.
  const std::array<double, 2> depth{foot_depth(*terrain_, hip_x, p[0]), foot_depth(*terrain_, hip_x, p[1])};
  s.lead = depth[1] > depth[0] + 1e-9 ? 1 : 0;
  const auto& stance_points = p[s.lead];
  s.hip = {hip_x, depth[s.lead]};
  auto ground = [&](double x) { return Vec2{x, terrain_->height_at(x)}; };
  auto depth_of = [&](Vec2 q) { return terrain_->height_at(hip_x + q.x) - q.y; };
  auto& lead = s.legs[s.lead];
  lead.phase = LegPhase::kStance;
  lead.sole_pitch = body::sole_pitch(s.trunk_pitch, lead.angles);
  const bool heel_down = depth_of(stance_points.heel) > depth_of(stance_points.ball) + 1e-9;
  const Vec2 pivot = heel_down ? stance_points.heel : stance_points.ball;
  lead.pivot_kind = heel_down ? Pivot::kHeel : Pivot::kBall;
  lead.pivot = ground(s.hip.x + pivot.x);
  // The toes touch first (ground rising ahead of a random foot): the ball bears the weight where it is,
  // a little above the ground, rather than sink the toes.
  if (depth_of(pivot) < depth[s.lead] - 1e-9) lead.pivot.y = s.hip.y + pivot.y;
  auto& trail = s.legs[1 - s.lead];
  const auto& trail_points = p[1 - s.lead];
  // Both feet down: the trailing ball as high above its ground as the supporting ball, and as deep.
  auto ball_height = [&](const body::LegPoints& q) { return terrain_->height_at(s.hip.x + q.ball.x) - q.ball.y; };
  const bool trail_grounded = std::abs(ball_height(trail_points) - ball_height(stance_points)) < 1e-9 &&
                              std::abs(depth[1 - s.lead] - depth[s.lead]) < 1e-9;
  trail.sole_pitch = body::sole_pitch(s.trunk_pitch, trail.angles);
  if (trail_grounded) {
    trail.phase = LegPhase::kPreSwing;
    trail.pivot_kind = Pivot::kBall;
    trail.pivot = ground(s.hip.x + trail_points.ball.x);
  } else {
    trail.phase = LegPhase::kSwing;
    s.step_time_s = style_.double_support_share * step_period_;
  }
  place_pelvis(s);
  plan_step(s);
  if (trail.phase == LegPhase::kSwing) {
    toe_off(s);
  } else {
    solve_trail(s);
  }
  return s;
}

motion::Frame Gait::frame(const CharacterState& s) const noexcept { return frame(s, StepPoints{}); }

std::array<body::LegPoints, 2> Gait::leg_points(const CharacterState& s, const StepPoints& points) const noexcept {
  std::array<body::LegPoints, 2> legs;
  for (std::size_t side = 0; side < 2; ++side) {
    const bool placed = points.swing_placed && side == 1u - s.lead;
    legs[side] = placed ? points.swing : body::leg_points(body_, s.hip, s.trunk_pitch, s.legs[side].angles);
  }
  return legs;
}

motion::Frame Gait::frame(const CharacterState& s, const StepPoints& points) const noexcept {
  motion::Frame f;
  f.time_s = s.time_s;
  f.root = s.hip;
  f.trunk_pitch_deg = radians_to_degrees(s.trunk_pitch);
  const auto legs = leg_points(s, points);
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& leg = s.legs[side];
    const auto& p = legs[side];
    auto& out = f.legs[side];
    out.hip_deg = radians_to_degrees(leg.angles.hip);
    out.knee_deg = radians_to_degrees(leg.angles.knee);
    out.ankle_deg = radians_to_degrees(leg.angles.ankle);
    out.ball_deg = radians_to_degrees(leg.angles.ball);
    out.hip = p.hip;
    out.knee = p.knee;
    out.ankle = p.ankle;
    out.heel = p.heel;
    out.ball = p.ball;
    out.toe = p.toe;
    out.contact = leg.phase != LegPhase::kSwing;
    out.ground_angle_rad = out.contact ? terrain_->surface_angle_at(leg.pivot.x) : s.target.surface_angle_rad;
  }
  return f;
}

}  // namespace fuzzygait::gait
