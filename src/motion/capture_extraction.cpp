// A 3D capture projected onto the sagittal rig, stride by stride.
#include "fuzzygait/motion/capture_extraction.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzygait::motion {
namespace {

constexpr std::array<CaptureRole, 4> kLeftLeg = {CaptureRole::kLeftHip, CaptureRole::kLeftKnee,
                                                 CaptureRole::kLeftAnkle, CaptureRole::kLeftBall};
constexpr std::array<CaptureRole, 4> kRightLeg = {CaptureRole::kRightHip, CaptureRole::kRightKnee,
                                                  CaptureRole::kRightAnkle, CaptureRole::kRightBall};

// The points of one frame the extraction uses, metres, in the capture's world frame.
struct CapturePoints {
  Vec3 hips, trunk_top;
  std::array<std::array<Vec3, 5>, 2> leg;  // hip, knee, ankle, ball, toe tip
};

Vec3 horizontal(Vec3 v) {
  return {v.x, 0.0, v.z};
}
Vec3 unit(Vec3 v) {
  const double length = v.length();
  return length > 1e-12 ? v * (1.0 / length) : Vec3{0.0, 0.0, 1.0};
}

double wrap_rad(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

struct LegGeometry {
  double toe_file = 0.0;  // toe length in file units when the ball's end site has none
  bool toe_from_end_site = false;
};

CapturePoints points_of(const CaptureJointMap& map, const BvhPose& pose, double unit_m,
                        const std::array<LegGeometry, 2>& legs) {
  CapturePoints p;
  const auto at = [&](CaptureRole role) { return pose.joint[static_cast<std::size_t>(map[role])] * unit_m; };
  p.hips = at(CaptureRole::kHips);
  p.trunk_top = at(CaptureRole::kTrunkTop);
  for (int side = 0; side < 2; ++side) {
    const auto& roles = side == kLeft ? kLeftLeg : kRightLeg;
    for (std::size_t k = 0; k < 4; ++k) p.leg[side][k] = at(roles[k]);
    const auto ball = static_cast<std::size_t>(map[roles[3]]);
    if (legs[side].toe_from_end_site) {
      p.leg[side][4] = pose.end_site[ball] * unit_m;
    } else {  // along the foot's ankle-to-ball line
      const Vec3 along = unit(p.leg[side][3] - p.leg[side][2]);
      p.leg[side][4] = p.leg[side][3] + along * (legs[side].toe_file * unit_m);
    }
  }
  return p;
}

// Sagittal components of a 3D vector in the plane spanned by `forward` (horizontal unit) and +Y.
Vec2 in_plane(Vec3 v, Vec3 forward) {
  return {dot(v, forward), v.y};
}

// Raw segment angles of one frame in its plane (radians): trunk from up, thigh and shank from down
// (forward +), foot and toes pitch (toes up +).
struct RawAngles {
  double trunk = 0.0;
  std::array<double, 2> thigh{}, shank{}, foot{}, toes{};
};

RawAngles raw_angles(const CapturePoints& p, Vec3 forward) {
  RawAngles a;
  const Vec2 trunk = in_plane(p.trunk_top - p.hips, forward);
  a.trunk = std::atan2(trunk.x, trunk.y);
  for (int side = 0; side < 2; ++side) {
    const auto& l = p.leg[side];
    const Vec2 thigh = in_plane(l[1] - l[0], forward);
    const Vec2 shank = in_plane(l[2] - l[1], forward);
    const Vec2 foot = in_plane(l[3] - l[2], forward);
    const Vec2 toes = in_plane(l[4] - l[3], forward);
    a.thigh[side] = std::atan2(thigh.x, -thigh.y);
    a.shank[side] = std::atan2(shank.x, -shank.y);
    a.foot[side] = std::atan2(foot.y, foot.x);
    a.toes[side] = toes.length() > 1e-9 ? std::atan2(toes.y, toes.x) : a.foot[side];
  }
  return a;
}

struct ClinicalAngles {
  double trunk = 0.0;
  std::array<double, 2> hip{}, knee{}, ankle{}, ball{};
};

ClinicalAngles clinical(const RawAngles& r) {
  ClinicalAngles c;
  c.trunk = r.trunk;
  for (int side = 0; side < 2; ++side) {
    c.hip[side] = wrap_rad(r.thigh[side] + r.trunk);
    c.knee[side] = wrap_rad(r.thigh[side] - r.shank[side]);
    c.ankle[side] = wrap_rad(r.foot[side] - r.shank[side]);
    c.ball[side] = wrap_rad(r.toes[side] - r.foot[side]);
  }
  return c;
}

// The rest pose faces where its feet point.
Vec3 rest_forward(const CapturePoints& rest) {
  const Vec3 feet = horizontal(rest.leg[0][3] - rest.leg[0][2]) + horizontal(rest.leg[1][3] - rest.leg[1][2]);
  return unit(feet);
}

body::SegmentLengths measure_actor(const CapturePoints& rest, Vec3 forward) {
  body::SegmentLengths b;
  double thigh = 0, shank = 0, ankle_height = 0, ball_forward = 0, toe = 0;
  for (int side = 0; side < 2; ++side) {
    const auto& l = rest.leg[side];
    thigh += 0.5 * (l[1] - l[0]).length();
    shank += 0.5 * (l[2] - l[1]).length();
    const Vec2 foot = in_plane(l[3] - l[2], forward);
    ankle_height += 0.5 * std::max(0.0, -foot.y);
    ball_forward += 0.5 * std::abs(foot.x);
    toe += 0.5 * (l[4] - l[3]).length();
  }
  b.thigh_m = thigh;
  b.shank_m = shank;
  b.ankle_height_m = ankle_height;
  b.ball_forward_m = ball_forward;
  b.heel_back_m = 0.5 * ball_forward;
  b.toe_m = toe;
  return b;
}

std::vector<CapturePoints> all_points(const BvhClip& bvh, const CaptureJointMap& map, double unit_m,
                                      const std::array<LegGeometry, 2>& legs) {
  std::vector<CapturePoints> points(bvh.frame_count);
  BvhPose pose;
  for (std::size_t f = 0; f < bvh.frame_count; ++f) {
    bvh_pose(bvh, f, pose);
    points[f] = points_of(map, pose, unit_m, legs);
  }
  return points;
}

std::vector<char> contacts_of(const std::vector<CapturePoints>& points, int side, double fps,
                              const ContactDetection& settings) {
  const std::size_t n = points.size();
  std::vector<FootSample> samples(n);
  const auto speed = [&](std::size_t i, std::size_t k) {
    const std::size_t a = i > 0 ? i - 1 : i;
    const std::size_t b = i + 1 < n ? i + 1 : i;
    if (a == b) return 0.0;
    return horizontal(points[b].leg[side][k] - points[a].leg[side][k]).length() * fps /
           static_cast<double>(b - a);
  };
  for (std::size_t i = 0; i < n; ++i) {
    samples[i] = {points[i].leg[side][2].y, speed(i, 2), points[i].leg[side][3].y, speed(i, 3)};
  }
  return detect_foot_contact(samples, fps, settings);
}

Vec3 root_of(const CapturePoints& p) {
  return (p.leg[0][0] + p.leg[1][0]) * 0.5;
}

// Per frame, the direction of the root's travel over the stride (of either leg) whose middle is nearest;
// over the whole clip when it has no stride; the rest pose's facing when the root does not travel.
std::vector<Vec3> headings(const std::vector<CapturePoints>& points,
                           const std::array<std::vector<char>, 2>& contact, Vec3 fallback) {
  const std::size_t n = points.size();
  std::vector<std::pair<double, Vec3>> stride_directions;  // (middle frame, direction)
  for (int side = 0; side < 2; ++side) {
    std::vector<std::size_t> strikes;
    for (std::size_t i = 1; i < n; ++i) {
      if (contact[side][i] && !contact[side][i - 1]) strikes.push_back(i);
    }
    for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
      const Vec3 travel = horizontal(root_of(points[strikes[k + 1]]) - root_of(points[strikes[k]]));
      if (travel.length() < 1e-3) continue;
      stride_directions.push_back({0.5 * static_cast<double>(strikes[k] + strikes[k + 1]), unit(travel)});
    }
  }
  Vec3 overall = n > 1 ? horizontal(root_of(points.back()) - root_of(points.front())) : Vec3{};
  overall = overall.length() > 1e-3 ? unit(overall) : fallback;
  std::vector<Vec3> out(n, overall);
  if (stride_directions.empty()) return out;
  std::sort(stride_directions.begin(), stride_directions.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // One sweep: the nearest middle only moves forward as the frame does.
  std::size_t nearest = 0;
  for (std::size_t f = 0; f < n; ++f) {
    const auto frame = static_cast<double>(f);
    while (nearest + 1 < stride_directions.size() && std::abs(stride_directions[nearest + 1].first - frame) <=
                                                         std::abs(stride_directions[nearest].first - frame)) {
      ++nearest;
    }
    out[f] = stride_directions[nearest].second;
  }
  return out;
}

LegFrame project_leg(const CapturePoints& p, int side, Vec3 forward, Vec3 origin, double origin_x,
                     const body::SegmentLengths& b, double sole_pitch) {
  const auto x_of = [&](Vec3 v) { return Vec2{origin_x + dot(v - origin, forward), v.y}; };
  LegFrame leg;
  const auto& l = p.leg[side];
  leg.hip = x_of(l[0]);
  leg.knee = x_of(l[1]);
  leg.ankle = x_of(l[2]);
  leg.ball = x_of(l[3]);
  leg.toe = x_of(l[4]);
  // The heel is not a joint of a capture: placed by the rig's foot geometry from the sole's pitch.
  const Vec2 d{std::cos(sole_pitch), std::sin(sole_pitch)};
  const Vec2 normal{-std::sin(sole_pitch), std::cos(sole_pitch)};
  leg.heel = leg.ankle - normal * b.ankle_height_m - d * b.heel_back_m;
  return leg;
}

std::array<LegGeometry, 2> leg_geometry(const BvhClip& bvh, const CaptureJointMap& map) {
  std::array<LegGeometry, 2> legs;
  BvhPose rest;
  bvh_rest_pose(bvh, rest);
  for (int side = 0; side < 2; ++side) {
    const auto& roles = side == kLeft ? kLeftLeg : kRightLeg;
    const BvhJoint& ball = bvh.joints[static_cast<std::size_t>(map[roles[3]])];
    const double end_length = ball.end_site.length();
    legs[side].toe_from_end_site = ball.has_end_site && end_length > 1e-9;
    legs[side].toe_file = 0.5 * (rest.joint[static_cast<std::size_t>(map[roles[3]])] -
                                 rest.joint[static_cast<std::size_t>(map[roles[2]])])
                                    .length();
  }
  return legs;
}

double rest_leg_length(const BvhClip& bvh, const CaptureJointMap& map) {
  BvhPose rest;
  bvh_rest_pose(bvh, rest);
  const auto at = [&](CaptureRole r) { return rest.joint[static_cast<std::size_t>(map[r])]; };
  double sum = 0.0;
  for (const auto& roles : {kLeftLeg, kRightLeg}) {
    sum += 0.5 * ((at(roles[1]) - at(roles[0])).length() + (at(roles[2]) - at(roles[1])).length() +
                  std::abs(at(roles[2]).y - at(roles[3]).y));
  }
  return sum;
}

// Heights measured from the floor, as in a synthesized walk: the floor is the median over contact frames
// of the supporting foot's lowest captured point (ball joint or toe tip). Returns the height removed.
double shift_to_floor(Clip& clip) {
  std::vector<double> lowest;
  for (const Frame& frame : clip.frames) {
    for (const LegFrame& leg : frame.legs) {
      if (leg.contact) lowest.push_back(std::min(leg.ball.y, leg.toe.y));
    }
  }
  if (lowest.empty()) return 0.0;
  std::nth_element(lowest.begin(), lowest.begin() + static_cast<std::ptrdiff_t>(lowest.size() / 2),
                   lowest.end());
  const double floor = lowest[lowest.size() / 2];
  for (Frame& frame : clip.frames) {
    frame.root.y -= floor;
    for (LegFrame& leg : frame.legs) {
      for (Vec2* p : {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.ball, &leg.toe}) p->y -= floor;
    }
  }
  return floor;
}

}  // namespace

Result<CaptureExtraction> extract_sagittal(const BvhClip& bvh, const CaptureSettings& settings) {
  auto mapped = map_capture_joints(bvh, settings.mapping);
  if (!mapped) return mapped.errors();
  CaptureExtraction out;
  out.map = *mapped;
  const double leg_file = rest_leg_length(bvh, out.map);
  if (!(leg_file > 0.0))
    return Diagnostics{{"", 0, 0, "the rest pose's legs have no length (all offsets zero?)"}};
  out.unit_m = settings.unit_m > 0.0 ? settings.unit_m : guess_unit_m(leg_file);
  const auto legs = leg_geometry(bvh, out.map);

  BvhPose rest_pose;
  bvh_rest_pose(bvh, rest_pose);
  const CapturePoints rest = points_of(out.map, rest_pose, out.unit_m, legs);
  const Vec3 facing = rest_forward(rest);
  const ClinicalAngles neutral = clinical(raw_angles(rest, facing));
  const RawAngles rest_raw = raw_angles(rest, facing);

  Clip& clip = out.clip;
  clip.fps = bvh.fps();
  clip.body = measure_actor(rest, facing);
  const auto points = all_points(bvh, out.map, out.unit_m, legs);
  const std::array<std::vector<char>, 2> contact = {contacts_of(points, kLeft, clip.fps, settings.contacts),
                                                    contacts_of(points, kRight, clip.fps, settings.contacts)};
  const auto forward = headings(points, contact, facing);

  double root_x = 0.0;
  clip.frames.resize(points.size());
  out.heading_deg.resize(points.size());
  for (std::size_t f = 0; f < points.size(); ++f) {
    const CapturePoints& p = points[f];
    const Vec3 root = root_of(p);
    if (f > 0) root_x += dot(root - root_of(points[f - 1]), forward[f]);
    const ClinicalAngles a = clinical(raw_angles(p, forward[f]));
    const RawAngles raw = raw_angles(p, forward[f]);
    Frame& frame = clip.frames[f];
    frame.time_s = static_cast<double>(f) * bvh.frame_time_s;
    frame.root = {root_x, root.y};
    frame.trunk_pitch_deg = radians_to_degrees(wrap_rad(a.trunk - neutral.trunk));
    for (int side = 0; side < 2; ++side) {
      LegFrame leg = project_leg(p, side, forward[f], root, root_x, clip.body,
                                 wrap_rad(raw.foot[side] - rest_raw.foot[side]));
      leg.hip_deg = radians_to_degrees(wrap_rad(a.hip[side] - neutral.hip[side]));
      leg.knee_deg = radians_to_degrees(wrap_rad(a.knee[side] - neutral.knee[side]));
      leg.ankle_deg = radians_to_degrees(wrap_rad(a.ankle[side] - neutral.ankle[side]));
      leg.ball_deg = radians_to_degrees(wrap_rad(a.ball[side] - neutral.ball[side]));
      leg.contact = contact[side][f] != 0;
      frame.legs[side] = leg;
    }
    out.heading_deg[f] = radians_to_degrees(std::atan2(forward[f].x, forward[f].z));
  }
  out.floor_m = shift_to_floor(clip);
  return out;
}

}  // namespace fuzzygait::motion
