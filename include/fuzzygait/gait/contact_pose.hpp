#pragma once
// The pose of both legs at the instant the swinging foot lands: the closed chain trailing ball -> pelvis
// -> leading landing point. Planned once per step, it is the goal the stance leg rolls toward (so the
// pelvis arrives where the landing needs it) and the goal the swing leg reaches for (so the foot lands on
// its footstep). The pelvis sits between the feet (style contact_split) as high as both legs reach with
// their knees at the style's contact flexion; the trailing heel rises only as much as the reach needs.
#include <cstdint>

#include "fuzzygait/body/joint_limits.hpp"
#include "fuzzygait/body/kinematics.hpp"
#include "fuzzygait/gait/footstep_planner.hpp"
#include "fuzzygait/gait/style.hpp"

namespace fuzzygait::gait {

struct ContactPose {
  Vec2 hip;                      // hip joint centre
  body::LegAngles lead, trail;   // radians
  double lead_sole_pitch = 0.0;  // world pitch of each sole, radians (toes up +)
  double trail_sole_pitch = 0.0;
  bool reachable = true;         // false: the step is longer than the legs allow; the pose is the closest
  std::uint8_t padding_[7]{};    // named and zeroed: a CharacterState's bytes are all defined (character.hpp)
};

struct ContactPoseRequest {
  Footstep lead;                  // where the swinging foot lands
  Vec2 trail_ball;                // the supporting foot's ball, planted
  double trail_surface_angle = 0.0;
  double trunk_pitch = 0.0;       // radians
  double lead_knee = 0.0;         // radians: knee flexion wanted at contact
  double trail_knee = 0.0;
  double max_heel_rise = 0.9;     // radians
  double ankle_dorsiflexion_max = 0.5;  // radians: the trailing ankle stays below this
  double lead_pitch_max = 10.0;   // radians: a forefoot landing's sole at most this pitch (heel clear of a riser)
  bool climbing = false;          // onto a stair's tread or rising ground: Style::climb_contact_split places the pelvis
};

ContactPose solve_contact_pose(const body::SegmentLengths& body, const Style& style, const ContactPoseRequest& request);

// Sole pitch of a leading foot at landing: heel strike toes up, forefoot strike toes down (stairs).
double landing_sole_pitch(const Style& style, const Footstep& step, double lead_shank_angle, bool descending);

}  // namespace fuzzygait::gait
