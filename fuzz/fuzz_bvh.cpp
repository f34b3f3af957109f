// Fuzzes the BVH reader with limits small enough for a fuzzer's memory. Invariants: a failure has at
// least one diagnostic naming the file; an accepted clip is consistent (parents before children, channel
// indices inside a row, values for every frame) and its poses can be computed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"

namespace {

using namespace fuzzygait::motion;
using fuzzygait::fuzzing::require;

void check_clip(const BvhClip& clip, const BvhLimits& limits) {
  require(!clip.joints.empty() && clip.joints.size() <= limits.max_joints, "joint count outside the limits");
  require(clip.frame_count >= 1 && clip.frame_count <= limits.max_frames, "frame count outside the limits");
  require(clip.values.size() == clip.frame_count * clip.channel_count, "values do not match frames x channels");
  require(clip.frame_time_s > 0.0, "an accepted clip has no positive frame time");
  std::size_t channels = 0;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const auto& joint = clip.joints[j];
    require(joint.parent < static_cast<int>(j), "a joint comes before its parent");
    require(joint.channels.size() <= 6, "a joint has more than 6 channels");
    // Without channels (a joint may omit its CHANNELS line) first_channel is never read.
    if (!joint.channels.empty())
      require(joint.first_channel == channels, "a joint's first channel is not where the row has it");
    channels += joint.channels.size();
  }
  require(channels == clip.channel_count, "channel count differs from the joints' channels");
  BvhPose pose;
  bvh_rest_pose(clip, pose);
  bvh_pose(clip, 0, pose);
  bvh_pose(clip, clip.frame_count - 1, pose);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  BvhLimits limits;
  limits.max_frames = 100000;
  limits.max_depth = 64;
  limits.max_joints = 512;
  limits.max_line_length = 65536;
  const auto clip = parse_bvh(text, "fuzz.bvh", limits);
  if (!clip) {
    require(!clip.errors().empty(), "a rejected BVH has no diagnostic");
    for (const auto& d : clip.errors()) require(d.file == "fuzz.bvh", "a diagnostic does not name the file");
    return 0;
  }
  check_clip(*clip, limits);
  return 0;
}
