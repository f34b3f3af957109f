#pragma once
// A walk as the files of DESIGN.md describe it: one pose per frame, joint angles (degrees, clinical
// conventions) and world positions of every leg point. The gait layer produces it, the writers and the
// metrics read it, the BVH importer fills it from a capture.
#include <array>
#include <vector>

#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/math/vec2.hpp"

namespace fuzzygait::motion {

enum Side : int { kLeft = 0, kRight = 1 };

struct LegFrame {
  double hip_deg = 0.0;    // flexion +, thigh forward of the trunk axis
  double knee_deg = 0.0;   // flexion +, 0 = straight
  double ankle_deg = 0.0;  // dorsiflexion +, 0 = sole perpendicular to the shank
  double ball_deg = 0.0;   // extension +, toes bent up
  Vec2 hip, knee, ankle, heel, ball, toe;  // world metres
  bool contact = false;    // the foot supports the body
  // The inclination of the ground the foot stands on or, in the air, the ground of its next footstep
  // (radians, + uphill): what the 3D body turns the foot within. Not in motion.csv (0 when read back).
  double ground_angle_rad = 0.0;
};

struct Frame {
  double time_s = 0.0;
  Vec2 root;                    // hip joint centre
  double trunk_pitch_deg = 0.0; // forward +
  std::array<LegFrame, 2> legs; // [kLeft], [kRight]
};

struct Clip {
  double fps = 60.0;
  body::SegmentLengths body;
  std::vector<Frame> frames;
};

}  // namespace fuzzygait::motion
