#include <gtest/gtest.h>

#include "fuzzygait/render/stick_figure.hpp"
#include "render/synthetic_walk.hpp"

namespace fuzzygait::render {
namespace {

TEST(StickFigure, LegsAreTheClipsPoints) {
  const auto clip = testing::synthetic_walk(0.5);
  const auto& frame = clip.frames[10];
  const StickFigure figure = stick_figure(frame, clip.body);
  for (int side : {motion::kLeft, motion::kRight}) {
    EXPECT_EQ(figure.legs[side].knee, frame.legs[side].knee);
    EXPECT_EQ(figure.legs[side].toe, frame.legs[side].toe);
    EXPECT_EQ(figure.legs[side].contact, frame.legs[side].contact);
  }
  EXPECT_EQ(figure.pelvis, frame.root);
}

TEST(StickFigure, TrunkAndHeadInProportionAboveTheHip) {
  motion::Frame frame;
  frame.root = {0, 1};
  const body::SegmentLengths body;
  const StickFigure figure = stick_figure(frame, body);
  const double height = body.leg_length_m() / 0.53;
  EXPECT_NEAR(figure.neck.y - 1, 0.288 * height, 1e-9);
  EXPECT_NEAR(figure.neck.x, 0, 1e-12);
  EXPECT_GT(figure.head_centre.y, figure.neck.y);
  // Standing, the hands hang near the hips.
  for (const auto& arm : figure.arms) {
    EXPECT_LT(arm.hand.y, figure.neck.y - 0.3 * height);
    EXPECT_GT(arm.hand.y, 1 - 0.2 * height);  // fingertips at about 0.38 H, the hip at 0.53 H
  }
}

TEST(StickFigure, TrunkPitchLeansForwardAndArmsSwingAgainstTheLeg) {
  motion::Frame frame;
  frame.root = {0, 1};
  frame.trunk_pitch_deg = 10;
  frame.legs[motion::kLeft].hip_deg = 25;    // left thigh forward: left arm back
  frame.legs[motion::kRight].hip_deg = -15;  // right thigh back: right arm forward
  const StickFigure figure = stick_figure(frame, {});
  EXPECT_GT(figure.neck.x, 0.05);
  EXPECT_LT(figure.arms[motion::kLeft].hand.x, figure.arms[motion::kRight].hand.x);
}

}  // namespace
}  // namespace fuzzygait::render
