#include "fuzzygait/motion/motion3d_csv.hpp"

#include <cassert>
#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::array<const char*, kBodyPoints3d> kNames = {
    "pelvis", "L_hip",   "L_knee",     "L_ankle",  "L_heel",   "L_ball",     "L_toe",    "R_hip",
    "R_knee", "R_ankle", "R_heel",     "R_ball",   "R_toe",    "chest",      "neck",     "head",
    "L_shoulder", "L_elbow", "L_wrist", "R_shoulder", "R_elbow", "R_wrist"};

}  // namespace

std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& s, const SkeletonWorld& world) noexcept {
  const SkeletonIndices& ids = s.ids;
  const auto at = [&world](int j) { return world.position[static_cast<std::size_t>(j)]; };
  const auto turned = [&world](int j, Vec3 v) { return rotate(world.rotation[static_cast<std::size_t>(j)], v); };
  const auto end_of = [&](int j) { return at(j) + turned(j, s.joints[static_cast<std::size_t>(j)].end_site_m); };
  std::array<Vec3, kBodyPoints3d> p{};
  p[0] = at(ids.hips);
  for (int side = 0; side < 2; ++side) {
    const std::size_t b = 1 + 6 * static_cast<std::size_t>(side);
    p[b] = at(ids.up_leg[side]);
    p[b + 1] = at(ids.leg[side]);
    p[b + 2] = at(ids.foot[side]);
    p[b + 3] = at(ids.foot[side]) + turned(ids.foot[side], s.heel_from_foot_m);
    p[b + 4] = at(ids.toe[side]);
    p[b + 5] = end_of(ids.toe[side]);
  }
  p[13] = (at(ids.spine) + at(ids.neck)) * 0.5;
  p[14] = at(ids.neck);
  p[15] = (at(ids.head) + end_of(ids.head)) * 0.5;
  for (int side = 0; side < 2; ++side) {
    const std::size_t b = 16 + 3 * static_cast<std::size_t>(side);
    p[b] = at(ids.arm[side]);
    p[b + 1] = at(ids.fore_arm[side]);
    p[b + 2] = at(ids.hand[side]);
  }
  return p;
}

namespace {

void append_number(std::string& out, double value, int decimals) {
  char buffer[48];
  const int n = std::snprintf(buffer, sizeof buffer, ",%.*f", decimals, value == 0.0 ? 0.0 : value);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

const std::array<const char*, kBodyPoints3d>& body_point_names_3d() {
  return kNames;
}

std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& skeleton, std::size_t frame) {
  SkeletonWorld world;
  skeleton_world(skeleton, skeleton_pose(skeleton, frame), world);
  return body_points_3d(skeleton, world);
}

std::string motion3d_csv_header() {
  std::string out = "frame,time_s";
  for (const char* name : kNames)
    for (const char* axis : {"_x", "_y", "_z"}) out.append(",").append(name).append(axis);
  return out + ",L_contact,R_contact";
}

std::string format_motion3d_csv(const Clip& clip) {
  return format_motion3d_csv(clip, build_animated_skeleton(clip));
}

std::string format_motion3d_csv(const Clip& clip, const AnimatedSkeleton& skeleton) {
  assert(skeleton.frame_count() == clip.frames.size());
  std::string out = motion3d_csv_header() + "\n";
  out.reserve(out.size() + clip.frames.size() * (kBodyPoints3d * 3 * 11 + 32));
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    out += std::to_string(f);
    append_number(out, clip.frames[f].time_s, 6);
    for (const Vec3& p : body_points_3d(skeleton, f)) {
      append_number(out, p.x, 6);
      append_number(out, p.y, 6);
      append_number(out, p.z, 6);
    }
    for (const LegFrame& leg : clip.frames[f].legs) out += leg.contact ? ",1" : ",0";
    out += '\n';
  }
  return out;
}

std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip) {
  return io::write_file_atomically(path, format_motion3d_csv(clip));
}

std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip, const AnimatedSkeleton& skeleton) {
  return io::write_file_atomically(path, format_motion3d_csv(clip, skeleton));
}

}  // namespace fuzzygait::motion
