#pragma once
// From a 3D capture (BVH) to the sagittal rig: the joints that play each role found by name (the naming
// schemes of CMU, Mixamo, SNU, 3ds Max Biped and the usual left/right variants, or a mapping override),
// the length unit guessed from the leg length (or given), foot contacts from kinematics, the plane of
// progression per stride, and the joint angles in the rig's conventions with the rest pose's angles
// subtracted (a capture's neutral offsets), so a standing pose reads about 0.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/gait_events.hpp"

namespace fuzzygait::motion {

// The roles the extraction needs, by the names a mapping override uses.
enum class CaptureRole {
  kHips,
  kTrunkTop,
  kLeftHip,
  kLeftKnee,
  kLeftAnkle,
  kLeftBall,
  kRightHip,
  kRightKnee,
  kRightAnkle,
  kRightBall
};
constexpr std::size_t kCaptureRoleCount = 10;
const char* role_name(CaptureRole role);  // "hips", "trunk", "left_hip", ..., "right_ball"

struct CaptureJointMap {
  std::array<int, kCaptureRoleCount> joint{};  // BVH joint index per role
  int operator[](CaptureRole role) const { return joint[static_cast<std::size_t>(role)]; }
};

// Finds each role's joint. `overrides` are (role name, joint name) pairs that win over the naming rules.
// Every role that cannot be found, and every bad override, is reported.
Result<CaptureJointMap> map_capture_joints(
    const BvhClip& bvh, const std::vector<std::pair<std::string, std::string>>& overrides = {});

struct CaptureSettings {
  double unit_m = 0.0;  // metres per file unit; 0 = guess from the leg length
  std::vector<std::pair<std::string, std::string>> mapping;  // role name -> joint name overrides
  ContactDetection contacts;
};

struct CaptureExtraction {
  // x forward in the plane of progression (0 at the first frame's root), y up from the floor (the median
  // height of the supporting foot's lowest point), metres; body = the actor's measurements.
  Clip clip;
  double unit_m = 1.0;   // the unit used
  double floor_m = 0.0;  // the capture's floor height, subtracted from every y
  CaptureJointMap map;
  std::vector<double> heading_deg;  // per frame: the plane of progression's direction, about +Y from +Z
};

// The actor's measurements from the rest pose (metres): thigh and shank from the joint offsets, the foot
// from the ankle-to-ball offset (the ball joint taken to lie on the sole; the heel half the ball's
// distance behind the ankle, as in the body layer's anthropometry), toes from the end site when it has
// a length, else half the ankle-to-ball distance.
Result<CaptureExtraction> extract_sagittal(const BvhClip& bvh, const CaptureSettings& settings = {});

// Candidate units (m, cm, mm, inch, CMU's 0.056444 m) and the one giving a leg length nearest 0.85 m.
double guess_unit_m(double leg_length_file_units);

}  // namespace fuzzygait::motion
