// The pelvis's height carried smoothly through the stance's events. The pelvis is placed from the stance
// leg, so wherever that leg's geometry changes its course at once (the new leg taking over at heel strike,
// vaulting up over its heel while the pelvis was sinking off the old one; a stage of stance beginning; the
// foot coming flat), the hip's vertical velocity would jump in one step (~0.4 m/s at heel strike: a bounce
// every step). Instead the stance knee flexes (or extends) a little more than its move says, so that the
// hip runs an offset o(u) = (c0 + c1 u) (1 - u / W)^2 above where the leg's moves put it: o(0) and o'(0)
// carry the height and the velocity it had on, and by u = W (the stage's key time, or kJoltWindowS) the
// offset and its slope are 0, the leg back on its controllers' pose. The extra knee flexion is solved from
// the stance ankle to the hip (its x kept on the pace) and undone before the next step's knee move.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {
namespace {

// How long a jolt takes to fade: short enough that the knee strays little from its controller (a few
// degrees), long enough to spread the turn of the vertical velocity (~0.4 m/s at heel strike) over 50 ms.
constexpr double kJoltWindowS = 0.05;

double offset_at(const CharacterState& s, double t) {
  const double u = t - s.jolt_from;
  if (!(u < s.jolt_window)) return 0.0;
  if (!(u > 0.0) || std::isnan(s.jolt_c1)) return s.jolt_c0;
  const double fade = 1.0 - u / s.jolt_window;
  return (s.jolt_c0 + s.jolt_c1 * u) * fade * fade;
}

}  // namespace

// A new offset from `now`, taking over the one running: on the same stance leg its value carries on (`carry`);
// a new stance leg starts from the hip where it is (its leg was placed under it). The slope is measured on
// the next step, with the jump that step makes. Windows under a millisecond are not worth a knee's move.
void Gait::begin_jolt(CharacterState& s, double now, double window, bool carry) const noexcept {
  const double w = std::min(window, kJoltWindowS);
  s.jolt_c0 = carry ? offset_at(s, now) : 0.0;
  s.jolt_c1 = std::numeric_limits<double>::quiet_NaN();
  s.jolt_from = now;
  s.jolt_window = w > 1e-3 ? w : 0.0;
}

void Gait::absorb_jolt(CharacterState& s, Vec2 ankle, double hip_y_before, double dt) const noexcept {
  if (!(dt > 0.0)) return;
  const double t = s.step_time_s;
  if (std::isnan(s.jolt_c1)) {
    // The height's own slope this step, without the offset it had, against the velocity the hip had.
    const double own = (s.hip.y - (hip_y_before - s.jolt_c0)) / dt;
    s.jolt_c1 = s.jolt_window > 0.0 ? (s.hip_vy - own) + 2.0 * s.jolt_c0 / s.jolt_window : 0.0;
  }
  const double offset = offset_at(s, t);
  if (offset != 0.0 && !raise_hip_by_knee(s, ankle, offset)) {
    // The leg cannot take the whole offset (out of reach, at a limit): it takes the most it can, found by
    // bisection, so that the hip comes off the offset along the limit as it nears (dropped at once, the
    // offset made the hip jump, 0.6 mm within 1/480 s with the ankle at its limit going down stairs). A leg
    // that can take none of it ends it: left to come and go from one step to the next, it would make the hip
    // jump.
    double fits = 0.0, fails = 1.0;
    body::LegAngles best;  // written on each fit only: the leg at share `fits`
    for (int i = 0; i < 10; ++i) {
      const double mid = 0.5 * (fits + fails);
      (hip_raise_fits(s, ankle, mid * offset, &best) ? fits : fails) = mid;
    }
    if (fits > 0.0) {
      take_hip_raise(s, ankle, best);
    } else {
      s.jolt_window = 0.0;
    }
  }
  s.hip_vy = (s.hip.y - hip_y_before) / dt;
}

// The stance knee and ankle that put the hip `offset` higher at the same x, from the stance ankle: the leg's
// IK (the knee forward). Out of reach, or past the knee's or the ankle's limits, the leg stays as it is (false).
bool Gait::raise_hip_by_knee(CharacterState& s, Vec2 ankle, double offset) const noexcept {
  body::LegAngles solved;
  if (!hip_raise_fits(s, ankle, offset, &solved)) return false;
  take_hip_raise(s, ankle, solved);
  return true;
}

// The stance leg takes the knee and ankle hip_raise_fits solved; the pelvis goes where they put it.
void Gait::take_hip_raise(CharacterState& s, Vec2 ankle, const body::LegAngles& solved) const noexcept {
  auto& leg = s.legs[s.lead];
  s.knee_bump = solved.knee - leg.angles.knee;
  leg.angles.knee = solved.knee;
  leg.angles.ankle = solved.ankle;
  place_pelvis(s, ankle);
}

// Whether the stance leg reaches a hip `offset` higher within its knee's and ankle's limits (its angles then
// in `solved`, when given).
bool Gait::hip_raise_fits(const CharacterState& s, Vec2 ankle, double offset,
                          body::LegAngles* solved) const noexcept {
  const Vec2 hip{s.hip.x, s.hip.y + offset};
  const auto ik = body::solve_leg_ik(body_, hip, s.trunk_pitch, ankle, s.legs[s.lead].sole_pitch);
  const double knee = ik.angles.knee, ankle_angle = ik.angles.ankle;
  if (!ik.reachable || knee < limits_.min.knee || knee > limits_.max.knee || ankle_angle < limits_.min.ankle ||
      ankle_angle > limits_.max.ankle)
    return false;
  if (solved) *solved = ik.angles;
  return true;
}

}  // namespace fuzzygait::gait
