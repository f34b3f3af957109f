#pragma once
// The humanoid skeleton of motion.glb (private to the glTF writer): rest offsets from the body's segment
// lengths, and per frame one rotation about the lateral axis (X) per joint. Upper body proportions after
// Winter (2009) Table 4.1, with body height H = leg length / 0.53.
#include <array>

#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/gltf_writer.hpp"

namespace fuzzygait::motion::gltf {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
};

struct Joint {
  int parent = -1;
  Vec3 offset;  // from the parent at rest (all rotations zero: legs straight down, feet flat)
};

using Skeleton = std::array<Joint, kHumanoidJointCount>;

enum JointIndex : int {
  kHips = 0, kSpine, kNeck, kHead, kLeftShoulder, kLeftArm, kLeftForeArm, kLeftHand, kRightShoulder, kRightArm,
  kRightForeArm, kRightHand, kLeftUpLeg, kLeftLeg, kLeftFoot, kLeftToeBase, kRightUpLeg, kRightLeg, kRightFoot,
  kRightToeBase
};

Skeleton humanoid_skeleton(const body::SegmentLengths& body);
// Where each joint is at rest, summed along the hierarchy.
std::array<Vec3, kHumanoidJointCount> rest_positions(const Skeleton& skeleton);

struct Pose {
  Vec3 hips_translation;                                // (lateral 0, root y, root x)
  std::array<double, kHumanoidJointCount> rotation_x_rad{};  // about the joint's X axis
};

// Signs: a rotation by +t about X turns +Y toward +Z (forward). Trunk pitch forward is +; hip flexion
// swings the thigh forward, so the thigh turns by -hip; knee flexion swings the shank back (+knee); ankle
// dorsiflexion lifts the toes (-ankle); ball extension bends the toes up (-ball).
Pose humanoid_pose(const Frame& frame);

}  // namespace fuzzygait::motion::gltf
