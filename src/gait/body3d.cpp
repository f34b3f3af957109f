#include "fuzzygait/gait/body3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzygait/math/sincos_pair.hpp"
#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/world/path.hpp"

namespace fuzzygait::gait {
namespace {

using motion::EulerZxyDeg;
using motion::Mat3;
using motion::Quat;
using motion::Vec3;

Vec3 unit(Vec3 v) {
  const double n = v.length();
  return n > 0.0 ? v * (1.0 / n) : v;
}
Mat3 from_columns(Vec3 x, Vec3 y, Vec3 z) {
  return {{x.x, y.x, z.x, x.y, y.y, z.y, x.z, y.z, z.z}};
}
Mat3 transpose(const Mat3& r) {
  return {{r(0, 0), r(1, 0), r(2, 0), r(0, 1), r(1, 1), r(2, 1), r(0, 2), r(1, 2), r(2, 2)}};
}
// Turns about Y (up) and X (forward in the world, lateral in the rest pose), from the angle's sine and cosine.
Mat3 yaw(const SinCos& a) { return {{a.cos, 0.0, a.sin, 0.0, 1.0, 0.0, -a.sin, 0.0, a.cos}}; }
Mat3 roll(const SinCos& a) { return {{1.0, 0.0, 0.0, 0.0, a.cos, -a.sin, 0.0, a.sin, a.cos}}; }
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}
Vec3 lift(Vec2 p) { return {p.x, p.y, 0.0}; }

// The ground's upward normal in the walk's plane at inclination a (+ uphill).
Vec3 normal_of(double a) { return {-std::sin(a), std::cos(a), 0.0}; }

// Right-handed rotation about the unit axis a by the angle whose cosine and sine are c and s (Rodrigues).
Mat3 about(Vec3 a, double c, double s) {
  const double k = 1.0 - c;
  return {{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s,
           a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s,
           a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k}};
}

// The sagittal body's Hips and feet: the rest pose (facing +Z) turned to face +x, then pitched by p about
// its lateral axis: Ry(90) Rx(p), from p's cosine and sine.
Mat3 facing_x_pitched(double c, double s) { return {{0.0, s, c, 0.0, c, -s, -1.0, 0.0, 0.0}}; }

// A leg solved from its hip to its ankle with the foot's frame given: the thigh's and shank's frames, and
// the knee's flexion as a turn about its X axis.
struct LegFrames {
  Mat3 thigh, shank;
  Quat knee;
};
LegFrames solve_leg(Vec3 hip, Vec3 ankle, const Mat3& foot, double thigh_m, double shank_m) {
  const Vec3 to_ankle = ankle - hip;
  const double d = std::min(to_ankle.length(), thigh_m + shank_m);
  const Vec3 u = unit(to_ankle);
  // The knee's hinge: the foot's lateral axis, square to the hip-ankle line.
  const Vec3 lateral = foot * Vec3{1.0, 0.0, 0.0};
  const Vec3 n = unit(lateral - u * motion::dot(lateral, u));
  const Vec3 ahead = motion::cross(u, n);
  const double cos_knee = (d * d - thigh_m * thigh_m - shank_m * shank_m) / (2.0 * thigh_m * shank_m);
  const double cos_thigh = (thigh_m * thigh_m + d * d - shank_m * shank_m) / (2.0 * thigh_m * d);
  // The thigh's angle off the hip-ankle line lies in [0, pi], so its sine is the positive root; the
  // knee's half angle's cosine and sine follow from its cosine the same way.
  const double cos_g = std::clamp(cos_thigh, -1.0, 1.0), sin_g = std::sqrt(1.0 - cos_g * cos_g);
  const Vec3 knee = hip + (u * cos_g + ahead * sin_g) * thigh_m;
  // The knee lies a thigh from the hip (u and ahead are square unit vectors).
  const Vec3 thigh_up = (hip - knee) * (1.0 / thigh_m);
  const Vec3 shank_up = unit(knee - (hip + u * d));
  const double c = std::clamp(cos_knee, -1.0, 1.0);
  return {from_columns(n, thigh_up, motion::cross(n, thigh_up)), from_columns(n, shank_up, motion::cross(n, shank_up)),
          Quat{std::sqrt(0.5 * (1.0 + c)), std::sqrt(0.5 * (1.0 - c)), 0.0, 0.0}};
}

// The path's turn at arc length x: the straight walk's frame turned about the vertical through (x, 0, 0)
// and carried to the path's point there. Rigid, so whatever it carries keeps its shape.
struct Bend {
  Mat3 turn;
  Vec3 shift;  // world = turn * v + shift
  Vec3 operator()(Vec3 v) const { return turn * v + shift; }
};

Bend bend_at(const world::Path& path, double x) {
  const world::PathPoint p = path.at(x);
  // +x to the heading (cos, 0, sin), +z to its right (-sin, 0, cos).
  const Mat3 turn{{p.cos_heading, 0.0, -p.sin_heading, 0.0, 1.0, 0.0, p.sin_heading, 0.0, p.cos_heading}};
  return {turn, Vec3{p.x_m, 0.0, p.z_m} - turn * Vec3{x, 0.0, 0.0}};
}

// How far ahead along the path the trunk faces, in leg lengths: people turn the head and trunk into a turn
// before the pelvis (a quarter of a leg length ahead: some 13 deg on a 1 m corner).
constexpr double kTrunkLeadLegLengths = 0.25;

// The stride phase of `side`: from its last heel strike at its last stride's pace (before it is measured,
// two steps), or half a stride from the other side's before its own first strike; 0 before any.
double phase_of(const Body3dState& s, int side, double t, double step) {
  const Body3dSide& own = s.sides[static_cast<std::size_t>(side)];
  const Body3dSide& other = s.sides[static_cast<std::size_t>(1 - side)];
  const auto since = [t, step](const Body3dSide& x) {
    return (t - x.strike_s) / (x.stride_s > 0.0 ? x.stride_s : 2.0 * step);
  };
  if (!std::isnan(own.strike_s)) return since(own);
  if (!std::isnan(other.strike_s)) return since(other) + 0.5;
  return 0.0;
}

}  // namespace

Body3dSettings body3d_settings_for(const Gait& gait) {
  Body3dSettings settings;
  settings.speed = gait.dimensionless_speed();
  settings.cross_slope_deg = gait.terrain().cross_slope_deg();
  settings.step_period_s = gait.step_period_s();
  settings.path = gait.terrain().path();
  return settings;
}

Body3d::Body3d(const body::SegmentLengths& body, const FrontalController* frontal, const Body3dSettings& settings)
    : skeleton_(motion::skeleton_layout(body)), body_(body), frontal_(frontal), settings_(settings) {
  three_d_ = frontal != nullptr || settings.cross_slope_deg != 0.0 || settings.path != nullptr;
  // Without a frontal controller (but on a cross slope): the legs at hip width, the pelvis still.
  half_hip_ = skeleton_.joints[static_cast<std::size_t>(skeleton_.ids.up_leg[motion::kLeft])].offset_m.x;
  style_ = frontal ? frontal->style_at(settings.speed)
                   : FrontalStyle{0.0, 0.0, 0.0, 2.0 * half_hip_ / body.leg_length_m(), 0.0};
  const double cross = degrees_to_radians(settings.cross_slope_deg);
  // Falling to the right (+z) is a roll about +x that tips the up axis toward +z.
  roll_ = motion::axis_rotation(0, cross);
  tan_cross_ = std::tan(cross);
  const double toe_out = degrees_to_radians(style_.foot_progression_deg);
  cos_toe_out_ = std::cos(toe_out);
  sin_toe_out_ = std::sin(toe_out);
}

// Each foot's ankle and frame, and each leg's sagittal reach.
struct Body3d::Legs {
  std::array<Vec3, 2> ankle{};
  std::array<Mat3, 2> foot{};
  std::array<double, 2> reach{};
};


// The feet: each turned about its pivot (rigid per stance, so a planted point stays put) and set on its line.
void Body3d::place_feet(Body3dState& s, const motion::Frame& frame, Legs& legs) const noexcept {
  const double t = frame.time_s;
  const double leg = body_.leg_length_m();
  const double step = s.step_s > 0.0 ? s.step_s : settings_.step_period_s;
  // In the air the pivot follows the heel, easing from where it stood over to the heel itself (and its
  // axis over to the next footstep's normal) by the landing, predicted a step after the last heel strike.
  struct Turn {
    Vec3 pivot, up;
  };
  const auto in_air = [&](const Body3dSide& side, const motion::LegFrame& l) {
    const double strike = (std::isnan(s.last_strike_s) ? s.start_s : s.last_strike_s) + step;
    const double sigma = strike > side.off_s ? smoothstep((t - side.off_s) / (strike - side.off_s)) : 1.0;
    return Turn{lift(l.heel) + side.lift_off * (1.0 - sigma),
                unit(side.up * (1.0 - sigma) + normal_of(l.ground_angle_rad) * sigma)};
  };
  std::array<bool, 2> struck{};
  for (int side = 0; side < 2; ++side) {
    Body3dSide& x = s.sides[static_cast<std::size_t>(side)];
    const motion::LegFrame& l = frame.legs[side];
    if (l.contact && !x.standing) {
      const Turn landed = in_air(x, l);  // where the air's turn has come to: the foot does not jump
      x.pivot = landed.pivot;
      x.up = landed.up;
      struck[static_cast<std::size_t>(side)] = true;
    } else if (!l.contact && x.standing) {
      x.off_s = t;
      x.lift_off = x.pivot - lift(l.heel);
    }
    x.standing = l.contact ? 1 : 0;
  }
  for (int side = 0; side < 2; ++side) {
    if (!struck[static_cast<std::size_t>(side)]) continue;
    Body3dSide& x = s.sides[static_cast<std::size_t>(side)];
    if (!std::isnan(x.strike_s)) x.stride_s = t - x.strike_s;
    if (!std::isnan(s.last_strike_s)) s.step_s = t - s.last_strike_s;
    x.strike_s = s.last_strike_s = t;
  }

  const auto foot_pitch = [&frame](int side) {
    const motion::LegFrame& l = frame.legs[side];
    return degrees_to_radians(frame.trunk_pitch_deg - l.hip_deg + l.knee_deg - l.ankle_deg);
  };
  const auto pitches = sincos_pair(foot_pitch(motion::kLeft), foot_pitch(motion::kRight));
  for (int side = 0; side < 2; ++side) {
    const Body3dSide& x = s.sides[static_cast<std::size_t>(side)];
    const motion::LegFrame& l = frame.legs[side];
    const Turn now = x.standing ? Turn{x.pivot, x.up} : in_air(x, l);
    const double line_z = (side == motion::kLeft ? -0.5 : 0.5) * style_.step_width_leg_lengths * leg;
    // The left foot turns out by a turn about -y, the right about +y.
    const Mat3 turn = about(now.up, cos_toe_out_, side == motion::kLeft ? -sin_toe_out_ : sin_toe_out_);
    // On its line, turned about the pivot; across a cross slope lowered (or raised) to the line's ground
    // and rolled with it about the line through the pivot's sole, so a sole point on the profile lies
    // on the tilted ground (within (1 - cos) / cos of its height above the pivot: under a millimetre).
    const Vec3 on_line = now.pivot + turn * (lift(l.ankle) - now.pivot) + Vec3{0.0, 0.0, line_z};
    const Vec3 axis{0.0, now.pivot.y, line_z};
    legs.ankle[side] = axis + roll_ * (on_line - axis) + Vec3{0.0, -line_z * tan_cross_, 0.0};
    const SinCos& pitch = pitches[static_cast<std::size_t>(side)];
    const Mat3 foot = turn * facing_x_pitched(pitch.cos, pitch.sin);
    legs.foot[side] = settings_.cross_slope_deg != 0.0 ? roll_ * foot : foot;
    legs.reach[side] = distance(l.hip, l.ankle);
    if (settings_.path) {
      // The foot turns with the path at its pivot: fixed while it stands, as the pivot is.
      const Bend bend = bend_at(*settings_.path, now.pivot.x);
      legs.ankle[side] = bend(legs.ankle[side]);
      legs.foot[side] = bend.turn * legs.foot[side];
    }
  }
}

void Body3d::pose(Body3dState& s, const motion::Frame& frame, motion::SkeletonPose& out) const noexcept {
  const motion::SkeletonIndices& j = skeleton_.ids;
  if (!three_d_) {
    std::array<EulerZxyDeg, motion::kSkeletonJoints> sagittal;
    motion::sagittal_local_zxy_deg(j, frame, sagittal.data());
    out.root_m = {frame.root.x, frame.root.y, 0.0};
    for (std::size_t k = 0; k < motion::kSkeletonJoints; ++k) out.local[k] = motion::quat_of_zxy_deg(sagittal[k]);
    return;
  }
  const double t = frame.time_s;
  if (std::isnan(s.start_s)) {
    s.start_s = t;
    for (int side = 0; side < 2; ++side) {
      Body3dSide& x = s.sides[static_cast<std::size_t>(side)];
      x.standing = frame.legs[side].contact ? 1 : 0;
      x.pivot = lift(frame.legs[side].heel);
      x.up = normal_of(frame.legs[side].ground_angle_rad);
      x.off_s = t;
    }
  }
  Legs legs;
  place_feet(s, frame, legs);

  // The motion eases in over the walk's first two steps, from standing.
  const double leg = body_.leg_length_m();
  const double step = s.step_s > 0.0 ? s.step_s : settings_.step_period_s;
  const double on = frontal_ ? smoothstep((t - s.start_s) / (2.0 * settings_.step_period_s)) : 0.0;
  FrontalShape left, right;
  if (frontal_) {
    left = frontal_->curve_at(phase_of(s, motion::kLeft, t, step));
    right = frontal_->curve_at(phase_of(s, motion::kRight, t, step));
  }
  const double obliquity = on * degrees_to_radians(style_.obliquity_peak_deg) * 0.5 * (left.obliquity - right.obliquity);
  const double rotation = on * degrees_to_radians(style_.rotation_peak_deg) * 0.5 * (left.rotation - right.rotation);
  const double shift_left = on * style_.shift_peak_leg_lengths * leg * 0.5 * (left.shift - right.shift);
  // The left side up is a roll about forward (+x); the left side forward a turn about -y.
  const auto turns = sincos_pair(-rotation, obliquity);
  const Mat3 pelvis_turn = yaw(turns[0]) * roll(turns[1]);
  // The thorax's turn (against the pelvis's) and the trunk's pitch.
  const auto upper = sincos_pair(settings_.trunk_counter_rotation * rotation, degrees_to_radians(frame.trunk_pitch_deg));
  const Mat3 sagittal_hips = facing_x_pitched(upper[1].cos, upper[1].sin);
  Mat3 pelvis = pelvis_turn * sagittal_hips;
  Vec3 centre{frame.root.x, frame.root.y, -shift_left};
  // The trunk's frame in the world before its turn against the pelvis: the walk's, or the path's ahead.
  Mat3 trunk_heading;
  if (settings_.path) {
    const Bend bend = bend_at(*settings_.path, frame.root.x);
    centre = bend(centre);
    pelvis = bend.turn * pelvis;
    trunk_heading = bend_at(*settings_.path, frame.root.x + kTrunkLeadLegLengths * leg).turn;
  }

  // Lower (or raise) the pelvis so that neither leg reaches farther than in the sagittal walk.
  double drop = -1e9;
  for (int side = 0; side < 2; ++side) {
    const double lateral = side == motion::kLeft ? half_hip_ : -half_hip_;
    const Vec3 d = centre + pelvis * Vec3{lateral, 0.0, 0.0} - legs.ankle[side];
    const double level = legs.reach[side] * legs.reach[side] - d.x * d.x - d.z * d.z;
    drop = std::max(drop, level > 0.0 ? d.y - std::sqrt(level) : d.y);
  }
  const Vec3 root = centre - Vec3{0.0, drop, 0.0};
  out.root_m = root;

  // The joints the 3D body leaves as they are: the toes and arms turn about X alone, the rest not at all.
  out.local.fill(Quat{});
  const motion::SagittalLimbsDeg limbs = motion::sagittal_limbs_x_deg(frame);
  const auto about_x = [&out](int joint, const SinCos& half) {
    out.local[static_cast<std::size_t>(joint)] = Quat{half.cos, half.sin, 0.0, 0.0};
  };
  for (const auto& [joints, deg] : {std::pair{j.toe, limbs.toe}, {j.arm, limbs.arm}, {j.fore_arm, limbs.fore_arm}}) {
    const auto half = sincos_pair(degrees_to_radians(0.5 * deg[0]), degrees_to_radians(0.5 * deg[1]));
    about_x(joints[0], half[0]);
    about_x(joints[1], half[1]);
  }
  const auto set = [&out](int joint, const Mat3& r) {
    out.local[static_cast<std::size_t>(joint)] = motion::quat_from_matrix(r);
  };
  set(j.hips, pelvis);
  for (int side = 0; side < 2; ++side) {
    const double lateral = side == motion::kLeft ? half_hip_ : -half_hip_;
    const Vec3 hip = root + pelvis * Vec3{lateral, 0.0, 0.0};
    const LegFrames solved = solve_leg(hip, legs.ankle[side], legs.foot[side], body_.thigh_m, body_.shank_m);
    set(j.up_leg[side], transpose(pelvis) * solved.thigh);
    out.local[static_cast<std::size_t>(j.leg[side])] = solved.knee;
    set(j.foot[side], transpose(solved.shank) * legs.foot[side]);
  }
  // The trunk turns against the pelvis and stays level.
  const Mat3 thorax = settings_.path ? trunk_heading * yaw(upper[0]) * sagittal_hips : yaw(upper[0]) * sagittal_hips;
  set(j.spine, transpose(pelvis) * thorax);
}

motion::AnimatedSkeleton build_body3d(const motion::Clip& clip, const FrontalController* frontal,
                                      const Body3dSettings& settings) {
  motion::AnimatedSkeleton out = motion::build_animated_skeleton(clip);
  const Body3d body3d(clip.body, frontal, settings);
  if (!body3d.three_d()) return out;
  const std::size_t n = out.joints.size();
  const motion::SkeletonIndices& ids = out.ids;
  Body3dState state;
  motion::SkeletonPose pose;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    body3d.pose(state, clip.frames[f], pose);
    out.root_position_m[f] = pose.root_m;
    for (std::size_t k = 0; k < n; ++k) out.local_rotation[f * n + k] = pose.local[k];
    // BVH's angles of the joints the 3D body turns; the knees stay hinges about X.
    for (const int joint : {ids.hips, ids.spine, ids.up_leg[0], ids.up_leg[1], ids.foot[0], ids.foot[1]}) {
      const motion::EulerZxy e = motion::to_euler_zxy(motion::to_matrix(pose.local[static_cast<std::size_t>(joint)]));
      out.local_zxy_deg[f * n + static_cast<std::size_t>(joint)] = {radians_to_degrees(e.z), radians_to_degrees(e.x),
                                                                    radians_to_degrees(e.y)};
    }
    for (const int joint : {ids.leg[0], ids.leg[1]}) {
      const Quat& q = pose.local[static_cast<std::size_t>(joint)];
      out.local_zxy_deg[f * n + static_cast<std::size_t>(joint)] = {0.0, radians_to_degrees(2.0 * std::atan2(q.x, q.w)), 0.0};
    }
  }
  return out;
}

}  // namespace fuzzygait::gait
