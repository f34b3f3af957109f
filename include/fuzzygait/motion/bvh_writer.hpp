#pragma once
// motion.bvh: the skeleton3d.hpp humanoid (Hips, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, the Right
// ones, Spine, Neck, Head, shoulders and arms), Y up, the rest pose facing +Z and the Hips turning it to
// walk along +x (skeleton3d.hpp), lengths in metres (Blender's
// BVH import at scale 1 gives a life-size character). Hips has 6 channels (Xposition Yposition Zposition
// Zrotation Xrotation Yrotation), every other joint 3 (Zrotation Xrotation Yrotation), degrees.
#include <filesystem>
#include <string>

#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"

namespace fuzzygait::motion {

std::string format_bvh(const AnimatedSkeleton& skeleton);
std::string format_bvh(const Clip& clip);
// Empty on success, else a message naming the file and the reason.
std::string write_bvh(const std::filesystem::path& path, const Clip& clip);
std::string write_bvh(const std::filesystem::path& path, const AnimatedSkeleton& skeleton);

}  // namespace fuzzygait::motion
