#include "fuzzygait/render/stick_figure.hpp"

#include <cmath>

#include "fuzzygait/motion/gltf_writer.hpp"

namespace fuzzygait::render {
namespace {

// A direction at `degrees` from the upward vertical, forward (x) positive.
Vec2 up_at(double degrees) {
  const double t = degrees_to_radians(degrees);
  return {std::sin(t), std::cos(t)};
}

// A direction at `degrees` from the downward vertical, forward positive (body/kinematics.hpp's convention).
Vec2 down_at(double degrees) {
  const double t = degrees_to_radians(degrees);
  return {std::sin(t), -std::cos(t)};
}

StickArm arm(Vec2 shoulder, double trunk_pitch_deg, double same_side_hip_deg, double height_m) {
  // The same swing as motion.glb's arms.
  const motion::ArmSwing swing = motion::arm_swing(same_side_hip_deg);
  const double upper_arm_deg = swing.shoulder_flexion_deg - trunk_pitch_deg;
  StickArm result;
  result.shoulder = shoulder;
  result.elbow = shoulder + down_at(upper_arm_deg) * (0.186 * height_m);
  result.hand = result.elbow + down_at(upper_arm_deg + swing.elbow_flexion_deg) * (0.25 * height_m);
  return result;
}

}  // namespace

StickFigure stick_figure(const motion::Frame& frame, const body::SegmentLengths& body) {
  const double height_m = body.leg_length_m() / 0.53;
  StickFigure figure;
  for (int side : {motion::kLeft, motion::kRight}) {
    const auto& leg = frame.legs[side];
    figure.legs[side] = {leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe, leg.contact};
  }
  figure.pelvis = frame.root;
  const Vec2 trunk_axis = up_at(frame.trunk_pitch_deg);
  figure.neck = frame.root + trunk_axis * (0.288 * height_m);
  figure.head_centre = figure.neck + trunk_axis * (0.12 * height_m);
  figure.head_radius_m = 0.065 * height_m;
  for (int side : {motion::kLeft, motion::kRight})
    figure.arms[side] = arm(figure.neck, frame.trunk_pitch_deg, frame.legs[side].hip_deg, height_m);
  return figure;
}

}  // namespace fuzzygait::render
