#pragma once
// BVH reader: any hierarchy, any channel order and count (0..6 per joint), names with spaces, and
// forward kinematics. What it accepts is bounded (BvhLimits) so that a hostile or broken file fails with
// a message instead of exhausting memory: a file claiming a billion frames is rejected before anything
// is allocated for them.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/math3d.hpp"

namespace fuzzygait::motion {

enum class BvhChannel : std::uint8_t {
  kXposition,
  kYposition,
  kZposition,
  kXrotation,
  kYrotation,
  kZrotation
};

struct BvhJoint {
  std::string name;
  int parent = -1;
  Vec3 offset;                       // file units
  std::vector<BvhChannel> channels;  // in the file's order
  std::size_t first_channel = 0;     // index of channels[0] in a frame row
  bool has_end_site = false;
  Vec3 end_site;  // file units
};

struct BvhClip {
  std::vector<BvhJoint> joints;  // parents before children
  std::size_t channel_count = 0;
  double frame_time_s = 0.0;
  std::size_t frame_count = 0;
  std::vector<double> values;  // frame-major: [frame * channel_count + channel]

  double fps() const { return 1.0 / frame_time_s; }
  const double* frame(std::size_t f) const { return values.data() + f * channel_count; }
  int find(std::string_view name) const;  // exact name; -1 when absent
};

struct BvhLimits {
  std::size_t max_frames = 10'000'000;
  std::size_t max_depth = 256;
  std::size_t max_joints = 4096;
  std::size_t max_line_length = 1 << 20;
};

Result<BvhClip> parse_bvh(std::string_view text, const std::string& file_name, const BvhLimits& limits = {});
Result<BvhClip> read_bvh(const std::filesystem::path& path, const BvhLimits& limits = {});

// Forward kinematics at one frame (rotations = 0 and no translation channels when `frame` is the rest
// pose, see below): joint origins and end sites in file units, and each joint's world rotation.
struct BvhPose {
  std::vector<Vec3> joint;     // per joint
  std::vector<Vec3> end_site;  // per joint; meaningful where has_end_site
  std::vector<Mat3> rotation;  // per joint, world
};
// Position channels give the joint's translation on their axes (replacing the offset there), as the
// capture tools that write an absolute root position expect; rotation channels compose in file order.
void bvh_pose(const BvhClip& clip, std::size_t frame, BvhPose& out);
// The hierarchy's rest pose: offsets only, no rotation.
void bvh_rest_pose(const BvhClip& clip, BvhPose& out);

}  // namespace fuzzygait::motion
