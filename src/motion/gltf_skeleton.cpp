#include "gltf_skeleton.hpp"

#include <algorithm>

namespace fuzzygait::motion {

ArmSwing arm_swing(double same_side_hip_deg) {
  ArmSwing swing;
  swing.shoulder_flexion_deg = -0.5 * (same_side_hip_deg - 5.0);
  swing.elbow_flexion_deg = 15.0 + 0.4 * std::max(0.0, swing.shoulder_flexion_deg);
  return swing;
}

namespace gltf {

Skeleton humanoid_skeleton(const body::SegmentLengths& body) {
  const double h = body.leg_length_m() / 0.53;
  Skeleton s{};
  s[kHips] = {-1, {0, body.leg_length_m(), 0}};
  s[kSpine] = {kHips, {0, 0.10 * h, 0}};
  s[kNeck] = {kSpine, {0, 0.188 * h, 0}};
  s[kHead] = {kNeck, {0, 0.05 * h, 0}};
  for (int side : {kLeft, kRight}) {
    const double lateral = side == kLeft ? 1.0 : -1.0;  // the character's left is +X
    const int shoulder = side == kLeft ? kLeftShoulder : kRightShoulder;
    s[shoulder] = {kSpine, {lateral * 0.02 * h, 0.17 * h, 0}};
    s[shoulder + 1] = {shoulder, {lateral * 0.11 * h, 0.018 * h, 0}};
    s[shoulder + 2] = {shoulder + 1, {0, -0.186 * h, 0}};
    s[shoulder + 3] = {shoulder + 2, {0, -0.146 * h, 0}};
    const int up_leg = side == kLeft ? kLeftUpLeg : kRightUpLeg;
    // Hip joint centres about 0.11 H apart; the sagittal rig has them at one point, so only X differs.
    s[up_leg] = {kHips, {lateral * 0.055 * h, 0, 0}};
    s[up_leg + 1] = {up_leg, {0, -body.thigh_m, 0}};
    s[up_leg + 2] = {up_leg + 1, {0, -body.shank_m, 0}};
    s[up_leg + 3] = {up_leg + 2, {0, -body.ankle_height_m, body.ball_forward_m}};
  }
  return s;
}

std::array<Vec3, kHumanoidJointCount> rest_positions(const Skeleton& skeleton) {
  std::array<Vec3, kHumanoidJointCount> positions{};
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const int parent = skeleton[j].parent;
    positions[j] = parent < 0 ? skeleton[j].offset : positions[parent] + skeleton[j].offset;
  }
  return positions;
}

Pose humanoid_pose(const Frame& frame) {
  Pose pose;
  pose.hips_translation = {0, frame.root.y, frame.root.x};
  pose.rotation_x_rad[kHips] = degrees_to_radians(frame.trunk_pitch_deg);
  for (int side : {kLeft, kRight}) {
    const auto& leg = frame.legs[side];
    const int up_leg = side == kLeft ? kLeftUpLeg : kRightUpLeg;
    pose.rotation_x_rad[up_leg] = -degrees_to_radians(leg.hip_deg);
    pose.rotation_x_rad[up_leg + 1] = degrees_to_radians(leg.knee_deg);
    pose.rotation_x_rad[up_leg + 2] = -degrees_to_radians(leg.ankle_deg);
    pose.rotation_x_rad[up_leg + 3] = -degrees_to_radians(leg.ball_deg);
    const ArmSwing swing = arm_swing(leg.hip_deg);
    const int arm = side == kLeft ? kLeftArm : kRightArm;
    pose.rotation_x_rad[arm] = -degrees_to_radians(swing.shoulder_flexion_deg);
    pose.rotation_x_rad[arm + 1] = -degrees_to_radians(swing.elbow_flexion_deg);
  }
  return pose;
}

}  // namespace gltf
}  // namespace fuzzygait::motion
