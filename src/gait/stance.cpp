// The supporting leg, rooted at the ground: the foot rolls heel -> flat -> ball about pivots fixed in the
// world, the ankle and knee move between the key poses of stance, and the pelvis is placed on top.
// The trailing leg in double support is solved from the pelvis to its planted ball.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/math/atan2.hpp"

namespace fuzzygait::gait {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double surface_under(const world::Terrain& terrain, Vec2 pivot) { return terrain.surface_angle_at(pivot.x); }

// A heel lowered about the ball stays this far ahead of a riser behind: a judge reading the rounded files
// puts a point at the riser's x on its upper side.
constexpr double kHeelRiserMarginM = 0.003;

// The fastest a stance heel rises to keep the pelvis's pace (heel_up_for_pace): about the heel's rise at push
// off in a brisk walk (Winter: the foot pitches ~25 deg in ~0.1 s).
constexpr double kHeelRiseRadPerS = 4.0;

}  // namespace

// The flattest sole pitch a foot standing on its ball can take: the surface's, unless the tread is too
// short behind the ball for the heel (stairs down, a long foot on a short run): then the foot stays on its
// ball with the heel held up just ahead of the riser behind, as walkers keep it through stance.
double Gait::resting_pitch(Vec2 ball, double surface) const noexcept {
  return resting_pitch_on(terrain_->feature_index_at(ball.x), ball, surface);
}

// resting_pitch with the piece under the ball already found (the stance and trailing legs look up the
// ground under their pivot once per step).
double Gait::resting_pitch_on(std::size_t i, Vec2 ball, double surface) const noexcept {
  const auto features = terrain_->features();
  if (i == 0 || features[i - 1].y_end <= features[i].y_begin + 1e-9) return surface;
  const double heel_to_ball = body_.heel_back_m + body_.ball_forward_m;
  const double room = ball.x - features[i].x_begin - kHeelRiserMarginM;
  if (room >= heel_to_ball * std::cos(surface)) return surface;
  return surface - std::acos(std::clamp(room / heel_to_ball, 0.0, 1.0));
}

namespace {

// Where a bisection will end up (ankle_for_hip_x's shank angle, heel_up_for_pace's sole pitch), and how far
// from there its comparison is certain.
struct KnownRoot {
  double t = std::numeric_limits<double>::quiet_NaN();  // NaN: not known, every comparison is made
  double margin = 0.0;
};

// The shank angle in [lo, hi] that puts the hip at hip_x, in closed form: with A = shank + thigh cos k and
// B = thigh sin k, hip x = ankle x - (A sin t + B cos t), so t = asin((ankle x - hip x) / R) - atan2(B, A).
// For a knee in [0, 143 deg] both segments lean less than 75 deg from the vertical over [lo, hi], so hip x
// falls there at least 0.26 (thigh + shank) per radian: a shank angle farther than the margin from the
// root is on its side whatever the rounding. Rounding (of hip x at the midpoint, a few ulps of |x| + 1 m,
// and of this root) moves the crossing by less than 1e-12 (1 + |x|) radians for legs of 1 cm or more;
// the margin takes 1e-9 (1 + |x|). Else (no root there, an unusual knee) NaN: the bisection compares as it
// always did.
KnownRoot shank_root(const body::SegmentLengths& body, double ankle_x, double knee, double hip_x, double lo,
                     double hi) {
  KnownRoot root;
  if (!(knee >= 0.0 && knee <= 2.5 && body.thigh_m > 0.0 && body.shank_m > 0.0)) return root;
  const SinCos k = sincos(knee);
  const double a = body.shank_m + body.thigh_m * k.cos, b = body.thigh_m * k.sin;
  const double sine = (ankle_x - hip_x) / std::sqrt(a * a + b * b);
  if (!(std::abs(sine) < 1.0)) return root;
  const double t = std::asin(sine) - fuzzygait::atan2(b, a);
  if (!(t >= lo && t <= hi)) return root;
  root.t = t;
  root.margin = 1e-9 * (1.0 + std::abs(ankle_x) + std::abs(hip_x));
  return root;
}

// Where heel_up_for_pace's bisection will end up (the sole pitch that puts the hip at hip_x), and how far
// from there its comparison is certain. With the ankle at `ankle_max` and the knee held at `knee`, foot and
// leg turn about the ball as one body: the hip, at v from the ball at pitch 0 (place_pelvis's geometry), is
// at R(pitch) v, so hip x = ball x + |v| cos(pitch + theta) (theta the angle of v), which falls as the pitch
// grows while the hip is above the ball; the root is acos((hip_x - ball x) / |v|) - theta, and the hip is
// |v| sqrt(1 - cos^2) over the ball there. Hip x changes by that height per radian: with the hip at least
// 0.2 m up, rounding (a few ulps of |x| + 1 m in hip x, 1e-15 in the root) moves the crossing by far less
// than the margin, 1e-9 (1 + |x|) rad. Else NaN.
KnownRoot pitch_root(const body::SegmentLengths& body, Vec2 ball, double ankle_max, double knee, double hip_x,
                     double lo, double hi) {
  KnownRoot root;
  const double t_shank = -ankle_max, t_thigh = knee - ankle_max;  // at pitch 0
  const Vec2 v = body::ankle_from_ball(body, {0.0, 0.0}, 0.0) - body::direction_at(t_shank) * body.shank_m -
                 body::direction_at(t_thigh) * body.thigh_m;
  const double reach = v.length();
  const double along = (hip_x - ball.x) / reach;
  if (!(reach > 0.0 && std::abs(along) < 1.0)) return root;
  const double pitch = std::acos(along) - fuzzygait::atan2(v.y, v.x);
  if (!(pitch >= lo && pitch <= hi) || !(reach * std::sqrt(1.0 - along * along) > 0.2)) return root;
  root.t = pitch;
  root.margin = 1e-9 * (1.0 + std::abs(ball.x) + std::abs(hip_x));
  return root;
}

// The hip's x over a stance ankle at `ankle_x` with the shank at t_shank from the vertical and the knee flexed
// by `knee` (place_pelvis's geometry, along x).
double hip_x_over_ankle(const body::SegmentLengths& body, double ankle_x, double t_shank, double knee) {
  // Both sines at once: the bisections of heel_up_for_pace and ankle_for_hip_x call this 30 times a step.
  const auto [shank, thigh] = body::sincos_pair(t_shank, t_shank + knee);
  return ankle_x - body.shank_m * shank.sin - body.thigh_m * thigh.sin;
}

}  // namespace

// The stance ankle angle (foot flat at `surface`, ankle joint at `ankle`) that puts the hip at hip_x with
// the knee flexed by `knee`: the shank angle solved by bisection (hip x falls as the shank tilts back).
// Its steps compare hip x at the midpoint only where that is not already certain (shank_root): the same
// midpoints, the same answer, a third of the sines.
double Gait::ankle_for_hip_x(Vec2 ankle, double surface, double knee, double hip_x, double trunk) const noexcept {
  (void)trunk;
  auto hip_x_at = [&](double t_shank) { return hip_x_over_ankle(body_, ankle.x, t_shank, knee); };
  // t_shank from the vertical, forward positive: the knee ahead of the ankle has a negative angle.
  double lo = degrees_to_radians(-75.0), hi = degrees_to_radians(75.0) - knee;
  const KnownRoot root = shank_root(body_, ankle.x, knee, hip_x, lo, hi);
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    const bool short_of_root = mid < root.t - root.margin, past_root = mid > root.t + root.margin;
    if (short_of_root || (!past_root && hip_x_at(mid) > hip_x)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double t_shank = 0.5 * (lo + hi);
  const double ankle_angle = surface - t_shank;
  return std::clamp(ankle_angle, limits_.min.ankle, limits_.max.ankle);
}

void Gait::begin_stance_stage(CharacterState& s, int stage, double now) const noexcept {
  auto& leg = s.legs[s.lead];
  const double T = step_period_;
  const double surface = surface_under(*terrain_, leg.pivot);
  s.stance_stage = static_cast<std::uint8_t>(stage);
  if (stage == 0) {
    // From an awkward start the foot takes longer to roll flat than after a heel strike.
    const double key = std::max(style_.double_support_share * T, now + (s.steps == 0 ? 0.35 : 0.1) * T);
    const double rest = leg.pivot_kind == Pivot::kBall ? resting_pitch(leg.pivot, surface) : surface;
    s.stance[kSolePitch] = make_move(ControllerId::kFootRoll, leg.sole_pitch, rest, now, key, kNaN);
    s.stance[kStanceAnkle] = make_move(ControllerId::kAnkleStance, leg.angles.ankle, s.stance_keys[0], now, key, kNaN);
    s.stance[kStanceKnee] = make_move(ControllerId::kKneeStance, leg.angles.knee, s.stance_keys[1], now, key, kNaN);
  } else if (stage == 1) {
    const double key = std::max(style_.heel_rise_share * T, now + 0.05 * T);
    s.stance[kSolePitch] = make_move(ControllerId::kFootRoll, leg.sole_pitch, leg.sole_pitch, now, key, kNaN);
    s.stance[kStanceAnkle] = make_move(ControllerId::kAnkleStance, leg.angles.ankle, s.stance_keys[2], now, key, kNaN);
    s.stance[kStanceKnee] = make_move(ControllerId::kKneeStance, leg.angles.knee, s.stance_keys[3], now, key, kNaN);
  } else {
    const double key = std::max(T, now + 0.05 * T);
    s.stance[kSolePitch] = make_move(ControllerId::kHeelRise, leg.sole_pitch, s.plan.trail_sole_pitch, now, key, kNaN);
    s.stance[kStanceAnkle] = make_move(ControllerId::kAnkleStance, leg.angles.ankle, s.plan.trail.ankle, now, key, kNaN);
    s.stance[kStanceKnee] = make_move(ControllerId::kKneeStance, leg.angles.knee, s.plan.trail.knee, now, key, kNaN);
  }
  for (auto& m : s.stance) m.stage = static_cast<std::uint8_t>(stage);
  // The knee and the ankle turn back at their key poses: the hip's vertical velocity carries on.
  if (stage > 0) begin_jolt(s, now, s.stance[kStanceKnee].key_time - now, true);
}

Vec2 Gait::advance_stance(CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept {
  auto& leg = s.legs[s.lead];
  if (s.stance_stage < 2 && s.step_time_s >= s.stance[kStanceKnee].key_time) {
    const bool flat = leg.pivot_kind == Pivot::kBall && leg.sole_pitch == s.stance[kSolePitch].to;
    if (s.stance_stage == 1 || flat || s.step_time_s >= s.stance[kStanceKnee].key_time + 0.1 * step_period_) {
      // The stage begins where the state is, at the start of this step (its moves then take the whole
      // step): begun at the step's end, every stage would start one step late, a lag that grows with dt.
      begin_stance_stage(s, s.stance_stage + 1, s.step_time_s - dt);
    }
  }
  const double pitch_before = leg.sole_pitch;
  const double move_dt = moves_dt(s, dt);
  const double pitch = advance_move(s.stance[kSolePitch], leg.sole_pitch, ws, move_dt);
  leg.angles.ankle = std::clamp(advance_move(s.stance[kStanceAnkle], leg.angles.ankle, ws, move_dt),
                                limits_.min.ankle, limits_.max.ankle);
  leg.angles.knee = std::clamp(advance_move(s.stance[kStanceKnee], leg.angles.knee, ws, move_dt),
                               limits_.min.knee, limits_.max.knee);
  std::size_t under = terrain_->feature_index_at(leg.pivot.x);
  const double surface = terrain_->features()[under].angle_rad;  // surface_under(leg.pivot)
  if (leg.pivot_kind == Pivot::kHeel && pitch <= surface) {
    // Foot flat: the ball takes the weight where the rigid foot puts it, and bears it from now on.
    const Vec2 ankle = body::ankle_from_heel(body_, leg.pivot, surface);
    const Vec2 d{std::cos(surface), std::sin(surface)};
    const Vec2 n{-std::sin(surface), std::cos(surface)};
    const Vec2 sole_origin = ankle - n * body_.ankle_height_m;
    leg.pivot = sole_origin + d * body_.ball_forward_m;
    leg.pivot_kind = Pivot::kBall;
    leg.sole_pitch = surface;
    under = terrain_->feature_index_at(leg.pivot.x);
    // The ankle stops rolling down with the foot: the hip's vertical velocity carries on.
    begin_jolt(s, s.step_time_s - dt, std::max(s.stance[kStanceKnee].key_time - s.step_time_s, 0.1 * step_period_), true);
  } else if (leg.pivot_kind == Pivot::kBall && s.stance_stage < 2 && pitch > surface) {
    leg.sole_pitch = surface;  // rolling down onto the ball from a toes-down landing stops flat
  } else {
    leg.sole_pitch = pitch;
  }
  if (leg.pivot_kind == Pivot::kBall) {
    leg.sole_pitch = std::min(leg.sole_pitch, resting_pitch_on(under, leg.pivot, surface));
  }
  if (leg.pivot_kind == Pivot::kBall && leg.sole_pitch > pitch_before) {
    // The heel comes down about the ball only as far as the ground behind allows (a riser's edge on the
    // way down stairs): the foot then stays on its ball.
    const Vec2 ankle = body::ankle_from_ball(body_, leg.pivot, leg.sole_pitch);
    const SinCos sole = sincos(leg.sole_pitch);
    const Vec2 n{-sole.sin, sole.cos};
    const Vec2 d{sole.cos, sole.sin};
    const Vec2 heel = ankle - n * body_.ankle_height_m - d * body_.heel_back_m;
    if (terrain_->height_at(heel.x) > heel.y + 1e-4) leg.sole_pitch = pitch_before;
  }
  // Toes stay flat on the ground while the heel is up.
  leg.angles.ball = leg.pivot_kind == Pivot::kBall ? std::max(0.0, surface - leg.sole_pitch) : leg.angles.ball;
  s.pace_x = s.step_time_s > s.pace.key_time ? s.pace_x + s.pace_speed * dt
             : s.steps == 0                  ? initiation_pace_x(s, ws, dt)
                                             : advance_move(s.pace, s.pace_x, ws, dt);
  Vec2 ankle = stance_ankle(leg);
  leg.angles.ankle = paced_ankle(s, ankle);
  if (leg.pivot_kind == Pivot::kBall && leg.angles.ankle >= limits_.max.ankle && hip_x_at_pitch(s, leg.sole_pitch) < s.pace_x) {
    // The ankle is at its dorsiflexion limit short of the pace (stairs down: the knee folds to lower the body
    // faster than the shank can tilt over the foot): the heel rises about the ball until the pelvis keeps
    // its pace, instead of the pelvis moving back.
    // At most kHeelRiseRadPerS, so that a pace far out of reach raises the heel smoothly, not in one step.
    leg.sole_pitch = std::max(heel_up_for_pace(s, surface), leg.sole_pitch - kHeelRiseRadPerS * dt);
    leg.angles.ball = std::max(0.0, surface - leg.sole_pitch);
    ankle = stance_ankle(leg);
  }
  return ankle;
}

// Gait initiation: standing, the pelvis is at rest, and over the first step it gathers speed up to the walk's
// pace (a step length a period) at the first landing, on the same way by the same time. Its velocity, as a
// share of the step's mean, is V(u) = a u + b u^2 over the step's share u: V(0) = 0, V(1) = r, integral 1
// (a = 6 - 2r, b = 3r - 6; r kept in [1, 3], where V stays positive). Under the stance ankle's controller
// it would start at the step's mean at once (0.7 m/s in the default walk) and jump to the walk's pace at
// the landing (1.2 m/s).
double Gait::initiation_pace_x(const CharacterState& s, ControllerSet::Workspace& ws,
                               double dt) const noexcept {
  const double way = s.pace.to - s.pace.from;
  if (!(way > 0.0 && s.pace_speed > 0.0)) return advance_move(s.pace, s.pace_x, ws, dt);
  const double duration = way / s.pace_speed;  // plan_step's: from the plan to the landing
  const double u = std::clamp(1.0 - (s.pace.key_time - s.step_time_s) / duration, 0.0, 1.0);
  const double r = std::clamp(step_length_ / step_period_ / s.pace_speed, 1.0, 3.0);
  const double a = 6.0 - 2.0 * r, b = 3.0 * r - 6.0;
  return s.pace.from + way * u * u * (0.5 * a + b * u / 3.0);
}

// The hip's x with the stance foot on its ball at sole pitch `pitch`, the ankle at its dorsiflexion limit and
// the knee where it is.
double Gait::hip_x_at_pitch(const CharacterState& s, double pitch) const noexcept {
  const auto& leg = s.legs[s.lead];
  const Vec2 ankle = body::ankle_from_ball(body_, leg.pivot, pitch);
  const double t_shank = pitch - limits_.max.ankle;
  return hip_x_over_ankle(body_, ankle.x, t_shank, leg.angles.knee);
}

// The sole pitch, between the current one and the style's highest heel rise, that puts the hip at the pace
// (hip_x_at_pitch grows as the heel rises: the shank tilts forward over the ball), by bisection. Its steps
// compare hip x at the midpoint only where that is not already certain (pitch_root): the same midpoints, the
// same answer, a few evaluations instead of 30.
double Gait::heel_up_for_pace(const CharacterState& s, double surface) const noexcept {
  double flat = s.legs[s.lead].sole_pitch;  // the hip behind the pace
  double raised = surface - degrees_to_radians(style_.max_heel_rise_deg);
  if (!(raised < flat) || hip_x_at_pitch(s, raised) <= s.pace_x) return std::min(raised, flat);
  const auto& leg = s.legs[s.lead];
  const KnownRoot root =
      pitch_root(body_, leg.pivot, limits_.max.ankle, leg.angles.knee, s.pace_x, raised, flat);
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (flat + raised);
    const bool past_root = mid > root.t + root.margin, short_of_root = mid < root.t - root.margin;
    if (past_root || (!short_of_root && hip_x_at_pitch(s, mid) < s.pace_x)) {
      flat = mid;
    } else {
      raised = mid;
    }
  }
  return raised;
}

// The stance ankle that keeps the pelvis on its pace (CharacterState::pace, even under the default sets'
// steady ankle controller): the foot's roll and the knee's key poses are timed by their controllers, and
// the ankle takes up the difference, so the pelvis does
// not surge while the foot rolls flat and stall when the next stage starts. With the knee flexed by k,
// hip x = ankle x - (shank + thigh cos k) sin t - thigh sin k cos t for the shank angle t: one sine, solved
// in closed form. Out of reach (or past the ankle's limits) the ankle keeps what its move gave.
double Gait::paced_ankle(const CharacterState& s, Vec2 ankle) const noexcept {
  const auto& leg = s.legs[s.lead];
  const double hip_x = s.pace_x;
  const SinCos knee = sincos(leg.angles.knee);
  const double a = body_.shank_m + body_.thigh_m * knee.cos, b = body_.thigh_m * knee.sin;
  const double sine = (ankle.x - hip_x) / std::sqrt(a * a + b * b);
  if (!(std::abs(sine) <= 1.0)) return leg.angles.ankle;
  // t = asin(sine) - atan2(b, a), from its sine and cosine (the angle sum written out): one atan2.
  const double cosine = std::sqrt(1.0 - sine * sine);
  const double t_shank = fuzzygait::atan2(sine * a - cosine * b, cosine * a + sine * b);
  return std::clamp(leg.sole_pitch - t_shank, limits_.min.ankle, limits_.max.ankle);
}

// The supporting leg's ankle joint, from its pivot and sole pitch (the foot rigid about heel or ball).
Vec2 Gait::stance_ankle(const LegState& leg) const noexcept {
  return leg.pivot_kind == Pivot::kHeel ? body::ankle_from_heel(body_, leg.pivot, leg.sole_pitch)
                                        : body::ankle_from_ball(body_, leg.pivot, leg.sole_pitch);
}

void Gait::place_pelvis(CharacterState& s) const noexcept { place_pelvis(s, stance_ankle(s.legs[s.lead])); }

// `ankle`: the stance ankle's point (stance_ankle), as the step already computed it.
void Gait::place_pelvis(CharacterState& s, Vec2 ankle) const noexcept {
  auto& leg = s.legs[s.lead];
  const double t_shank = leg.sole_pitch - leg.angles.ankle;
  const double t_thigh = t_shank + leg.angles.knee;
  const auto [shank, thigh] = body::sincos_pair(t_shank, t_thigh);  // bit for bit two direction_at
  const Vec2 knee = ankle - body::direction_of(shank) * body_.shank_m;
  s.hip = knee - body::direction_of(thigh) * body_.thigh_m;
  leg.angles.hip = t_thigh + s.trunk_pitch;
}

namespace {
// The trailing leg reaches a hair short of its aim, so that rounding never reads a reachable ankle as out
// of reach (on the squared distance: about 0.07 deg of knee).
constexpr double kTrailReachShare = 0.9998;
}  // namespace

// The squared reach of the trailing leg with the knee flexed as pre-swing wants it (straight when the style
// leaves it be). Squared distances: no square root on the common path.
double Gait::trail_reach_sq(const CharacterState& s) const noexcept {
  const double t = body_.thigh_m, k = body_.shank_m;
  const double reach_sq =
      s.trail_knee_aim > 0.0 ? t * t + k * k + 2.0 * t * k * sincos(s.trail_knee_aim).cos : (t + k) * (t + k);
  return reach_sq * kTrailReachShare;
}

// The pre-swing aim whose reach (trail_reach_sq) is the leg's with this knee: the aim that holds the knee
// where it is. Not the knee itself: the reach falls short of the aim's, so an aim set to the knee would
// flex it a little more at every step.
double Gait::trail_aim_holding(double knee) const noexcept {
  const double t = body_.thigh_m, k = body_.shank_m;
  const double reach_sq = t * t + k * k + 2.0 * t * k * sincos(knee).cos;
  return std::acos(std::clamp((reach_sq / kTrailReachShare - t * t - k * k) / (2.0 * t * k), -1.0, 1.0));
}

void Gait::solve_trail(CharacterState& s) const noexcept {
  auto& leg = s.legs[1 - s.lead];
  const std::size_t under = terrain_->feature_index_at(leg.pivot.x);
  const double surface = terrain_->features()[under].angle_rad;  // surface_under(leg.pivot)
  const double straight = body_.thigh_m + body_.shank_m;
  auto ankle_at = [&](double pitch) { return body::ankle_from_ball(body_, leg.pivot, pitch); };
  const double reach_sq = trail_reach_sq(s);
  auto out_of_reach = [&](Vec2 ankle) {
    const Vec2 d = ankle - s.hip;
    return d.x * d.x + d.y * d.y > reach_sq;
  };
  // The ankle at the pitch being tried goes with it: the reach test and the IK read the same one.
  double pitch = std::min(leg.sole_pitch, resting_pitch_on(under, leg.pivot, surface));
  Vec2 ankle = ankle_at(pitch);
  if (out_of_reach(ankle)) {
    // Out of reach: the heel rises until the leg reaches, or the foot must leave the ground.
    const double lowest = surface - degrees_to_radians(style_.max_heel_rise_deg);
    const Vec2 ankle_lowest = ankle_at(lowest);
    const Vec2 at_lowest = ankle_lowest - s.hip;
    if (dot(at_lowest, at_lowest) > straight * straight * 0.9998) {
      s.toe_off_time_s = std::min(s.toe_off_time_s, s.step_time_s);
    } else if (out_of_reach(ankle_lowest)) {
      // The heel as high as it goes and the leg short of the knee pre-swing wants: the foot leaves now.
      // Held down by its ball until the planned toe off, the leg would be stretched by the pelvis going on
      // and the knee unfold (12 deg in the default level walk) just before it folds for the swing.
      s.toe_off_time_s = std::min(s.toe_off_time_s, s.step_time_s);
      pitch = lowest;
      ankle = ankle_lowest;
    } else {
      // Reachable at lowest, not at pitch: the boundary in closed form (the ankle turns on a circle about
      // the ball); NaN only by rounding at the ends.
      const double reaching = body::ball_pitch_for_reach(body_, leg.pivot, s.hip, reach_sq, lowest, pitch);
      pitch = std::isnan(reaching) ? lowest : reaching;
      ankle = ankle_at(pitch);
    }
  }
  auto solve_with = [&](double p, Vec2 a) {
    return body::solve_leg_ik(body_, s.hip, s.trunk_pitch, a, p, std::max(0.0, surface - p)).angles;
  };
  auto solve = [&](double p) { return solve_with(p, ankle_at(p)); };
  auto angles = solve_with(pitch, ankle);
  if (angles.ankle > limits_.max.ankle) {
    // Cramped (the hip low over a foot on the tread above, going down stairs): the heel rises until the
    // ankle is back within its dorsiflexion limit, or the foot must leave the ground.
    const double lowest = surface - degrees_to_radians(style_.max_heel_rise_deg);
    if (solve(lowest).ankle > limits_.max.ankle) {
      s.toe_off_time_s = std::min(s.toe_off_time_s, s.step_time_s);
    } else {
      double hi = pitch, lo = lowest;  // within the limit at lo, not at hi
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (solve(mid).ankle > limits_.max.ankle) {
          hi = mid;
        } else {
          lo = mid;
        }
      }
      pitch = lo;
      angles = solve(pitch);
    }
  }
  leg.sole_pitch = pitch;
  leg.angles = angles;
}

}  // namespace fuzzygait::gait
