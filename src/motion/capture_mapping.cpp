// Which BVH joint plays which role of the sagittal rig, by name.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "fuzzygait/motion/capture_extraction.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::array<const char*, kCaptureRoleCount> kRoleNames = {
    "hips",      "trunk",     "left_hip",   "left_knee",   "left_ankle",
    "left_ball", "right_hip", "right_knee", "right_ankle", "right_ball"};

// Lower case, letters and digits only, without a namespace prefix ("mixamorig:") or a Biped "bip01".
std::string normalized(std::string_view name) {
  const auto colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (const char* prefix : {"bip001", "bip01"}) {
    if (out.rfind(prefix, 0) == 0) out.erase(0, std::string_view(prefix).size());
  }
  return out;
}

// Names per leg role with "#" for the side: "left" / "l" before, or "l" / "left" after the segment name.
struct RoleNames {
  CaptureRole left, right;
  std::vector<const char*> segments;  // e.g. "upleg", "thigh"
};

const std::vector<RoleNames>& leg_role_names() {
  static const std::vector<RoleNames> kNames = {
      {CaptureRole::kLeftHip, CaptureRole::kRightHip, {"upleg", "thigh", "femur", "hip", "upperleg"}},
      {CaptureRole::kLeftKnee, CaptureRole::kRightKnee, {"leg", "knee", "shin", "tibia", "calf", "lowerleg"}},
      {CaptureRole::kLeftAnkle, CaptureRole::kRightAnkle, {"foot", "ankle"}},
      {CaptureRole::kLeftBall, CaptureRole::kRightBall, {"toebase", "toes", "toe", "toe0", "ball"}},
  };
  return kNames;
}

bool names_side_segment(const std::string& name, const char* side_long, const char* side_short,
                        const char* segment) {
  const std::string seg = segment;
  for (const std::string& candidate :
       {side_long + seg, side_short + seg, seg + side_long, seg + side_short}) {
    if (name == candidate) return true;
  }
  return false;
}

// The first joint whose normalized name is in `names`, in hierarchy order.
int first_named(const BvhClip& bvh, const std::vector<std::string>& names) {
  for (const std::string& wanted : names) {
    for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
      if (normalized(bvh.joints[j].name) == wanted) return static_cast<int>(j);
    }
  }
  return -1;
}

void map_by_name(const BvhClip& bvh, CaptureJointMap& map) {
  map.joint.fill(-1);
  map.joint[static_cast<std::size_t>(CaptureRole::kHips)] = bvh.joints.empty() ? -1 : 0;  // the root
  // The top of the trunk: the neck, else the head, else the highest spine joint.
  map.joint[static_cast<std::size_t>(CaptureRole::kTrunkTop)] = first_named(
      bvh, {"neck", "neck1", "head", "upperchest", "chest", "spine3", "spine2", "spine1", "spine"});
  for (const RoleNames& role : leg_role_names()) {
    for (int side = 0; side < 2; ++side) {
      const char* side_long = side == kLeft ? "left" : "right";
      const char* side_short = side == kLeft ? "l" : "r";
      int found = -1;
      for (const char* segment : role.segments) {
        for (std::size_t j = 0; found < 0 && j < bvh.joints.size(); ++j) {
          if (names_side_segment(normalized(bvh.joints[j].name), side_long, side_short, segment))
            found = static_cast<int>(j);
        }
        if (found >= 0) break;
      }
      map.joint[static_cast<std::size_t>(side == kLeft ? role.left : role.right)] = found;
    }
  }
}

std::string joint_list(const BvhClip& bvh) {
  std::string list;
  for (std::size_t j = 0; j < bvh.joints.size() && j < 40; ++j) list += (j ? ", " : "") + bvh.joints[j].name;
  return bvh.joints.size() > 40 ? list + ", ..." : list;
}

}  // namespace

const char* role_name(CaptureRole role) {
  return kRoleNames[static_cast<std::size_t>(role)];
}

Result<CaptureJointMap> map_capture_joints(
    const BvhClip& bvh, const std::vector<std::pair<std::string, std::string>>& overrides) {
  CaptureJointMap map;
  map_by_name(bvh, map);
  Diagnostics errors;
  for (const auto& [role, joint] : overrides) {
    const auto it = std::find(kRoleNames.begin(), kRoleNames.end(), role);
    if (it == kRoleNames.end()) {
      errors.push_back(
          {"", 0, 0,
           "mapping: unknown role '" + role +
               "' (expected one of hips, trunk, left_hip, "
               "left_knee, left_ankle, left_ball, right_hip, right_knee, right_ankle, right_ball)"});
      continue;
    }
    const int index = bvh.find(joint);
    if (index < 0) {
      errors.push_back(
          {"", 0, 0, "mapping: " + role + "=" + joint + ": no joint named '" + joint + "' in the file"});
      continue;
    }
    map.joint[static_cast<std::size_t>(it - kRoleNames.begin())] = index;
  }
  for (std::size_t r = 0; r < kCaptureRoleCount; ++r) {
    if (map.joint[r] < 0) {
      errors.push_back({"", 0, 0,
                        std::string("no joint found for the role '") + kRoleNames[r] +
                            "' (map one with --map " + kRoleNames[r] +
                            "=JOINT); joints: " + joint_list(bvh)});
    }
  }
  if (!errors.empty()) return errors;
  return map;
}

double guess_unit_m(double leg_length_file_units) {
  constexpr double kTypicalLegM = 0.85;
  double best = 1.0;
  double best_error = INFINITY;
  for (const double unit : {1.0, 0.01, 0.001, 0.0254, 0.056444}) {
    const double error = std::abs(std::log(leg_length_file_units * unit / kTypicalLegM));
    if (error < best_error) {
      best_error = error;
      best = unit;
    }
  }
  return best;
}

}  // namespace fuzzygait::motion
