#pragma once
// The boxes that make the glTF character visible (private to the glTF writer): one per bone, in the bind
// pose (all rotations zero), every vertex skinned fully to its bone. Three groups so that left, right and
// trunk can be coloured.
#include <array>
#include <cstdint>
#include <vector>

#include "fuzzygait/motion/skeleton3d.hpp"

namespace fuzzygait::motion::gltf {

struct MeshGroup {
  std::vector<float> positions;  // xyz per vertex, bind pose, metres
  std::vector<float> normals;
  std::vector<std::uint16_t> joints;  // 4 per vertex (only the first is used)
  std::vector<float> weights;         // 4 per vertex: 1, 0, 0, 0
  std::vector<std::uint16_t> indices;
};

enum MeshGroupIndex { kTrunkGroup = 0, kLeftGroup = 1, kRightGroup = 2 };

// Where each joint is at rest, summed along the hierarchy from the root at `root` (the bind pose stands on
// the ground: the root a leg length up).
std::vector<Vec3> rest_positions(const std::vector<SkeletonJoint>& joints, Vec3 root);

std::array<MeshGroup, 3> humanoid_boxes(const AnimatedSkeleton& skeleton, const body::SegmentLengths& body);

}  // namespace fuzzygait::motion::gltf
