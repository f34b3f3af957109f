#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "motion/synthetic_walk.hpp"
#include "support/paths.hpp"

namespace fuzzygait::motion {
namespace {

double channel(const BvhClip& bvh, std::size_t frame, const char* joint, BvhChannel which) {
  const BvhJoint& j = bvh.joints[static_cast<std::size_t>(bvh.find(joint))];
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (j.channels[c] == which) return bvh.frame(frame)[j.first_channel + c];
  }
  return std::nan("");
}

TEST(BvhWriter, WritesTheHumanoidHierarchyWithZxyRotationChannels) {
  const std::string text = format_bvh(testing::make_synthetic_walk({.strides = 1}));
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT Hips\n{\n  OFFSET 0.000000 0.000000 0.000000\n"
                       "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n",
                       0),
            0u);
  for (const char* name :
       {"LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg", "RightLeg", "RightFoot",
        "RightToeBase", "Spine", "Neck", "Head", "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
        "RightShoulder", "RightArm", "RightForeArm", "RightHand"}) {
    EXPECT_NE(text.find("JOINT " + std::string(name) + "\n"), std::string::npos) << name;
  }
  EXPECT_NE(text.find("CHANNELS 3 Zrotation Xrotation Yrotation"), std::string::npos);
  EXPECT_NE(text.find("MOTION\nFrames: 101\nFrame Time: 0.01000000\n"), std::string::npos);
}

TEST(BvhWriter, ReimportedAnglesEqualTheClipsToAHundredthOfADegree) {
  Clip clip = testing::make_synthetic_walk({});
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    clip.frames[f].trunk_pitch_deg = 5.0 * std::sin(0.05 * static_cast<double>(f));
    clip.frames[f].legs[kLeft].knee_deg =
        130.0 * std::abs(std::sin(0.02 * static_cast<double>(f)));  // past 90
    clip.frames[f].legs[kRight].ball_deg = 20.0 * std::sin(0.03 * static_cast<double>(f));
  }
  const auto bvh = parse_bvh(format_bvh(clip), "motion.bvh");
  ASSERT_TRUE(bvh.ok()) << to_string(bvh.errors());
  ASSERT_EQ(bvh->frame_count, clip.frames.size());
  EXPECT_NEAR(bvh->fps(), clip.fps, 1e-6);
  double worst = 0.0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const Frame& frame = clip.frames[f];
    const auto x = BvhChannel::kXrotation;
    worst = std::max(worst, std::abs(channel(*bvh, f, "LeftLeg", x) - frame.legs[kLeft].knee_deg));
    worst = std::max(worst, std::abs(channel(*bvh, f, "RightLeg", x) - frame.legs[kRight].knee_deg));
    worst = std::max(worst, std::abs(-channel(*bvh, f, "LeftUpLeg", x) - frame.legs[kLeft].hip_deg));
    worst = std::max(worst, std::abs(-channel(*bvh, f, "RightFoot", x) - frame.legs[kRight].ankle_deg));
    worst = std::max(worst, std::abs(-channel(*bvh, f, "RightToeBase", x) - frame.legs[kRight].ball_deg));
    // The Hips face the walk (+x) and pitch with the trunk: Ry(90) Rx(pitch) = Rz(-pitch) Ry(90).
    worst = std::max(worst, std::abs(-channel(*bvh, f, "Hips", BvhChannel::kZrotation) - frame.trunk_pitch_deg));
    EXPECT_EQ(channel(*bvh, f, "Hips", x), 0.0);
    EXPECT_EQ(channel(*bvh, f, "Hips", BvhChannel::kYrotation), 90.0);
    EXPECT_NEAR(channel(*bvh, f, "Hips", BvhChannel::kXposition), frame.root.x, 1e-6);
    EXPECT_NEAR(channel(*bvh, f, "Hips", BvhChannel::kYposition), frame.root.y, 1e-6);
    EXPECT_EQ(channel(*bvh, f, "Hips", BvhChannel::kZposition), 0.0);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(BvhWriter, ForwardKinematicsOfTheFilePutsKneesAndAnklesWhereTheClipHasThem) {
  const Clip clip = testing::make_synthetic_walk({});
  const auto bvh = parse_bvh(format_bvh(clip), "motion.bvh");
  ASSERT_TRUE(bvh.ok());
  BvhPose pose;
  double worst = 0.0;
  for (std::size_t f = 0; f < clip.frames.size(); f += 7) {
    bvh_pose(*bvh, f, pose);
    for (int side = 0; side < 2; ++side) {
      const std::string prefix = side == kLeft ? "Left" : "Right";
      const LegFrame& leg = clip.frames[f].legs[side];
      const Vec3 knee = pose.joint[static_cast<std::size_t>(bvh->find(prefix + "Leg"))];
      const Vec3 ankle = pose.joint[static_cast<std::size_t>(bvh->find(prefix + "Foot"))];
      const Vec3 ball = pose.joint[static_cast<std::size_t>(bvh->find(prefix + "ToeBase"))];
      worst =
          std::max({worst, distance(Vec2{knee.x, knee.y}, leg.knee),
                    distance(Vec2{ankle.x, ankle.y}, leg.ankle), distance(Vec2{ball.x, ball.y}, leg.ball)});
      EXPECT_LT(side == kLeft ? knee.z : -knee.z, 0.0);  // forward is +x, the right +z: the left leg at -z
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(BvhReader, ReadsEveryCaptureInTheSharedFolder) {
  struct Expected {
    const char* file;
    std::size_t frames;
    double fps;
  };
  for (const Expected e :
       {Expected{"cmu_02_01_walk.bvh", 343, 120.0}, Expected{"snu_walk_normal.bvh", 1407, 30.0},
        Expected{"snu_walk_slow.bvh", 1746, 24.0}, Expected{"snu_walk_fast.bvh", 1026, 24.0},
        Expected{"snu_slope_up_and_down.bvh", 2156, 30.0}, Expected{"snu_slope_10deg.bvh", 226, 30.0}}) {
    const auto bvh = read_bvh(testing::shared_dir() / "mocap" / e.file);
    ASSERT_TRUE(bvh.ok()) << e.file << "\n" << to_string(bvh.errors());
    EXPECT_EQ(bvh->frame_count, e.frames) << e.file;
    EXPECT_NEAR(bvh->fps(), e.fps, 0.01) << e.file;
    EXPECT_GE(bvh->find("Hips"), 0) << e.file;
  }
}

const char* const kSmall =
    "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation "
    "Zrotation\n"
    "  JOINT Bip01 L Thigh\n  {\n    OFFSET 1 -2 0\n    CHANNELS 1 Xrotation\n"
    "    End Site\n    {\n      OFFSET 0 -4 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n"
    "0 1 0 0 0 0 90\n0 1 0 0 0 90 0\n";

TEST(BvhReader, AnyChannelOrderNamesWithSpacesAndForwardKinematics) {
  const auto bvh = parse_bvh(kSmall, "small.bvh");
  ASSERT_TRUE(bvh.ok()) << to_string(bvh.errors());
  ASSERT_EQ(bvh->joints.size(), 2u);
  EXPECT_EQ(bvh->joints[1].name, "Bip01 L Thigh");
  EXPECT_EQ(bvh->channel_count, 7u);
  BvhPose pose;
  bvh_pose(*bvh, 0, pose);  // frame 0: the thigh's own X turn of 90 deg: end site (0,-4,0) -> (0,0,-4)
  EXPECT_NEAR(pose.joint[1].x, 1.0, 1e-12);
  EXPECT_NEAR(pose.joint[1].y, -1.0, 1e-12);  // root at y = 1
  EXPECT_NEAR(pose.end_site[1].z, -4.0, 1e-12);
  bvh_pose(*bvh, 1, pose);  // frame 1: the root turns 90 deg about Z: (1,-2,0) -> (2,1,0)
  EXPECT_NEAR(pose.joint[1].x, 2.0, 1e-12);
  EXPECT_NEAR(pose.joint[1].y, 2.0, 1e-12);
  EXPECT_NEAR(pose.end_site[1].x, 6.0, 1e-12);
  EXPECT_NEAR(pose.end_site[1].y, 2.0, 1e-12);
  bvh_rest_pose(*bvh, pose);
  EXPECT_NEAR(pose.end_site[1].y, -6.0, 1e-12);
}

std::string errors_of(const std::string& text, const BvhLimits& limits = {}) {
  const auto result = parse_bvh(text, "bad.bvh", limits);
  return result.ok() ? std::string("accepted") : to_string(result.errors());
}

TEST(BvhReader, MalformedFilesAreReportedWithLineAndWhatWasExpected) {
  std::string text = kSmall;
  EXPECT_NE(errors_of("").find("expected HIERARCHY"), std::string::npos);
  EXPECT_NE(errors_of(std::string(text).replace(text.find("Xrotation\n    End"), 9, "Wrotation"))
                .find("bad.bvh:9:16: expected a channel name"),
            std::string::npos)
      << errors_of(std::string(text).replace(text.find("Xrotation\n    End"), 9, "Wrotation"));
  EXPECT_NE(errors_of(std::string(text).replace(text.find("0 1 0 0 0 90 0"), 14, "0 1 0 0 0 x 0"))
                .find("bad.bvh:20:11: expected a number, found 'x'"),
            std::string::npos);
  EXPECT_NE(errors_of(std::string(text).replace(text.find("0 1 0 0 0 90 0"), 14, "0 1 0"))
                .find("bad.bvh:20: expected 7 channel values, found 3"),
            std::string::npos);
  EXPECT_NE(errors_of(std::string(text).replace(text.find("Frames: 2"), 9, "Frames: 3"))
                .find("expected 3 frame rows"),
            std::string::npos);
  EXPECT_NE(errors_of(text.substr(0, text.find("MOTION"))).find("expected MOTION"), std::string::npos);
  EXPECT_NE(errors_of(std::string(text).replace(text.find("OFFSET 1 -2 0"), 13, "OFFSET 1 -2"))
                .find("bad.bvh:9:5: expected a number (OFFSET z), found 'CHANNELS'"),
            std::string::npos)
      << errors_of(std::string(text).replace(text.find("OFFSET 1 -2 0"), 13, "OFFSET 1 -2"));
}

TEST(BvhReader, RejectsABillionFramesBeforeAllocatingAndBoundsDepthAndLines) {
  std::string text = kSmall;
  const std::string billion =
      errors_of(std::string(text).replace(text.find("Frames: 2"), 9, "Frames: 1000000000"));
  EXPECT_NE(billion.find("expected a frame count from 1 to 10000000"), std::string::npos) << billion;
  const std::string million =
      errors_of(std::string(text).replace(text.find("Frames: 2"), 9, "Frames: 5000000"));
  EXPECT_NE(million.find("cannot fit in the rest of the file"), std::string::npos) << million;

  std::string deep = "HIERARCHY\nROOT J0\n{\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 1; i < 300; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  EXPECT_NE(errors_of(deep).find("hierarchy too deep (at most 256 levels expected)"), std::string::npos);

  BvhLimits small;
  small.max_line_length = 20;
  EXPECT_NE(errors_of(text, small).find("line too long"), std::string::npos);
  EXPECT_NE(errors_of(std::string(text).replace(text.find("Frame Time: 0.1"), 15, "Frame Time: -1"))
                .find("expected a frame time"),
            std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::motion
