// motion.glb with tinygltf: the skeleton and meshes of gltf_skeleton / gltf_mesh, one animation.
#include "fuzzygait/motion/gltf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstring>
#include <sstream>

#include "fuzzygait/io/atomic_file.hpp"
#include "gltf_mesh.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"

// tinygltf's implementation is compiled here (header-only upstream); image support is not needed.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
#pragma GCC diagnostic pop

namespace fuzzygait::motion {

ArmSwing arm_swing(double same_side_hip_deg) {
  ArmSwing swing;
  swing.shoulder_flexion_deg = -0.5 * (same_side_hip_deg - 5.0);
  swing.elbow_flexion_deg = 15.0 + 0.4 * std::max(0.0, swing.shoulder_flexion_deg);
  return swing;
}

namespace {


// Appends raw values to the one buffer and makes a view and an accessor over them.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  template <typename T>
  int add(const std::vector<T>& values, int component_type, int type, int components, int target = 0) {
    auto& bytes = model_.buffers[0].data;
    while (bytes.size() % 4) bytes.push_back(0);  // every component type here is 2 or 4 bytes: 4 aligns all
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* raw = reinterpret_cast<const unsigned char*>(values.data());
    bytes.insert(bytes.end(), raw, raw + view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size() / static_cast<std::size_t>(components);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size() - 1);
  }

  // POSITION and animation inputs must state their bounds.
  void set_bounds(int accessor, const std::vector<float>& values, int components) {
    std::vector<double> lo(components, INFINITY), hi(components, -INFINITY);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto c = i % static_cast<std::size_t>(components);
      lo[c] = std::min(lo[c], static_cast<double>(values[i]));
      hi[c] = std::max(hi[c], static_cast<double>(values[i]));
    }
    model_.accessors[accessor].minValues = lo;
    model_.accessors[accessor].maxValues = hi;
  }

 private:
  tinygltf::Model& model_;
};

// skeleton3d's Quat is (w, x, y, z); glTF stores (x, y, z, w).
std::vector<double> gltf_rotation(const Quat& q) { return {q.x, q.y, q.z, q.w}; }

void add_skeleton_nodes(tinygltf::Model& model, const AnimatedSkeleton& skeleton) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const auto& joint = skeleton.joints[j];
    tinygltf::Node node;
    node.name = joint.name;
    const Vec3 t = joint.parent < 0 ? skeleton.root_position_m.front() : joint.offset_m;
    node.translation = {t.x, t.y, t.z};
    node.rotation = gltf_rotation(skeleton.rotation(0, j));
    model.nodes.push_back(node);
  }
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const int parent = skeleton.joints[j].parent;
    if (parent >= 0) model.nodes[static_cast<std::size_t>(parent)].children.push_back(static_cast<int>(j));
  }
}

void add_skin(tinygltf::Model& model, BufferBuilder& buffer, const AnimatedSkeleton& skeleton,
              const body::SegmentLengths& body) {
  // Rest rotations are all identity, so a joint's inverse bind matrix is a translation by minus its rest
  // position (the same bind pose as the mesh's, gltf_mesh.hpp).
  const auto rest = gltf::rest_positions(skeleton.joints, {0.0, body.leg_length_m(), 0.0});
  std::vector<float> matrices;
  for (const Vec3& p : rest) {
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, static_cast<float>(-p.x), static_cast<float>(-p.y),
                         static_cast<float>(-p.z), 1};
    matrices.insert(matrices.end(), m, m + 16);
  }
  tinygltf::Skin skin;
  skin.name = "humanoid";
  skin.skeleton = 0;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) skin.joints.push_back(static_cast<int>(j));
  skin.inverseBindMatrices = buffer.add(matrices, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 16);
  model.skins.push_back(skin);
}

void add_materials(tinygltf::Model& model) {
  const double colours[3][3] = {{0.55, 0.55, 0.6}, {0.12, 0.38, 0.75}, {0.85, 0.33, 0.10}};  // the plots' palette
  const char* names[3] = {"trunk", "left", "right"};
  for (int i = 0; i < 3; ++i) {
    tinygltf::Material material;
    material.name = names[i];
    material.pbrMetallicRoughness.baseColorFactor = {colours[i][0], colours[i][1], colours[i][2], 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(material);
  }
}

void add_mesh(tinygltf::Model& model, BufferBuilder& buffer, const AnimatedSkeleton& skeleton,
              const body::SegmentLengths& body) {
  add_materials(model);
  tinygltf::Mesh mesh;
  mesh.name = "humanoid_boxes";
  const auto groups = gltf::humanoid_boxes(skeleton, body);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& group = groups[g];
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = static_cast<int>(g);
    const int position = buffer.add(group.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3,
                                    TINYGLTF_TARGET_ARRAY_BUFFER);
    buffer.set_bounds(position, group.positions, 3);
    primitive.attributes["POSITION"] = position;
    primitive.attributes["NORMAL"] =
        buffer.add(group.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["JOINTS_0"] = buffer.add(group.joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                  TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.attributes["WEIGHTS_0"] =
        buffer.add(group.weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    primitive.indices = buffer.add(group.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 1,
                                   TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    mesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = "humanoid_mesh";
  node.mesh = 0;
  node.skin = 0;
  model.nodes.push_back(node);
}

void add_animation(tinygltf::Model& model, BufferBuilder& buffer, const Clip& clip, const AnimatedSkeleton& skeleton) {
  std::vector<float> times;
  std::vector<float> translations;
  std::vector<std::vector<float>> rotations(skeleton.joints.size());
  for (std::size_t f = 0; f < skeleton.frame_count(); ++f) {
    times.push_back(static_cast<float>(clip.frames[f].time_s - clip.frames.front().time_s));
    const Vec3 root = skeleton.root_position_m[f];
    translations.insert(translations.end(),
                        {static_cast<float>(root.x), static_cast<float>(root.y), static_cast<float>(root.z)});
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
      for (double q : gltf_rotation(skeleton.rotation(f, j))) rotations[j].push_back(static_cast<float>(q));
  }
  tinygltf::Animation animation;
  animation.name = "walk";
  const int input = buffer.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, 1);
  buffer.set_bounds(input, times, 1);
  auto add_channel = [&](int node, const char* path, int output) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  add_channel(0, "translation", buffer.add(translations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 3));
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    // Joints that never turn (spine, neck, head, shoulders, hands) keep their node rotation: no channel.
    bool moves = false;
    for (std::size_t i = 4; i < rotations[j].size() && !moves; ++i) moves = rotations[j][i] != rotations[j][i % 4];
    if (!moves) continue;
    add_channel(static_cast<int>(j), "rotation",
                buffer.add(rotations[j], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, 4));
  }
  model.animations.push_back(animation);
}

tinygltf::Model build_model(const Clip& clip, const GltfSettings& settings) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "fuzzygait";
  BufferBuilder buffer(model);
  const AnimatedSkeleton own = settings.skeleton ? AnimatedSkeleton{} : build_animated_skeleton(clip);
  const AnimatedSkeleton& skeleton = settings.skeleton ? *settings.skeleton : own;
  add_skeleton_nodes(model, skeleton);
  add_skin(model, buffer, skeleton, clip.body);
  tinygltf::Scene scene;
  scene.name = "walk";
  scene.nodes.push_back(0);  // Hips, the root of the hierarchy
  if (settings.meshes) {
    add_mesh(model, buffer, skeleton, clip.body);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  add_animation(model, buffer, clip, skeleton);
  model.buffers[0].name = "walk";
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

std::string serialize(tinygltf::Model& model, bool binary) {
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) return {};
  return out.str();
}

}  // namespace

std::string format_glb(const Clip& clip, const GltfSettings& settings) {
  if (clip.frames.empty()) return {};
  tinygltf::Model model = build_model(clip, settings);
  return serialize(model, true);
}

std::string write_gltf(const std::filesystem::path& path, const Clip& clip, const GltfSettings& settings) {
  if (clip.frames.empty()) return path.string() + ": the walk has no frames to export";
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".glb" && extension != ".gltf") return path.string() + ": expected a .glb or .gltf file name";
  tinygltf::Model model = build_model(clip, settings);
  const std::string bytes = serialize(model, extension == ".glb");
  if (bytes.empty()) return path.string() + ": tinygltf could not serialize the model";
  return io::write_file_atomically(path, bytes);
}

}  // namespace fuzzygait::motion
