// The 3D body through the C API: the skeleton's names and rest offsets, and 3D poses of characters and
// crowds.
#include <cstring>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "handles.hpp"

namespace fuzzygait::capi {
namespace {

static_assert(FG_JOINTS_3D == motion::kSkeletonJoints, "the header's joint count is the skeleton's");
static_assert(FG_POINTS_3D == motion::kBodyPoints3d, "the header's point count is motion3d.csv's");

// Names and parents do not depend on the body: any body's layout gives them.
const motion::AnimatedSkeleton& any_layout() {
  static const motion::AnimatedSkeleton layout = motion::skeleton_layout(body::from_height(1.75));
  return layout;
}

}  // namespace

void fill_pose_3d(double time_s, const double* rotations, const double* root, const double* points,
                  std::uint8_t contacts, fg_pose3d& out) {
  out.time_s = time_s;
  out.root = {root[0], root[1], root[2]};
  for (std::size_t j = 0; j < FG_JOINTS_3D; ++j, rotations += 4)
    out.rotation[j] = {rotations[0], rotations[1], rotations[2], rotations[3]};
  for (std::size_t p = 0; p < FG_POINTS_3D; ++p, points += 3) out.points[p] = {points[0], points[1], points[2]};
  out.left_contact = (contacts & gait::kLeftContact) ? 1 : 0;
  out.right_contact = (contacts & gait::kRightContact) ? 1 : 0;
}

void fill_rest_offsets(const motion::AnimatedSkeleton& skeleton, fg_vec3* out) {
  for (std::size_t j = 0; j < FG_JOINTS_3D; ++j) {
    const motion::Vec3 o = skeleton.joints[j].offset_m;
    out[j] = {o.x, o.y, o.z};
  }
}

}  // namespace fuzzygait::capi

extern "C" {

const char* fg_joint_name_3d(size_t joint) {
  using namespace fuzzygait;
  return joint < FG_JOINTS_3D ? capi::any_layout().joints[joint].name.c_str() : nullptr;
}

int fg_joint_parent_3d(size_t joint) {
  using namespace fuzzygait;
  return joint < FG_JOINTS_3D ? capi::any_layout().joints[joint].parent : -1;
}

const char* fg_point_name_3d(size_t point) {
  return point < FG_POINTS_3D ? fuzzygait::motion::body_point_names_3d()[point] : nullptr;
}

fg_status fg_character_pose_3d(const fg_character* character, fg_pose3d* out_pose) {
  using namespace fuzzygait;
  if (!character || !out_pose) return FG_INVALID_ARGUMENT;
  const motion::SkeletonPose& pose = character->pose3d;
  double rotations[FG_JOINTS_3D * 4];
  for (std::size_t j = 0; j < FG_JOINTS_3D; ++j) {
    const motion::Quat& q = pose.local[j];
    const double xyzw[4] = {q.x, q.y, q.z, q.w};
    std::memcpy(&rotations[4 * j], xyzw, sizeof xyzw);
  }
  const double root[3] = {pose.root_m.x, pose.root_m.y, pose.root_m.z};
  motion::SkeletonWorld world;
  motion::skeleton_world(character->body3d.skeleton(), pose, world);
  double points[FG_POINTS_3D * 3];
  std::size_t k = 0;
  for (const motion::Vec3& p : motion::body_points_3d(character->body3d.skeleton(), world)) {
    points[k++] = p.x;
    points[k++] = p.y;
    points[k++] = p.z;
  }
  std::uint8_t contacts = 0;
  for (std::size_t side = 0; side < 2; ++side)
    if (character->state.legs[side].phase != gait::LegPhase::kSwing)
      contacts = static_cast<std::uint8_t>(contacts | (side == 0 ? gait::kLeftContact : gait::kRightContact));
  capi::fill_pose_3d(character->until_s, rotations, root, points, contacts, *out_pose);
  return FG_OK;
}

fg_status fg_character_rest_offsets_3d(const fg_character* character, fg_vec3* out_offsets) {
  if (!character || !out_offsets) return FG_INVALID_ARGUMENT;
  fuzzygait::capi::fill_rest_offsets(character->body3d.skeleton(), out_offsets);
  return FG_OK;
}

const double* fg_crowd_rotations_3d(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->rotations_3d().empty() ? crowd->crowd->rotations_3d().data() : nullptr;
}

const double* fg_crowd_roots_3d_m(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->roots_3d_m().empty() ? crowd->crowd->roots_3d_m().data() : nullptr;
}

const double* fg_crowd_positions_3d_m(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->positions_3d_m().empty() ? crowd->crowd->positions_3d_m().data() : nullptr;
}

fg_status fg_crowd_pose_3d(const fg_crowd* crowd, size_t character, fg_pose3d* out_pose) {
  using namespace fuzzygait;
  if (!crowd || !out_pose || character >= crowd->crowd->size() || !crowd->crowd->body3d()) return FG_INVALID_ARGUMENT;
  const gait::Crowd& c = *crowd->crowd;
  capi::fill_pose_3d(c.time_s(), &c.rotations_3d()[character * FG_JOINTS_3D * 4], &c.roots_3d_m()[character * 3],
                     &c.positions_3d_m()[character * FG_POINTS_3D * 3], c.contacts()[character], *out_pose);
  return FG_OK;
}

fg_status fg_crowd_rest_offsets_3d(const fg_crowd* crowd, size_t character, fg_vec3* out_offsets) {
  if (!crowd || !out_offsets || character >= crowd->crowd->size()) return FG_INVALID_ARGUMENT;
  const auto& c = *crowd->crowd;
  if (c.body3d()) {
    fuzzygait::capi::fill_rest_offsets(c.skeleton_3d(character), out_offsets);
  } else {
    fuzzygait::capi::fill_rest_offsets(fuzzygait::motion::skeleton_layout(c.gait_of(character).body()), out_offsets);
  }
  return FG_OK;
}

}  // extern "C"
