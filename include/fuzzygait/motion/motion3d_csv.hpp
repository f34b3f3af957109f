#pragma once
// motion3d.csv (DESIGN.md, "Beyond the sagittal plane"): one header line, then one row per frame:
// frame,time_s, then {point}_x,{point}_y,{point}_z for every point of body_points_3d's list, then
// L_contact,R_contact. World metres in DESIGN.md's frame (x forward at the start, y up, z to the
// character's right), 6 decimals. The points are those of the skeleton motion.bvh and motion.glb carry,
// evaluated by forward kinematics, so a reader of either file finds the same positions; heel, ball and
// toe are points on the sole (its back-bottom, the ball, the toe tip), so a planted one lies on the
// ground.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"

namespace fuzzygait::motion {

inline constexpr std::size_t kBodyPoints3d = 22;
// pelvis, L_hip, L_knee, L_ankle, L_heel, L_ball, L_toe, R_..., chest, neck, head, L_shoulder, L_elbow,
// L_wrist, R_shoulder, R_elbow, R_wrist.
const std::array<const char*, kBodyPoints3d>& body_point_names_3d();

// The points at one frame of the skeleton, in body_point_names_3d's order. The chest is the middle of the
// spine between the Spine and Neck joints, the head the middle of the head segment.
std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& skeleton, std::size_t frame);
// The same points of one pose's joints in the world (skeleton_world), `skeleton` giving the layout.
std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& skeleton, const SkeletonWorld& world) noexcept;

// The header line without its line break.
std::string motion3d_csv_header();
// The clip's sagittal body (build_animated_skeleton), or the given one (gait::build_body3d's, frame for frame
// with the clip, whose contacts it writes).
std::string format_motion3d_csv(const Clip& clip);
std::string format_motion3d_csv(const Clip& clip, const AnimatedSkeleton& skeleton);
// Empty on success, else a message naming the file and the reason.
std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip);
std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip, const AnimatedSkeleton& skeleton);

// motion3d.csv as read back: the frames' times, points and contacts, nothing of the skeleton that made them.
struct Motion3d {
  std::vector<double> time_s;                           // per frame
  std::vector<std::array<Vec3, kBodyPoints3d>> points;  // per frame, body_point_names_3d() order
  std::vector<std::array<bool, 2>> contacts;            // per frame, [kLeft], [kRight] (L_contact, R_contact)
};

// The points motion3d.csv holds, as numbers (not rounded to the file's decimals): the skeleton frame for
// frame with the clip (gait::build_body3d's), the clip's times and contacts.
Motion3d motion3d_of(const Clip& clip, const AnimatedSkeleton& skeleton);

// Every malformed row is reported (file:line:column and what was expected): the header must be
// motion3d_csv_header() exactly, then at least one row of its 70 columns: frame numbers 0, 1, 2, ..., time
// increasing, finite coordinates within 1e6 m, contact flags 0 or 1.
Result<Motion3d> parse_motion3d_csv(std::string_view text, std::string_view file_name);
Result<Motion3d> read_motion3d_csv(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
