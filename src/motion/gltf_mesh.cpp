#include "gltf_mesh.hpp"

#include <algorithm>

namespace fuzzygait::motion::gltf {
namespace {

struct Box {
  int joint;
  Vec3 min, max;  // in the joint's frame at rest (axis-aligned: rest rotations are all zero)
};

void add_box(MeshGroup& group, const Box& box, Vec3 joint_rest) {
  // Six faces, four vertices each so that every face has its own flat normal.
  static constexpr std::array<std::array<int, 3>, 6> kNormals{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                                               {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  static constexpr std::array<std::array<int, 2>, 4> kCorners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  for (const auto& n : kNormals) {
    const auto first = static_cast<std::uint16_t>(group.positions.size() / 3);
    // Corners at (+-1, +-1) in the face's two tangent axes u, v with u x v = n: counter-clockwise from outside.
    const int axis = n[0] != 0 ? 0 : n[1] != 0 ? 1 : 2;
    const int sign = n[axis];
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const auto& c : kCorners) {
      std::array<int, 3> s{};
      s[axis] = sign;
      s[u] = c[0] * sign;  // mirrored on the negative face so the winding stays outward
      s[v] = c[1];
      const Vec3 p{s[0] > 0 ? box.max.x : box.min.x, s[1] > 0 ? box.max.y : box.min.y,
                   s[2] > 0 ? box.max.z : box.min.z};
      const Vec3 world = joint_rest + p;
      group.positions.insert(group.positions.end(),
                             {static_cast<float>(world.x), static_cast<float>(world.y), static_cast<float>(world.z)});
      group.normals.insert(group.normals.end(),
                           {static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2])});
      group.joints.insert(group.joints.end(), {static_cast<std::uint16_t>(box.joint), 0, 0, 0});
      group.weights.insert(group.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
    }
    for (int i : {0, 1, 2, 0, 2, 3}) group.indices.push_back(static_cast<std::uint16_t>(first + i));
  }
}

// A box around the bone from the joint to `to` (its child's offset), `half` wide and deep.
Box bone_box(int joint, Vec3 to, double half) {
  return {joint, {std::min(0.0, to.x) - half, std::min(0.0, to.y) - half, std::min(0.0, to.z) - half},
          {std::max(0.0, to.x) + half, std::max(0.0, to.y) + half, std::max(0.0, to.z) + half}};
}

}  // namespace

std::vector<Vec3> rest_positions(const std::vector<SkeletonJoint>& joints, Vec3 root) {
  std::vector<Vec3> positions(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    positions[j] = parent < 0 ? root : positions[static_cast<std::size_t>(parent)] + joints[j].offset_m;
  }
  return positions;
}

std::array<MeshGroup, 3> humanoid_boxes(const AnimatedSkeleton& skeleton, const body::SegmentLengths& body) {
  const double h = body.leg_length_m() / 0.53;
  const auto rest = rest_positions(skeleton.joints, {0.0, body.leg_length_m(), 0.0});
  std::array<MeshGroup, 3> groups;
  auto joint = [&](const std::string& name) { return skeleton.find(name); };
  auto offset = [&](const std::string& name) { return skeleton.joints[static_cast<std::size_t>(joint(name))].offset_m; };
  auto add = [&](MeshGroupIndex group, const Box& box) {
    if (box.joint >= 0) add_box(groups[group], box, rest[static_cast<std::size_t>(box.joint)]);
  };
  add(kTrunkGroup, {joint("Hips"), {-0.08 * h, -0.02 * h, -0.05 * h}, {0.08 * h, 0.10 * h, 0.05 * h}});
  add(kTrunkGroup, {joint("Spine"), {-0.09 * h, 0.0, -0.055 * h}, {0.09 * h, 0.19 * h, 0.055 * h}});
  add(kTrunkGroup, bone_box(joint("Neck"), offset("Head"), 0.02 * h));
  add(kTrunkGroup, {joint("Head"), {-0.05 * h, 0.0, -0.055 * h}, {0.05 * h, 0.13 * h, 0.06 * h}});
  for (const std::string side : {"Left", "Right"}) {
    const auto group = side == "Left" ? kLeftGroup : kRightGroup;
    add(group, bone_box(joint(side + "Arm"), offset(side + "ForeArm"), 0.022 * h));
    add(group, bone_box(joint(side + "ForeArm"), offset(side + "Hand"), 0.018 * h));
    add(group, bone_box(joint(side + "Hand"), {0, -0.06 * h, 0}, 0.015 * h));
    add(group, bone_box(joint(side + "UpLeg"), offset(side + "Leg"), 0.035 * h));
    add(group, bone_box(joint(side + "Leg"), offset(side + "Foot"), 0.028 * h));
    // The foot from the heel to the ball along the sole, the toes from the ball to the tip.
    const double sole = -body.ankle_height_m;
    add(group, {joint(side + "Foot"), {-0.025 * h, sole, -body.heel_back_m}, {0.025 * h, 0.01, body.ball_forward_m}});
    add(group, {joint(side + "ToeBase"), {-0.025 * h, 0.0, 0.0}, {0.025 * h, 0.02, body.toe_m}});
  }
  return groups;
}

}  // namespace fuzzygait::motion::gltf
