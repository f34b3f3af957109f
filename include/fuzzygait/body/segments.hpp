#pragma once
// The rig's measurements (DESIGN.md, body): the sagittal legs and feet, and the 3D body's widths and arms. The foot is a rigid sole line: the ankle sits
// ankle_height_m above it; the heel point is heel_back_m behind the ankle's foot on the sole, the ball
// ball_forward_m ahead of it; the toes are a second segment of toe_m from the ball.
namespace fuzzygait::body {

struct SegmentLengths {
  double thigh_m = 0.4288;          // hip joint centre to knee
  double shank_m = 0.4305;          // knee to ankle
  double ankle_height_m = 0.0683;   // ankle above the sole line
  double heel_back_m = 0.0665;      // heel point behind the ankle, along the sole
  double ball_forward_m = 0.1330;   // ball of the foot ahead of the ankle, along the sole
  double toe_m = 0.0665;            // ball to toe tip
  // The 3D body's widths and arms; 0: from the body's proportions (body::upper_body_of). Hip joint centre
  // to hip joint centre, shoulder joint to shoulder joint, shoulder to elbow, elbow to wrist.
  double hip_width_m = 0.0;
  double shoulder_width_m = 0.0;
  double upper_arm_m = 0.0;
  double forearm_m = 0.0;

  // Hip joint height when standing straight with the foot flat: the leg length L of the gait literature.
  double leg_length_m() const { return thigh_m + shank_m + ankle_height_m; }
  double foot_length_m() const { return heel_back_m + ball_forward_m + toe_m; }
};

}  // namespace fuzzygait::body
