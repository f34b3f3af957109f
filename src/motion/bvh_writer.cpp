#include "fuzzygait/motion/bvh_writer.hpp"

#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"

namespace fuzzygait::motion {
namespace {

void append_format(std::string& out, const char* format, double a, double b, double c) {
  char buffer[128];
  const int n = std::snprintf(buffer, sizeof buffer, format, a == 0.0 ? 0.0 : a, b == 0.0 ? 0.0 : b,
                              c == 0.0 ? 0.0 : c);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

void write_joint(const AnimatedSkeleton& s, std::size_t j, int depth, std::string& out) {
  const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  const SkeletonJoint& joint = s.joints[j];
  out += indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n" + indent + "{\n";
  append_format(out, (indent + "  OFFSET %.6f %.6f %.6f\n").c_str(), joint.offset_m.x, joint.offset_m.y,
                joint.offset_m.z);
  out += indent + (joint.parent < 0
                       ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                       : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  for (std::size_t c = 0; c < s.joints.size(); ++c) {
    if (s.joints[c].parent == static_cast<int>(j)) write_joint(s, c, depth + 1, out);
  }
  if (joint.has_end_site) {
    out += indent + "  End Site\n" + indent + "  {\n";
    append_format(out, (indent + "    OFFSET %.6f %.6f %.6f\n").c_str(), joint.end_site_m.x,
                  joint.end_site_m.y, joint.end_site_m.z);
    out += indent + "  }\n";
  }
  out += indent + "}\n";
}

// BVH lists channels depth first, in the order the hierarchy is written.
void channel_order(const AnimatedSkeleton& s, std::size_t j, std::vector<std::size_t>& order) {
  order.push_back(j);
  for (std::size_t c = 0; c < s.joints.size(); ++c) {
    if (s.joints[c].parent == static_cast<int>(j)) channel_order(s, c, order);
  }
}

}  // namespace

std::string format_bvh(const AnimatedSkeleton& s) {
  std::string out = "HIERARCHY\n";
  write_joint(s, 0, 0, out);
  std::vector<std::size_t> order;
  channel_order(s, 0, order);
  char buffer[64];
  out += "MOTION\nFrames: " + std::to_string(s.frame_count()) + "\n";
  std::snprintf(buffer, sizeof buffer, "Frame Time: %.8f\n", 1.0 / s.fps);
  out += buffer;
  out.reserve(out.size() + s.frame_count() * order.size() * 30);
  for (std::size_t f = 0; f < s.frame_count(); ++f) {
    const Vec3 root = s.root_position_m[f];
    append_format(out, "%.6f %.6f %.6f", root.x, root.y, root.z);
    for (const std::size_t j : order) {
      // The angles themselves (not ones recovered from the matrix): a knee past 90 degrees does not fold
      // into an equivalent Euler triple.
      const EulerZxyDeg& e = s.zxy_deg(f, j);
      append_format(out, " %.6f %.6f %.6f", e.z, e.x, e.y);
    }
    out += '\n';
  }
  return out;
}

std::string format_bvh(const Clip& clip) {
  return format_bvh(build_animated_skeleton(clip));
}

std::string write_bvh(const std::filesystem::path& path, const Clip& clip) {
  return io::write_file_atomically(path, format_bvh(clip));
}

std::string write_bvh(const std::filesystem::path& path, const AnimatedSkeleton& skeleton) {
  return io::write_file_atomically(path, format_bvh(skeleton));
}

}  // namespace fuzzygait::motion
