#include "fuzzygait/body/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fuzzygait::body {
namespace {

// The sole's forward direction and its upward normal from its pitch's sine and cosine.
struct SoleFrame {
  Vec2 forward, normal;
};
SoleFrame sole_frame(SinCos v) {
  return {{v.cos, v.sin}, {-v.sin, v.cos}};
}
SoleFrame sole_frame(double phi) {
  return sole_frame(sincos(phi));
}

// The angle opposite side c in a triangle with sides a, b, c; the cosine is clamped so that rounding at
// a straight or folded leg never yields NaN.
double law_of_cosines(double a, double b, double c) {
  const double cosine = (a * a + b * b - c * c) / (2.0 * a * b);
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

}  // namespace

LegPoints leg_points(const SegmentLengths& s, Vec2 hip, double trunk_pitch_rad, const LegAngles& a) {
  const double t_thigh = thigh_angle(trunk_pitch_rad, a);
  const double t_shank = t_thigh - a.knee;
  const double phi = t_shank + a.ankle;
  LegPoints p;
  // The four angles' sines and cosines in two pairs (what direction_at and sole_frame take one by one).
  const auto [thigh, shank] = sincos_pair(t_thigh, t_shank);
  const auto [sole_v, toes_v] = sincos_pair(phi, phi + a.ball);
  p.hip = hip;
  p.knee = hip + direction_of(thigh) * s.thigh_m;
  p.ankle = p.knee + direction_of(shank) * s.shank_m;
  const SoleFrame sole = sole_frame(sole_v);
  const Vec2 sole_origin = p.ankle - sole.normal * s.ankle_height_m;
  p.heel = sole_origin - sole.forward * s.heel_back_m;
  p.ball = sole_origin + sole.forward * s.ball_forward_m;
  p.toe = p.ball + sole_frame(toes_v).forward * s.toe_m;
  return p;
}

Vec2 ankle_from_heel(const SegmentLengths& s, Vec2 heel, double phi) {
  const SoleFrame sole = sole_frame(phi);
  return heel + sole.forward * s.heel_back_m + sole.normal * s.ankle_height_m;
}

Vec2 ankle_from_ball(const SegmentLengths& s, Vec2 ball, double phi) {
  const SoleFrame sole = sole_frame(phi);
  return ball - sole.forward * s.ball_forward_m + sole.normal * s.ankle_height_m;
}

double ball_pitch_for_reach(const SegmentLengths& s, Vec2 ball, Vec2 hip, double reach_sq, double lowest,
                            double highest) {
  // ankle(phi) = ball + R(phi) v with v = (-ball_forward, ankle_height): |w + R(phi) v|^2 with w = ball - hip
  // is |w|^2 + |v|^2 + 2 |w| |v| cos(psi), psi the angle from w to R(phi) v, which grows with phi.
  const Vec2 w = ball - hip;
  const Vec2 turned = ankle_from_ball(s, ball, highest) - ball;  // R(highest) v
  const Vec2 at_highest = w + turned;
  if (dot(at_highest, at_highest) <= reach_sq) return highest;
  const double w_len = w.length(), v_len = turned.length();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(w_len > 0.0 && v_len > 0.0)) return nan;
  const double c = (reach_sq - dot(w, w) - dot(turned, turned)) / (2.0 * w_len * v_len);
  if (!(c >= -1.0)) return nan;  // out of reach at every pitch (or a non-finite input)
  // Out of reach at highest, so cos(psi) > c there, psi in (-a, a) with a = acos(c); lowering the pitch,
  // the ankle comes within reach at psi = -a.
  const double psi = fuzzygait::atan2(cross(w, turned), dot(w, turned));
  const double pitch = highest - (psi + std::acos(std::min(c, 1.0)));
  return pitch >= lowest ? pitch : nan;
}

LegIkSolution solve_leg_ik(const SegmentLengths& s, Vec2 hip, double trunk_pitch_rad, Vec2 ankle_target,
                           double sole_pitch_rad, double ball_extension_rad) {
  const Vec2 to_target = ankle_target - hip;
  const double reach = to_target.length();
  // A target on the hip has no direction: hang the thigh along the trunk axis (hip flexion 0).
  const double t_target = reach > 0.0 ? angle_of_direction(to_target) : -trunk_pitch_rad;
  const double longest = s.thigh_m + s.shank_m;
  const double shortest = std::abs(s.thigh_m - s.shank_m);
  LegIkSolution solution;
  double t_thigh = t_target;
  double knee = 0.0;
  if (!(reach <= longest)) {  // also a non-finite target: reported, never a hidden NaN pose
    solution.reachable = false;
  } else if (reach < shortest || reach <= 0.0) {
    solution.reachable = reach >= shortest;  // equal thigh and shank fold exactly onto the hip
    knee = kPi;
    // Folded, the ankle lies on the thigh's line: ahead of the knee's side when the shank is the longer.
    t_thigh = s.shank_m > s.thigh_m ? t_target + kPi : t_target;
  } else {
    // The knee lies forward of the hip-ankle line: the thigh turns forward of it by the hip's triangle angle.
    t_thigh = t_target + law_of_cosines(s.thigh_m, reach, s.shank_m);
    knee = kPi - law_of_cosines(s.thigh_m, s.shank_m, reach);
  }
  const double t_shank = t_thigh - knee;
  solution.angles.hip = t_thigh + trunk_pitch_rad;
  solution.angles.knee = knee;
  solution.angles.ankle = sole_pitch_rad - t_shank;
  solution.angles.ball = ball_extension_rad;
  return solution;
}

Vec2 shank_direction(const SegmentLengths& s, Vec2 hip, double trunk_pitch_rad, Vec2 ankle_target) {
  const Vec2 to_target = ankle_target - hip;
  const double reach = to_target.length();
  const double shortest = std::abs(s.thigh_m - s.shank_m);
  if (!(reach <= s.thigh_m + s.shank_m) || reach < shortest || reach <= 0.0) {
    const auto ik = solve_leg_ik(s, hip, trunk_pitch_rad, ankle_target, 0.0);
    return direction_at(shank_angle(trunk_pitch_rad, ik.angles));
  }
  // The same triangle as solve_leg_ik's: the thigh turns forward of the hip-ankle line by the hip's angle
  // (cosine c_hip), the shank back from the thigh by pi less the knee's inner angle (cosine c_knee).
  const auto cosine = [](double a, double b, double c) {
    return std::clamp((a * a + b * b - c * c) / (2.0 * a * b), -1.0, 1.0);
  };
  const double c_hip = cosine(s.thigh_m, reach, s.shank_m), c_knee = cosine(s.thigh_m, s.shank_m, reach);
  const double s_hip = std::sqrt(std::max(0.0, 1.0 - c_hip * c_hip));
  const double s_knee = std::sqrt(std::max(0.0, 1.0 - c_knee * c_knee));
  // An angle t from the downward vertical has direction (sin t, -cos t).
  const double sin_target = to_target.x / reach, cos_target = -to_target.y / reach;
  const double sin_thigh = sin_target * c_hip + cos_target * s_hip;
  const double cos_thigh = cos_target * c_hip - sin_target * s_hip;
  // t_shank = t_thigh - (pi - knee inner angle): sin and cos of t_thigh + inner angle, negated.
  const double sin_shank = -(sin_thigh * c_knee + cos_thigh * s_knee);
  const double cos_shank = -(cos_thigh * c_knee - sin_thigh * s_knee);
  return {sin_shank, -cos_shank};
}

}  // namespace fuzzygait::body
