#pragma once
// The drawable figure of one frame: the legs exactly as the clip has them, plus a trunk, head and arms
// proportioned from the leg length (the clip carries only the legs). Shared by the filmstrip, the video and
// the viewer, so that all three show the same character.
#include <array>

#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::render {

struct StickLeg {
  Vec2 hip, knee, ankle, heel, ball, toe;
  bool contact = false;
};

struct StickArm {
  Vec2 shoulder, elbow, hand;
};

struct StickFigure {
  std::array<StickLeg, 2> legs;  // [motion::kLeft], [motion::kRight]
  std::array<StickArm, 2> arms;
  Vec2 pelvis, neck, head_centre;
  double head_radius_m = 0.1;
};

// Proportions after Winter (2009), Table 4.1 (fractions of body height H), with H = leg length / 0.53:
// hip to shoulder 0.288 H, shoulder to head centre 0.12 H, head radius 0.065 H, upper arm 0.186 H,
// forearm with hand 0.25 H. The arms swing as motion::arm_swing() says (as in motion.glb).
StickFigure stick_figure(const motion::Frame& frame, const body::SegmentLengths& body);

}  // namespace fuzzygait::render
