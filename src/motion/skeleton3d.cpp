#include "fuzzygait/motion/skeleton3d.hpp"

#include <array>
#include <cassert>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/motion/gltf_writer.hpp"

namespace fuzzygait::motion {
namespace {

// Stature fractions (Winter 2009, Fig. 4.1, rounded) for the trunk and head: the spine's base 0.10 H above
// the hip joints, the neck 0.29 H (the shoulders 0.82 H), the chin 0.87 H and the head's top 1.0 H; the
// shoulder joints 0.18 H above the spine's base, a sixth of each half shoulder width in from the clavicle's
// end. Widths and arms: body::upper_body_of.
// The rest pose faces +Z; the walk's world faces +x (skeleton3d.hpp).
constexpr double kHeadingDeg = 90.0;

struct Builder {
  std::vector<SkeletonJoint>& joints;
  int add(const char* name, int parent, Vec3 offset) {
    joints.push_back({name, parent, offset, false, {}});
    return static_cast<int>(joints.size()) - 1;
  }
  void end(int joint, Vec3 tip) {
    joints[static_cast<std::size_t>(joint)].has_end_site = true;
    joints[static_cast<std::size_t>(joint)].end_site_m = tip;
  }
};

SkeletonIndices build_joints(const body::SegmentLengths& b,
                             std::vector<SkeletonJoint>& joints) {
  const body::UpperBody upper = body::upper_body_of(b);
  const double height = upper.stature_m;
  const double half_hip = 0.5 * upper.hip_width_m;
  const double half_shoulder = 0.5 * upper.shoulder_width_m;
  Builder add{joints};
  SkeletonIndices ids;
  ids.hips = add.add("Hips", -1, {});
  for (int side = 0; side < 2; ++side) {
    const double lateral = side == kLeft ? 1.0 : -1.0;
    const std::string prefix = side == kLeft ? "Left" : "Right";
    ids.up_leg[side] = add.add((prefix + "UpLeg").c_str(), ids.hips, {lateral * half_hip, 0.0, 0.0});
    ids.leg[side] = add.add((prefix + "Leg").c_str(), ids.up_leg[side], {0.0, -b.thigh_m, 0.0});
    ids.foot[side] = add.add((prefix + "Foot").c_str(), ids.leg[side], {0.0, -b.shank_m, 0.0});
    ids.toe[side] =
        add.add((prefix + "ToeBase").c_str(), ids.foot[side], {0.0, -b.ankle_height_m, b.ball_forward_m});
    add.end(ids.toe[side], {0.0, 0.0, b.toe_m});
  }
  ids.spine = add.add("Spine", ids.hips, {0.0, 0.10 * height, 0.0});
  ids.neck = add.add("Neck", ids.spine, {0.0, 0.19 * height, 0.0});
  ids.head = add.add("Head", ids.neck, {0.0, 0.05 * height, 0.0});
  add.end(ids.head, {0.0, 0.13 * height, 0.0});
  for (int side = 0; side < 2; ++side) {
    const double lateral = side == kLeft ? 1.0 : -1.0;
    const std::string prefix = side == kLeft ? "Left" : "Right";
    ids.shoulder[side] =
        add.add((prefix + "Shoulder").c_str(), ids.spine, {lateral * half_shoulder / 6.5, 0.18 * height, 0.0});
    ids.arm[side] = add.add((prefix + "Arm").c_str(), ids.shoulder[side], {lateral * half_shoulder * (5.5 / 6.5), 0.0, 0.0});
    ids.fore_arm[side] = add.add((prefix + "ForeArm").c_str(), ids.arm[side], {0.0, -upper.upper_arm_m, 0.0});
    ids.hand[side] = add.add((prefix + "Hand").c_str(), ids.fore_arm[side], {0.0, -upper.forearm_m, 0.0});
    add.end(ids.hand[side], {0.0, -upper.hand_m, 0.0});
  }
  return ids;
}

}  // namespace

int AnimatedSkeleton::find(const std::string& name) const {
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

AnimatedSkeleton skeleton_layout(const body::SegmentLengths& body) {
  AnimatedSkeleton out;
  out.ids = build_joints(body, out.joints);
  assert(out.joints.size() == kSkeletonJoints);
  out.heel_from_foot_m = {0.0, -body.ankle_height_m, -body.heel_back_m};
  return out;
}

SagittalLimbsDeg sagittal_limbs_x_deg(const Frame& frame) noexcept {
  SagittalLimbsDeg limbs;
  for (int side = 0; side < 2; ++side) {
    const LegFrame& leg = frame.legs[side];
    limbs.toe[side] = -leg.ball_deg;
    // The same arm swing as motion.glb and the stick figure (gltf_writer.hpp); flexion is forward, so a
    // negative X rotation, as for the hip.
    const ArmSwing swing = arm_swing(leg.hip_deg);
    limbs.arm[side] = -swing.shoulder_flexion_deg;
    limbs.fore_arm[side] = -swing.elbow_flexion_deg;
  }
  return limbs;
}

void sagittal_local_zxy_deg(const SkeletonIndices& ids, const Frame& frame, EulerZxyDeg* e) noexcept {
  for (std::size_t j = 0; j < kSkeletonJoints; ++j) e[j] = {};
  e[ids.hips] = {-frame.trunk_pitch_deg, 0.0, kHeadingDeg};
  const SagittalLimbsDeg limbs = sagittal_limbs_x_deg(frame);
  for (int side = 0; side < 2; ++side) {
    const LegFrame& leg = frame.legs[side];
    e[ids.up_leg[side]].x = -leg.hip_deg;
    e[ids.leg[side]].x = leg.knee_deg;
    e[ids.foot[side]].x = -leg.ankle_deg;
    e[ids.toe[side]].x = limbs.toe[side];
    e[ids.arm[side]].x = limbs.arm[side];
    e[ids.fore_arm[side]].x = limbs.fore_arm[side];
  }
}

Quat quat_of_zxy_deg(const EulerZxyDeg& e) noexcept {
  // The zero factors are left out so that a joint turning about X alone has exactly that quaternion.
  Quat q = quat_about_axis(0, degrees_to_radians(e.x));
  if (e.z != 0.0) q = quat_about_axis(2, degrees_to_radians(e.z)) * q;
  if (e.y != 0.0) q = q * quat_about_axis(1, degrees_to_radians(e.y));
  return q;
}

AnimatedSkeleton build_animated_skeleton(const Clip& clip) {
  AnimatedSkeleton out = skeleton_layout(clip.body);
  out.fps = clip.fps;
  const std::size_t n = out.joints.size();
  out.root_position_m.reserve(clip.frames.size());
  out.local_zxy_deg.assign(clip.frames.size() * n, EulerZxyDeg{});
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const Frame& frame = clip.frames[f];
    out.root_position_m.push_back({frame.root.x, frame.root.y, 0.0});
    sagittal_local_zxy_deg(out.ids, frame, &out.local_zxy_deg[f * n]);
  }
  out.local_rotation.reserve(out.local_zxy_deg.size());
  for (const EulerZxyDeg& e : out.local_zxy_deg) out.local_rotation.push_back(quat_of_zxy_deg(e));
  return out;
}

SkeletonPose skeleton_pose(const AnimatedSkeleton& skeleton, std::size_t frame) {
  SkeletonPose pose;
  pose.root_m = skeleton.root_position_m[frame];
  for (std::size_t j = 0; j < kSkeletonJoints; ++j) pose.local[j] = skeleton.rotation(frame, j);
  return pose;
}

void skeleton_world(const AnimatedSkeleton& layout, const SkeletonPose& pose, SkeletonWorld& out) noexcept {
  for (std::size_t j = 0; j < kSkeletonJoints; ++j) {
    const SkeletonJoint& joint = layout.joints[j];
    const Quat& q = pose.local[j];
    if (joint.parent < 0) {
      out.position[j] = pose.root_m + joint.offset_m;
      out.rotation[j] = q;
      continue;
    }
    const auto p = static_cast<std::size_t>(joint.parent);
    out.position[j] = out.position[p] + rotate(out.rotation[p], joint.offset_m);
    // A third of the joints never turn (neck, head, shoulders, hands): their frame is the parent's.
    const bool still = q.w == 1.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0;
    out.rotation[j] = still ? out.rotation[p] : out.rotation[p] * q;
  }
}

}  // namespace fuzzygait::motion
