#pragma once
// glTF 2.0 export of a walk (motion.glb): the skinned humanoid of skeleton3d.hpp (the BVH's skeleton: same
// joint names, offsets and rotations), its animation (one rotation per joint and frame, the hip
// translation), and one box per bone so the character is visible when opened. Axes: Y up, metres, the
// rest pose facing +Z with the character's left on +X (glTF's own conventions: +Z is a model's front), the
// Hips turning it to walk along +x (DESIGN.md's world, shared with motion3d.csv and ground.obj). Sagittal
// angles are rotations about X, so a joint's angle in the file is exactly the clip's.
#include <filesystem>
#include <string>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::motion {

struct AnimatedSkeleton;

struct GltfSettings {
  bool meshes = true;  // a box per bone, skinned to it
  // The body to write, frame for frame with the clip (gait::build_body3d's); null: the clip's sagittal body
  // (build_animated_skeleton). Not owned.
  const AnimatedSkeleton* skeleton = nullptr;
};

// The arm swing both the glTF skeleton and the renderer's stick figure use (the clip has no arms): the
// shoulder flexes opposite to the same side's hip, about half its excursion, the elbow a little more when
// the arm is forward. Degrees.
struct ArmSwing {
  double shoulder_flexion_deg = 0.0;
  double elbow_flexion_deg = 0.0;
};
ArmSwing arm_swing(double same_side_hip_deg);

// The file's bytes: binary glTF (GLB). Empty when the clip has no frames.
std::string format_glb(const Clip& clip, const GltfSettings& settings = {});
// .glb: binary; .gltf: JSON with the buffer embedded as a data URI. Empty on success, else the reason.
std::string write_gltf(const std::filesystem::path& path, const Clip& clip, const GltfSettings& settings = {});

}  // namespace fuzzygait::motion
