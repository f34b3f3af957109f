#pragma once
// Forward and inverse kinematics of one sagittal leg. Conventions (binding, agreed with gait and motion):
// a direction "at angle t" is measured from the downward vertical, forward positive: dir(t) = (sin t, -cos
// t).
//   t_thigh = hip_flexion - trunk_pitch               knee  = hip  + thigh_m * dir(t_thigh)
//   t_shank = t_thigh - knee_flexion                  ankle = knee + shank_m * dir(t_shank)
//   sole pitch phi = t_shank + ankle_dorsiflexion (toes up +); sole forward d = (cos phi, sin phi),
//   sole up normal n = (-sin phi, cos phi); sole_origin = ankle - ankle_height_m * n;
//   heel = sole_origin - heel_back_m * d; ball = sole_origin + ball_forward_m * d;
//   toe = ball + toe_m * (cos(phi + ball_extension), sin(phi + ball_extension)).
// Standing straight with the foot flat (all angles 0), the hip is leg_length_m() above the sole.
// Everything here is radians, allocation-free and exception-free: it runs twice per character per frame.
#include <cmath>

#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/math/atan2.hpp"
#include "fuzzygait/math/sincos.hpp"
#include "fuzzygait/math/sincos_pair.hpp"
#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::body {

// Joint angles of one leg, radians, clinical signs: hip flexion +, knee flexion + (0 straight), ankle
// dorsiflexion + (0 = sole perpendicular to the shank), ball extension + (toes bent up).
struct LegAngles {
  double hip = 0.0;
  double knee = 0.0;
  double ankle = 0.0;
  double ball = 0.0;
};

// World positions of the leg's points, metres.
struct LegPoints {
  Vec2 hip, knee, ankle, heel, ball, toe;
};

// The unit direction at an angle from the downward vertical, forward positive, from its sine and cosine.
inline Vec2 direction_of(SinCos v) {
  return {v.sin, -v.cos};
}
// The unit direction at angle t from the downward vertical, forward positive.
inline Vec2 direction_at(double t_rad) {
  return direction_of(sincos(t_rad));
}
// sincos(a) and sincos(b), bit for bit, computed together (math/sincos_pair.hpp).
using fuzzygait::sincos_pair;
// Inverse of direction_at for any non-zero vector: the angle in (-pi, pi].
inline double angle_of_direction(Vec2 v) {
  return fuzzygait::atan2(v.x, -v.y);
}

// Segment angles from the vertical (t_thigh, t_shank) and the sole pitch phi for a pose.
inline double thigh_angle(double trunk_pitch_rad, const LegAngles& a) {
  return a.hip - trunk_pitch_rad;
}
inline double shank_angle(double trunk_pitch_rad, const LegAngles& a) {
  return thigh_angle(trunk_pitch_rad, a) - a.knee;
}
inline double sole_pitch(double trunk_pitch_rad, const LegAngles& a) {
  return shank_angle(trunk_pitch_rad, a) + a.ankle;
}

LegPoints leg_points(const SegmentLengths& segments, Vec2 hip, double trunk_pitch_rad, const LegAngles& rad);

// Where the ankle is when the heel (or the ball) sits at `pivot` with the sole pitched by phi: lets the
// gait layer keep a bearing pivot fixed while the foot rolls.
Vec2 ankle_from_heel(const SegmentLengths& segments, Vec2 heel, double sole_pitch_rad);
Vec2 ankle_from_ball(const SegmentLengths& segments, Vec2 ball, double sole_pitch_rad);

// The largest sole pitch in [lowest, highest] at which the ankle of a foot standing on its ball at `ball`
// is at most sqrt(reach_sq) from `hip` (|ankle_from_ball(ball, pitch) - hip|^2 <= reach_sq): how far a
// trailing heel must rise for the leg to reach. `highest` itself when it reaches; NaN when no pitch in the
// range does. Closed form (the ankle turns on a circle about the ball): one sincos, atan2 and acos.
double ball_pitch_for_reach(const SegmentLengths& segments, Vec2 ball, Vec2 hip, double reach_sq, double lowest,
                            double highest);

struct LegIkSolution {
  LegAngles angles;       // hip, knee, ankle solved; ball copied from the request
  bool reachable = true;  // false: the target is out of reach, `angles` is the closest pose (see below)
};

// Two-link inverse kinematics: hip, knee and ankle angles that put the ankle at `ankle_target` with the
// sole at `sole_pitch_rad`, the knee bending forward (knee flexion >= 0). Out of reach (further than
// thigh + shank), the leg is straight and points at the target; nearer than |thigh - shank|, the knee is
// folded fully toward the target. Both set reachable = false. If the target coincides with the hip, the
// thigh hangs along the trunk axis.
LegIkSolution solve_leg_ik(const SegmentLengths& segments, Vec2 hip, double trunk_pitch_rad,
                           Vec2 ankle_target, double sole_pitch_rad, double ball_extension_rad = 0.0);

// The shank's unit direction (knee to ankle) in the pose solve_leg_ik finds for `ankle_target`: what a
// question about the foot's pitch needs, without the angles. Within the leg's reach it comes from the
// triangle's cosines and square roots alone (solve_leg_ik spends an atan2 and two acos on it, and turning
// the angle back into a direction a sincos): the gait asks this of every sample on a swing's way. Out of
// reach, folded or on the hip, it is solve_leg_ik's pose turned into a direction.
Vec2 shank_direction(const SegmentLengths& segments, Vec2 hip, double trunk_pitch_rad, Vec2 ankle_target);

}  // namespace fuzzygait::body
