#include "fuzzygait/gait/body3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzygait/math/vec2.hpp"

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
Mat3 yaw(double rad) { return motion::axis_rotation(1, rad); }
// Right-handed rotation by rad about the unit axis a (Rodrigues).
Mat3 about(Vec3 a, double rad) {
  const double c = std::cos(rad), s = std::sin(rad), k = 1.0 - c;
  return {{c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s,
           a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s,
           a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k}};
}
double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}
Vec3 lift(Vec2 p) { return {p.x, p.y, 0.0}; }

// BVH's Z, X, Y angles of a rotation and the same rotation as a quaternion (R = Rz Rx Ry).
struct Local {
  EulerZxyDeg euler;
  Quat q;
};
Local local_of(const Mat3& r) {
  const motion::EulerZxy e = motion::to_euler_zxy(r);
  const Quat q = motion::quat_about_axis(2, e.z) * motion::quat_about_axis(0, e.x) * motion::quat_about_axis(1, e.y);
  return {{radians_to_degrees(e.z), radians_to_degrees(e.x), radians_to_degrees(e.y)}, q};
}
Local about_x(double rad) {
  return {{0.0, radians_to_degrees(rad), 0.0}, motion::quat_about_axis(0, rad)};
}

// A foot's stances (runs of contact frames) and its heel strikes.
struct Stances {
  std::vector<std::size_t> begin, end;  // [begin, end) frames of each stance
};
Stances stances_of(const motion::Clip& clip, int side) {
  Stances s;
  const auto& frames = clip.frames;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const bool on = frames[f].legs[side].contact;
    const bool was = f > 0 && frames[f - 1].legs[side].contact;
    if (on && !was) s.begin.push_back(f);
    if (!on && was) s.end.push_back(f);
  }
  if (s.end.size() < s.begin.size()) s.end.push_back(frames.size());
  return s;
}

// Where one side is in its stride at each frame (0 at a heel strike, 1 at the next), from its heel strikes;
// before the first and after the last, running on at the nearest stride's pace. Empty when the side has
// fewer than two heel strikes (no stride to time the frontal motion by).
std::vector<double> stride_phase(const motion::Clip& clip, const Stances& stances) {
  std::vector<double> strikes;
  for (const std::size_t b : stances.begin)
    if (b > 0) strikes.push_back(clip.frames[b].time_s);
  if (strikes.size() < 2) return {};
  std::vector<double> phase(clip.frames.size());
  std::size_t k = 0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const double t = clip.frames[f].time_s;
    while (k + 2 < strikes.size() && t >= strikes[k + 1]) ++k;
    phase[f] = (t - strikes[k]) / (strikes[k + 1] - strikes[k]);
  }
  return phase;
}

struct Joints {
  int hips, spine;
  std::array<int, 2> up_leg, leg, foot;
};
Joints joints_of(const motion::AnimatedSkeleton& s) {
  Joints j{};
  j.hips = s.find("Hips");
  j.spine = s.find("Spine");
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == motion::kLeft ? "Left" : "Right";
    j.up_leg[side] = s.find(p + "UpLeg");
    j.leg[side] = s.find(p + "Leg");
    j.foot[side] = s.find(p + "Foot");
  }
  return j;
}

// A leg solved from its hip to its ankle with the foot's frame given: the thigh's and shank's frames.
struct LegFrames {
  Mat3 thigh, shank;
  double knee = 0.0;  // radians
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
  const double g = std::acos(std::clamp(cos_thigh, -1.0, 1.0));
  const Vec3 knee = hip + (u * std::cos(g) + ahead * std::sin(g)) * thigh_m;
  const Vec3 thigh_up = unit(hip - knee);
  const Vec3 shank_up = unit(knee - (hip + u * d));
  return {from_columns(n, thigh_up, motion::cross(n, thigh_up)), from_columns(n, shank_up, motion::cross(n, shank_up)),
          std::acos(std::clamp(cos_knee, -1.0, 1.0))};
}

}  // namespace

Body3dSettings body3d_settings_for(const Gait& gait) {
  Body3dSettings settings;
  settings.speed = gait.dimensionless_speed();
  settings.cross_slope_deg = gait.terrain().cross_slope_deg();
  settings.terrain = &gait.terrain();
  return settings;
}

motion::AnimatedSkeleton build_body3d(const motion::Clip& clip, const FrontalController* frontal,
                                      const Body3dSettings& settings) {
  motion::AnimatedSkeleton out = motion::build_animated_skeleton(clip);
  if ((frontal == nullptr && settings.cross_slope_deg == 0.0) || clip.frames.empty()) return out;
  // Without a frontal controller (but on a cross slope): the legs at hip width, the pelvis still.
  const FrontalStyle style = frontal ? frontal->style_at(settings.speed) : FrontalStyle{0.0, 0.0, 0.0, 0.17, 0.0};
  const body::SegmentLengths& b = clip.body;
  const double leg = b.leg_length_m();
  const Joints j = joints_of(out);
  const std::size_t n = out.joints.size();
  const double half_hip = out.joints[static_cast<std::size_t>(j.up_leg[motion::kLeft])].offset_m.x;

  std::array<Stances, 2> stances = {stances_of(clip, motion::kLeft), stances_of(clip, motion::kRight)};
  std::array<std::vector<double>, 2> phase = {stride_phase(clip, stances[0]), stride_phase(clip, stances[1])};
  const bool timed = frontal != nullptr && !phase[0].empty() && !phase[1].empty();
  // The motion eases in over the walk's first steps, from standing: fully on once both feet have struck.
  double ramp_end = clip.frames.back().time_s;
  if (timed) {
    double latest_first = 0.0;
    for (const auto& s : stances)
      for (const std::size_t f : s.begin)
        if (f > 0) {
          latest_first = std::max(latest_first, clip.frames[f].time_s);
          break;
        }
    ramp_end = latest_first;
  }
  const double t0 = clip.frames.front().time_s;
  // The ground's upward normal along the walk (in the sagittal plane).
  const auto normal_at = [&settings](double x) {
    const double a = settings.terrain ? settings.terrain->surface_angle_at(x) : 0.0;
    return Vec3{-std::sin(a), std::cos(a), 0.0};
  };

  // Each foot's line, turn and the point it turns about (rigid per stance, so a planted point stays put).
  const std::array<double, 2> foot_z = {-0.5 * style.step_width_leg_lengths * leg, 0.5 * style.step_width_leg_lengths * leg};
  const std::array<double, 2> foot_yaw = {degrees_to_radians(-style.foot_progression_deg),
                                          degrees_to_radians(style.foot_progression_deg)};
  fuzzy::Controller::Workspace ws = frontal ? frontal->make_workspace() : fuzzy::Controller::Workspace{};
  // Falling to the right (+z) is a roll about +x that tips the up axis toward +z.
  const double cross = degrees_to_radians(settings.cross_slope_deg);
  const Mat3 roll = motion::axis_rotation(0, cross);

  std::array<std::size_t, 2> stance_of{};  // per side, the stance the frame is in or last left
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const motion::Frame& frame = clip.frames[f];
    const double t = frame.time_s;
    const double on = timed ? smoothstep((t - t0) / std::max(ramp_end - t0, 1e-9)) : 0.0;
    FrontalShape left, right;
    if (timed) {
      left = frontal->shape_at(phase[0][f], ws);
      right = frontal->shape_at(phase[1][f], ws);
    }
    const double obliquity = on * degrees_to_radians(style.obliquity_peak_deg) * 0.5 * (left.obliquity - right.obliquity);
    const double rotation = on * degrees_to_radians(style.rotation_peak_deg) * 0.5 * (left.rotation - right.rotation);
    const double shift_left = on * style.shift_peak_leg_lengths * leg * 0.5 * (left.shift - right.shift);
    // The left side up is a roll about forward (+x); the left side forward a turn about -y.
    const Mat3 pelvis_turn = yaw(-rotation) * motion::axis_rotation(0, obliquity);
    const Mat3 sagittal_hips = motion::to_matrix(out.rotation(f, static_cast<std::size_t>(j.hips)));
    const Mat3 pelvis = pelvis_turn * sagittal_hips;

    // The feet, and each leg's sagittal reach.
    std::array<Vec3, 2> ankle{};
    std::array<Mat3, 2> foot{};
    std::array<double, 2> reach{};
    for (int side = 0; side < 2; ++side) {
      const motion::LegFrame& l = frame.legs[side];
      const Stances& s = stances[side];
      // The stance this frame is in or last left (frames come in order), and the heel's place when it began.
      std::size_t& k = stance_of[static_cast<std::size_t>(side)];
      while (k + 1 < s.begin.size() && s.begin[k + 1] <= f) ++k;
      Vec3 pivot = lift(clip.frames[s.begin.empty() ? 0 : s.begin[k]].legs[side].heel);
      Vec3 up = normal_at(pivot.x);
      if (!s.begin.empty() && f >= s.end[k]) {
        // In swing: the pivot follows the heel, easing from the last stance's over to the next one's.
        const double off = clip.frames[s.end[k]].time_s;
        // The swing's end: the next heel strike, or (the clip ending in swing) the last swing's length on.
        const double last_swing = k > 0 ? clip.frames[s.begin[k]].time_s - clip.frames[s.end[k - 1]].time_s : 0.4;
        const double strike = k + 1 < s.begin.size() ? clip.frames[s.begin[k + 1]].time_s : off + last_swing;
        const double sigma = smoothstep((t - off) / std::max(strike - off, 1e-9));
        const Vec3 heel_off = lift(clip.frames[s.end[k]].legs[side].heel);
        const Vec3 next_up = k + 1 < s.begin.size() ? normal_at(clip.frames[s.begin[k + 1]].legs[side].heel.x) : up;
        up = unit(up * (1.0 - sigma) + next_up * sigma);
        pivot = lift(l.heel) + (pivot - heel_off) * (1.0 - sigma);
      }
      const Mat3 turn = about(up, foot_yaw[side]);
      // On its line, turned about the pivot; across a cross slope lowered (or raised) to the line's ground
      // and rolled with it about the line through the pivot's sole, so a sole point on the profile lies
      // on the tilted ground (within (1 - cos) / cos of its height above the pivot: under a millimetre).
      const Vec3 on_line = pivot + turn * (lift(l.ankle) - pivot) + Vec3{0.0, 0.0, foot_z[side]};
      const Vec3 axis{0.0, pivot.y, foot_z[side]};
      ankle[side] = axis + roll * (on_line - axis) + Vec3{0.0, -foot_z[side] * std::tan(cross), 0.0};
      const double foot_pitch =
          degrees_to_radians(frame.trunk_pitch_deg - l.hip_deg + l.knee_deg - l.ankle_deg);
      foot[side] = roll * turn * yaw(0.5 * kPi) * motion::axis_rotation(0, foot_pitch);
      reach[side] = distance(l.hip, l.ankle);
    }
    // Lower (or raise) the pelvis so that neither leg reaches farther than in the sagittal walk.
    const Vec3 centre{frame.root.x, frame.root.y, -shift_left};
    double drop = -1e9;
    for (int side = 0; side < 2; ++side) {
      const double lateral = side == motion::kLeft ? half_hip : -half_hip;
      const Vec3 hip = centre + pelvis * Vec3{lateral, 0.0, 0.0};
      const Vec3 d = hip - ankle[side];
      const double level = reach[side] * reach[side] - d.x * d.x - d.z * d.z;
      drop = std::max(drop, level > 0.0 ? d.y - std::sqrt(level) : d.y);
    }
    const Vec3 root = centre - Vec3{0.0, drop, 0.0};
    out.root_position_m[f] = root;

    const auto set = [&](int joint, const Local& l) {
      out.local_zxy_deg[f * n + static_cast<std::size_t>(joint)] = l.euler;
      out.local_rotation[f * n + static_cast<std::size_t>(joint)] = l.q;
    };
    set(j.hips, local_of(pelvis));
    for (int side = 0; side < 2; ++side) {
      const double lateral = side == motion::kLeft ? half_hip : -half_hip;
      const Vec3 hip = root + pelvis * Vec3{lateral, 0.0, 0.0};
      const LegFrames legs = solve_leg(hip, ankle[side], foot[side], b.thigh_m, b.shank_m);
      set(j.up_leg[side], local_of(transpose(pelvis) * legs.thigh));
      set(j.leg[side], about_x(legs.knee));
      set(j.foot[side], local_of(transpose(legs.shank) * foot[side]));
    }
    // The trunk turns against the pelvis and stays level.
    const Mat3 thorax = yaw(settings.trunk_counter_rotation * rotation) * sagittal_hips;
    set(j.spine, local_of(transpose(pelvis) * thorax));
  }
  return out;
}

}  // namespace fuzzygait::gait
