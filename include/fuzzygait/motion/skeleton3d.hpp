#pragma once
// The 3D humanoid skeleton a sagittal clip becomes, shared by the BVH, glTF and motion3d.csv writers:
// joint names, rest offsets and per-frame local rotations. The world is DESIGN.md's frame: metres, x
// forward at the walk's start, y up, z to the character's right, the frame of motion3d.csv and
// ground.obj, so that a DCC tool that imports motion.glb and ground.obj with its defaults puts the feet on
// the ground. The rest pose faces +Z with the character's left at +X (as Mixamo's and most humanoid rigs
// do, so retargeting needs no turn); the Hips turn it 90 degrees about Y to face +x. The sagittal angles
// become rotations about the segment's lateral X axis (a positive X rotation turns +Y toward +Z, so
// forward flexion of a leg segment is a negative X rotation):
//   Hips       Y = 90 (the heading), then X = trunk_pitch (the upper body leans with the trunk)
//   *UpLeg     X = -hip                 (hip flexion relative to the trunk)
//   *Leg       X = +knee                (so a re-imported knee equals motion.csv's knee)
//   *Foot      X = -ankle               (dorsiflexion lifts the toes)
//   *ToeBase   X = -ball
// The hips, shoulders and arms are the body's (SegmentLengths' widths and arms, or its proportions:
// body::upper_body_of), the trunk and head sized from its stature estimate, and the arms swing opposite
// to the legs as motion::arm_swing() says
// (the same swing as motion.glb and the stick figure).
#include <cstddef>
#include <array>
#include <string>
#include <vector>

#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/math3d.hpp"

namespace fuzzygait::motion {

struct SkeletonJoint {
  std::string name;
  int parent = -1;            // index of an earlier joint; -1 for the root
  Vec3 offset_m;              // from the parent joint in the parent's rest frame
  bool has_end_site = false;  // a leaf: BVH's "End Site", glTF's tip node
  Vec3 end_site_m;
};


// The skeleton's joints, in this order: Hips; per side (left, then right) UpLeg, Leg, Foot, ToeBase; Spine,
// Neck, Head; per side Shoulder, Arm, ForeArm, Hand.
inline constexpr std::size_t kSkeletonJoints = 20;
struct SkeletonIndices {
  int hips = 0, spine = 0, neck = 0, head = 0;
  std::array<int, 2> up_leg{}, leg{}, foot{}, toe{}, shoulder{}, arm{}, fore_arm{}, hand{};
};

// One frame of the skeleton: the Hips' position and every joint's local rotation, in the joints' order.
struct SkeletonPose {
  Vec3 root_m;
  std::array<Quat, kSkeletonJoints> local;
};

struct AnimatedSkeleton {
  std::vector<SkeletonJoint> joints;  // parents before children; joints[0] is Hips
  SkeletonIndices ids;
  double fps = 60.0;
  std::vector<Vec3> root_position_m;  // per frame: the Hips joint (between the hip joint centres)
  std::vector<Quat> local_rotation;   // frame-major: [frame * joints.size() + joint]
  // The same rotations as BVH's "Zrotation Xrotation Yrotation" angles, degrees: every joint but the Hips
  // turns about X only; the Hips' heading and pitch are R = Ry(90) Rx(pitch) = Rz(-pitch) Ry(90).
  std::vector<EulerZxyDeg> local_zxy_deg;
  // The sole's back-bottom (the heel point of motion.csv) from the Foot joint, in the Foot's frame.
  Vec3 heel_from_foot_m;

  std::size_t frame_count() const { return root_position_m.size(); }
  const Quat& rotation(std::size_t frame, std::size_t joint) const {
    return local_rotation[frame * joints.size() + joint];
  }
  const EulerZxyDeg& zxy_deg(std::size_t frame, std::size_t joint) const {
    return local_zxy_deg[frame * joints.size() + joint];
  }
  int find(const std::string& name) const;  // -1 when absent
};

AnimatedSkeleton build_animated_skeleton(const Clip& clip);
// The same skeleton for a body, without frames: its joints, indices and heel point.
AnimatedSkeleton skeleton_layout(const body::SegmentLengths& body);
// The limbs' turns about X of the sagittal body (degrees, BVH's X angle), per side: the toes (-ball), the
// upper arm (-shoulder flexion) and forearm (-elbow flexion) of motion::arm_swing.
struct SagittalLimbsDeg {
  std::array<double, 2> toe{}, arm{}, fore_arm{};
};
SagittalLimbsDeg sagittal_limbs_x_deg(const Frame& frame) noexcept;
// One frame's local rotations of the sagittal body, as build_animated_skeleton writes them: `out` holds
// kSkeletonJoints angles, the joints build_animated_skeleton leaves still at zero.
void sagittal_local_zxy_deg(const SkeletonIndices& ids, const Frame& frame, EulerZxyDeg* out) noexcept;
// BVH's R = Rz(z) Rx(x) Ry(y) as a quaternion; a rotation about X alone is exactly quat_about_axis(0, x).
Quat quat_of_zxy_deg(const EulerZxyDeg& e) noexcept;
// A frame of the skeleton as a pose, and a pose's joints in the world (no allocation).
SkeletonPose skeleton_pose(const AnimatedSkeleton& skeleton, std::size_t frame);
struct SkeletonWorld {
  std::array<Vec3, kSkeletonJoints> position;
  std::array<Quat, kSkeletonJoints> rotation;  // each joint's frame in the world
};
void skeleton_world(const AnimatedSkeleton& layout, const SkeletonPose& pose, SkeletonWorld& out) noexcept;

}  // namespace fuzzygait::motion
