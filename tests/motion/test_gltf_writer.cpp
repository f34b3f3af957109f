#include <gtest/gtest.h>
// The same configuration as the writer, which compiles tinygltf (no image support).
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "fuzzygait/motion/gltf_writer.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"
#include "render/synthetic_walk.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::motion {
namespace {

namespace fs = std::filesystem;

struct V3 {
  double x, y, z;
};

// A loaded file and what the tests ask of it: the value of one channel at one keyframe.
class LoadedGltf {
 public:
  explicit LoadedGltf(const std::string& bytes) {
    tinygltf::TinyGLTF loader;
    ok_ = loader.LoadBinaryFromMemory(&model_, &error_, &warning_, reinterpret_cast<const unsigned char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()));
  }
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  const tinygltf::Model& model() const { return model_; }

  int node(std::string_view name) const {
    for (std::size_t i = 0; i < model_.nodes.size(); ++i)
      if (model_.nodes[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int parent(int node_index) const {
    for (std::size_t i = 0; i < model_.nodes.size(); ++i)
      for (int child : model_.nodes[i].children)
        if (child == node_index) return static_cast<int>(i);
    return -1;
  }
  std::vector<float> channel_value(int node_index, const std::string& path, std::size_t key) const {
    for (const auto& channel : model_.animations.at(0).channels) {
      if (channel.target_node != node_index || channel.target_path != path) continue;
      const auto& accessor = model_.accessors[model_.animations[0].samplers[channel.sampler].output];
      const std::size_t width = path == "rotation" ? 4 : 3;
      return floats(accessor, key * width, width);
    }
    return {};
  }
  std::vector<float> floats(const tinygltf::Accessor& accessor, std::size_t first, std::size_t count) const {
    const auto& view = model_.bufferViews[accessor.bufferView];
    const unsigned char* data = model_.buffers[view.buffer].data.data() + view.byteOffset + accessor.byteOffset;
    std::vector<float> values(count);
    std::memcpy(values.data(), data + first * sizeof(float), count * sizeof(float));
    return values;
  }

  // The world position of a joint at keyframe `key`: translations and rotations about X composed upward.
  V3 world_position(int node_index, std::size_t key) const {
    V3 p{0, 0, 0};
    for (int n = node_index; n >= 0; n = parent(n)) {
      const auto& node = model_.nodes[n];
      std::vector<double> t = node.translation;
      const auto animated_t = channel_value(n, "translation", key);
      if (!animated_t.empty()) t.assign(animated_t.begin(), animated_t.end());
      std::vector<double> q = node.rotation;
      const auto animated_q = channel_value(n, "rotation", key);
      if (!animated_q.empty()) q.assign(animated_q.begin(), animated_q.end());
      // p rotated by the unit quaternion (x, y, z, w): p + 2 w (u x p) + 2 u x (u x p), u = (x, y, z).
      const V3 u{q[0], q[1], q[2]};
      const auto cross = [](V3 a, V3 b) { return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; };
      const V3 c1 = cross(u, p), c2 = cross(u, c1);
      const V3 rotated{p.x + 2 * (q[3] * c1.x + c2.x), p.y + 2 * (q[3] * c1.y + c2.y), p.z + 2 * (q[3] * c1.z + c2.z)};
      p = {rotated.x + t[0], rotated.y + t[1], rotated.z + t[2]};
    }
    return p;
  }

 private:
  tinygltf::Model model_;
  std::string error_, warning_;
  bool ok_ = false;
};

TEST(GltfWriter, HumanoidSkeletonWithTheBvhJointNames) {
  const auto clip = testing::synthetic_walk(1.0);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok()) << file.error();
  const auto skeleton = build_animated_skeleton(clip);
  for (const auto& joint : skeleton.joints) EXPECT_GE(file.node(joint.name), 0) << joint.name;
  for (const char* name : {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightToeBase", "Spine", "Head",
                           "LeftArm", "RightForeArm"})
    EXPECT_GE(file.node(name), 0) << name;
  EXPECT_EQ(file.parent(file.node("LeftLeg")), file.node("LeftUpLeg"));
  EXPECT_EQ(file.parent(file.node("RightToeBase")), file.node("RightFoot"));
  EXPECT_EQ(file.parent(file.node("Hips")), -1);
  ASSERT_EQ(file.model().skins.size(), 1u);
  EXPECT_EQ(file.model().skins[0].joints.size(), skeleton.joints.size());
  ASSERT_EQ(file.model().animations.size(), 1u);
  const auto& times = file.model().accessors[file.model().animations[0].samplers[0].input];
  EXPECT_EQ(times.count, clip.frames.size());
  EXPECT_NEAR(times.maxValues.at(0), clip.frames.back().time_s, 1e-6);
}

TEST(GltfWriter, RotationsAreTheBvhSkeletons) {
  const auto clip = testing::synthetic_walk(0.5);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok());
  const auto skeleton = build_animated_skeleton(clip);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const int node = file.node(skeleton.joints[j].name);
    for (std::size_t key = 0; key < clip.frames.size(); key += 6) {
      auto q = file.channel_value(node, "rotation", key);
      if (q.empty()) q.assign(file.model().nodes[node].rotation.begin(), file.model().nodes[node].rotation.end());
      const Quat& expected = skeleton.rotation(key, j);
      EXPECT_NEAR(q[0], expected.x, 1e-6);
      EXPECT_NEAR(q[3], expected.w, 1e-6);
    }
  }
}

// Every joint below the Hips turns about its lateral axis only; the Hips turn the rest pose (facing +Z) to
// face +x, then pitch with the trunk: q = Ry(90) Rx(pitch).
TEST(GltfWriter, EveryRotationIsAboutTheLateralAxisBelowTheHeading) {
  const auto clip = testing::synthetic_walk(0.5);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok());
  const double h = std::sqrt(0.5);
  for (std::size_t key = 0; key < clip.frames.size(); key += 3) {
    auto q = file.channel_value(file.node("Hips"), "rotation", key);
    if (q.empty()) q.assign(file.model().nodes[file.node("Hips")].rotation.begin(), file.model().nodes[file.node("Hips")].rotation.end());
    const double half = 0.5 * degrees_to_radians(clip.frames[key].trunk_pitch_deg);
    // (h, 0, h, 0) * (cos, sin, 0, 0) as (w, x, y, z): w = h cos, x = h sin, y = h cos, z = -h sin.
    EXPECT_NEAR(q[0], h * std::sin(half), 1e-6);
    EXPECT_NEAR(q[1], h * std::cos(half), 1e-6);
    EXPECT_NEAR(q[2], -h * std::sin(half), 1e-6);
    EXPECT_NEAR(q[3], h * std::cos(half), 1e-6);
  }
  for (const auto& channel : file.model().animations[0].channels) {
    if (channel.target_path != "rotation" || channel.target_node == file.node("Hips")) continue;
    const auto& accessor = file.model().accessors[file.model().animations[0].samplers[channel.sampler].output];
    const auto q = file.floats(accessor, 0, accessor.count * 4);
    for (std::size_t i = 0; i < q.size(); i += 4) {
      EXPECT_EQ(q[i + 1], 0.0f);
      EXPECT_EQ(q[i + 2], 0.0f);
      EXPECT_NEAR(q[i] * q[i] + q[i + 3] * q[i + 3], 1.0, 1e-6);
    }
  }
}

TEST(GltfWriter, KneeRotationIsTheClipsKneeAngle) {
  const auto clip = testing::synthetic_walk(1.0);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok());
  for (std::size_t key = 0; key < clip.frames.size(); key += 7) {
    for (auto [side, name] : {std::pair{kLeft, "LeftLeg"}, std::pair{kRight, "RightLeg"}}) {
      const auto q = file.channel_value(file.node(name), "rotation", key);
      ASSERT_EQ(q.size(), 4u);
      EXPECT_NEAR(radians_to_degrees(2 * std::atan2(q[0], q[3])), clip.frames[key].legs[side].knee_deg, 1e-4);
    }
  }
}

TEST(GltfWriter, AnimatedJointsLandOnTheClipsPoints) {
  const auto clip = testing::synthetic_walk(1.0);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok());
  for (std::size_t key = 0; key < clip.frames.size(); key += 5) {
    const auto& frame = clip.frames[key];
    for (int side : {kLeft, kRight}) {
      const std::string prefix = side == kLeft ? "Left" : "Right";
      const auto& leg = frame.legs[side];
      for (auto [joint, point] : {std::pair{"Leg", leg.knee}, std::pair{"Foot", leg.ankle}, std::pair{"ToeBase", leg.ball}}) {
        const V3 p = file.world_position(file.node(prefix + joint), key);
        EXPECT_NEAR(p.x, point.x, 2e-5) << prefix << joint << " frame " << key;  // forward is +x
        EXPECT_NEAR(p.y, point.y, 2e-5) << prefix << joint << " frame " << key;
        EXPECT_EQ(p.z < 0, side == kLeft);  // the character's right is +z
      }
    }
  }
}

TEST(GltfWriter, MeshIsSkinnedAndBoundedAroundTheBody) {
  const auto clip = testing::synthetic_walk(0.2);
  const LoadedGltf file(format_glb(clip));
  ASSERT_TRUE(file.ok());
  ASSERT_EQ(file.model().meshes.size(), 1u);
  ASSERT_EQ(file.model().meshes[0].primitives.size(), 3u);
  const int mesh_node = file.node("humanoid_mesh");
  ASSERT_GE(mesh_node, 0);
  EXPECT_EQ(file.model().nodes[mesh_node].skin, 0);
  const auto& position = file.model().accessors[file.model().meshes[0].primitives[0].attributes.at("POSITION")];
  // The trunk group reaches from below the hip to the top of the head (about 1.75 m for the default body).
  EXPECT_LT(position.minValues[1], clip.body.leg_length_m());
  EXPECT_GT(position.maxValues[1], 1.6);
  EXPECT_FALSE(LoadedGltf(format_glb(clip, {.meshes = false})).model().meshes.size());
}

TEST(GltfWriter, WritesGlbAndEmbeddedGltfFiles) {
  const auto clip = testing::synthetic_walk(0.3);
  const auto dir = fs::temp_directory_path() / "fuzzygait_test_gltf";
  ASSERT_EQ(write_gltf(dir / "motion.glb", clip), "");
  EXPECT_EQ(testing::read_text(dir / "motion.glb").substr(0, 4), "glTF");
  ASSERT_EQ(write_gltf(dir / "motion.gltf", clip), "");
  const std::string json = testing::read_text(dir / "motion.gltf");
  EXPECT_NE(json.find("\"LeftToeBase\""), std::string::npos);
  EXPECT_NE(json.find("data:application/octet-stream;base64,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(GltfWriter, RefusesAnEmptyClipAndOtherExtensions) {
  EXPECT_NE(write_gltf(fs::temp_directory_path() / "x.glb", Clip{}).find("no frames"), std::string::npos);
  EXPECT_NE(write_gltf("x.fbx", testing::synthetic_walk(0.1)).find("expected a .glb or .gltf"), std::string::npos);
  EXPECT_EQ(format_glb(Clip{}), "");
}

TEST(ArmSwing, OppositeToTheLegOfItsSide) {
  EXPECT_GT(arm_swing(-15).shoulder_flexion_deg, 0);
  EXPECT_LT(arm_swing(25).shoulder_flexion_deg, 0);
  EXPECT_GT(arm_swing(-15).elbow_flexion_deg, arm_swing(25).elbow_flexion_deg);
}

}  // namespace
}  // namespace fuzzygait::motion
