#include "fuzzygait/motion/capture_extraction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "motion/synthetic_walk.hpp"
#include "support/paths.hpp"

namespace fuzzygait::motion {
namespace {

BvhClip read_capture(const char* name) {
  auto bvh = read_bvh(testing::shared_dir() / "mocap" / name);
  EXPECT_TRUE(bvh.ok()) << to_string(bvh.errors());
  return bvh.ok() ? std::move(bvh).value() : BvhClip{};
}

TEST(CaptureExtraction, OurOwnBvhComesBackWithTheSameAngles) {
  Clip clip = testing::make_synthetic_walk({});
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    // The trunk leans; hip flexion (thigh relative to the trunk) grows by as much, so the legs' points stay.
    clip.frames[f].trunk_pitch_deg = 4.0 * std::sin(0.05 * static_cast<double>(f));
    for (LegFrame& leg : clip.frames[f].legs) leg.hip_deg += clip.frames[f].trunk_pitch_deg;
    clip.frames[f].legs[kRight].ball_deg = 15.0 * std::sin(0.03 * static_cast<double>(f));
  }
  const auto bvh = parse_bvh(format_bvh(clip), "motion.bvh");
  ASSERT_TRUE(bvh.ok());
  const auto extracted = extract_sagittal(*bvh);
  ASSERT_TRUE(extracted.ok()) << to_string(extracted.errors());
  EXPECT_DOUBLE_EQ(extracted->unit_m, 1.0);
  const Clip& back = extracted->clip;
  ASSERT_EQ(back.frames.size(), clip.frames.size());
  double worst_deg = 0.0, worst_m = 0.0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    worst_deg =
        std::max(worst_deg, std::abs(back.frames[f].trunk_pitch_deg - clip.frames[f].trunk_pitch_deg));
    for (int side = 0; side < 2; ++side) {
      const LegFrame& a = clip.frames[f].legs[side];
      const LegFrame& b = back.frames[f].legs[side];
      worst_deg = std::max({worst_deg, std::abs(a.hip_deg - b.hip_deg), std::abs(a.knee_deg - b.knee_deg),
                            std::abs(a.ankle_deg - b.ankle_deg), std::abs(a.ball_deg - b.ball_deg)});
      // x is measured from the first frame's root: compare displacements.
      const double dx = clip.frames[0].root.x;
      worst_m = std::max(
          {worst_m, distance(b.knee, a.knee - Vec2{dx, 0.0}), distance(b.heel, a.heel - Vec2{dx, 0.0})});
    }
  }
  EXPECT_LT(worst_deg, 0.01);
  EXPECT_LT(worst_m, 1e-5);
  EXPECT_NEAR(back.body.thigh_m, clip.body.thigh_m, 1e-6);
  EXPECT_NEAR(back.body.shank_m, clip.body.shank_m, 1e-6);
  EXPECT_NEAR(back.body.ball_forward_m, clip.body.ball_forward_m, 1e-6);
  EXPECT_NEAR(back.body.toe_m, clip.body.toe_m, 1e-6);
}

// The same walk turned gradually through 40 degrees about the vertical, as the SNU actor turns: the plane
// of progression must follow it stride by stride for the angles to stay those of the walk.
TEST(CaptureExtraction, ThePlaneOfProgressionFollowsAWalkThatTurns) {
  const Clip clip = testing::make_synthetic_walk({.strides = 6});
  auto bvh = parse_bvh(format_bvh(clip), "turning.bvh");
  ASSERT_TRUE(bvh.ok());
  const std::size_t n = bvh->frame_count;
  const auto yaw_at = [n](std::size_t f) {
    return degrees_to_radians(40.0) * static_cast<double>(f) / static_cast<double>(n);
  };
  double x = 0.0, z = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    double* row = bvh->values.data() + f * bvh->channel_count;  // Hips: X Y Z position, Z X Y rotation
    const double step = f > 0 ? clip.frames[f].root.x - clip.frames[f - 1].root.x : 0.0;
    x += step * std::sin(yaw_at(f));
    z += step * std::cos(yaw_at(f));
    row[0] = x;
    row[2] = z;
    row[5] = radians_to_degrees(yaw_at(f));
  }
  const auto extracted = extract_sagittal(*bvh);
  ASSERT_TRUE(extracted.ok()) << to_string(extracted.errors());
  double worst_knee = 0.0, worst_hip = 0.0, worst_heading = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    for (int side = 0; side < 2; ++side) {
      worst_knee = std::max(worst_knee, std::abs(extracted->clip.frames[f].legs[side].knee_deg -
                                                 clip.frames[f].legs[side].knee_deg));
      worst_hip = std::max(worst_hip, std::abs(extracted->clip.frames[f].legs[side].hip_deg -
                                               clip.frames[f].legs[side].hip_deg));
    }
    worst_heading =
        std::max(worst_heading, std::abs(extracted->heading_deg[f] - radians_to_degrees(yaw_at(f))));
  }
  EXPECT_LT(worst_heading, 8.0);
  EXPECT_LT(worst_knee, 1.0);
  EXPECT_LT(worst_hip, 1.0);
  const GaitMetrics m = measure_gait(extracted->clip, events_from_contacts(extracted->clip));
  EXPECT_NEAR(m.median_step_m, 0.6, 0.02);  // steps measured along the curved path
}

struct CaptureFigures {
  const char* file;
  double unit_m;
  bool level;
};

// README (../shared/mocap): medians per clip of stance 56-68 % of the stride, step 0.54-0.78 leg lengths,
// swing knee peak 61-73 deg on the level. Our detector gives 57-62 %, 0.57-0.79 L and 62-68 deg.
TEST(CaptureExtraction, SharedCapturesGiveTheReadmesFigures) {
  for (const CaptureFigures c :
       {CaptureFigures{"cmu_02_01_walk.bvh", 0.056444, true},
        CaptureFigures{"snu_walk_normal.bvh", 0.01, true}, CaptureFigures{"snu_walk_slow.bvh", 0.01, true},
        CaptureFigures{"snu_walk_fast.bvh", 0.01, true},
        CaptureFigures{"snu_slope_up_and_down.bvh", 0.01, false},
        CaptureFigures{"snu_slope_10deg.bvh", 1.0, false}}) {
    SCOPED_TRACE(c.file);
    const BvhClip bvh = read_capture(c.file);
    const auto extracted = extract_sagittal(bvh);
    ASSERT_TRUE(extracted.ok()) << to_string(extracted.errors());
    EXPECT_DOUBLE_EQ(extracted->unit_m, c.unit_m);
    const Clip& clip = extracted->clip;
    EXPECT_NEAR(clip.body.leg_length_m(), 0.88, 0.06);
    const GaitMetrics m = measure_gait(clip, events_from_contacts(clip));
    for (int side = 0; side < 2; ++side) {
      EXPECT_GE(m.stride_count[side], 2);
      EXPECT_GE(m.stance_fraction[side], 0.55);
      EXPECT_LE(m.stance_fraction[side], c.level ? 0.68 : 0.70);
      if (c.level) {
        EXPECT_GE(m.swing_knee_peak_deg[side], 61.0);
        EXPECT_LE(m.swing_knee_peak_deg[side], 73.0);
      } else {
        EXPECT_GE(m.swing_knee_peak_deg[side], 50.0);
      }
    }
    const double step_leg_lengths = m.median_step_m / clip.body.leg_length_m();
    EXPECT_GE(step_leg_lengths, c.level ? 0.54 : 0.4);
    EXPECT_LE(step_leg_lengths, 0.82);
    EXPECT_GT(m.cadence_steps_per_min, 80.0);
    EXPECT_LT(m.cadence_steps_per_min, 130.0);
  }
}

TEST(CaptureExtraction, TheLevelKneeCurveLooksLikeWintersAndAStandingPoseReadsNearZero) {
  const BvhClip bvh = read_capture("cmu_02_01_walk.bvh");
  const auto extracted = extract_sagittal(bvh);
  ASSERT_TRUE(extracted.ok());
  const Clip& clip = extracted->clip;
  const GaitEvents events = events_from_contacts(clip);
  for (int side = 0; side < 2; ++side) {
    const auto curves = mean_joint_curves(clip, side, steady_strides(strides_of(events.legs[side], side)));
    const auto knee = compare_curves(curves.knee, winter2009_stride().knee);
    EXPECT_GT(knee.r, 0.9) << side;
    EXPECT_LT(knee.rmse_deg, 15.0) << side;
  }
  // The SNU actor stands still at the end of the clip.
  const BvhClip snu = read_capture("snu_walk_normal.bvh");
  const auto standing = extract_sagittal(snu);
  ASSERT_TRUE(standing.ok());
  const Frame& last = standing->clip.frames.back();
  EXPECT_NEAR(last.root.y, 0.91, 0.06);  // heights from the floor: the hip joint about a leg length up
  for (const LegFrame& leg : last.legs) {
    EXPECT_LT(std::abs(leg.knee_deg), 15.0);
    EXPECT_LT(std::abs(leg.hip_deg), 15.0);
    EXPECT_LT(std::abs(leg.ankle_deg), 15.0);
  }
}

TEST(CaptureExtraction, TheUnitIsGuessedFromTheLegLengthOrGiven) {
  EXPECT_DOUBLE_EQ(guess_unit_m(0.9), 1.0);
  EXPECT_DOUBLE_EQ(guess_unit_m(91.0), 0.01);
  EXPECT_DOUBLE_EQ(guess_unit_m(15.3), 0.056444);
  EXPECT_DOUBLE_EQ(guess_unit_m(880.0), 0.001);
  EXPECT_DOUBLE_EQ(guess_unit_m(34.0), 0.0254);
  const BvhClip bvh = read_capture("snu_slope_10deg.bvh");
  CaptureSettings settings;
  settings.unit_m = 0.5;
  const auto extracted = extract_sagittal(bvh, settings);
  ASSERT_TRUE(extracted.ok());
  EXPECT_NEAR(extracted->clip.body.leg_length_m(), 0.5 * 0.91, 0.03);
}

// A Mixamo-style hierarchy: namespaced names, "LeftUpLeg" etc., and one joint renamed beyond the rules.
std::string mixamo_like(const Clip& clip) {
  std::string text = format_bvh(clip);
  for (const char* name : {"Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot",
                           "RightToeBase", "Spine", "Neck", "Head"}) {
    const std::string from = "JOINT " + std::string(name) + "\n";
    const auto at = text.find(from);
    if (at != std::string::npos) text.replace(at, from.size(), "JOINT mixamorig:" + std::string(name) + "\n");
  }
  text.replace(text.find("ROOT Hips"), 9, "ROOT mixamorig:Hips");
  text.replace(text.find("JOINT LeftToeBase"), 17, "JOINT Zeh_L_custom");
  return text;
}

TEST(CaptureExtraction, MixamoNamesMapByRuleAndAnOverrideMapsTheRest) {
  const Clip clip = testing::make_synthetic_walk({});
  const auto bvh = parse_bvh(mixamo_like(clip), "mixamo.bvh");
  ASSERT_TRUE(bvh.ok()) << to_string(bvh.errors());
  const auto unmapped = extract_sagittal(*bvh);
  ASSERT_FALSE(unmapped.ok());
  const std::string message = to_string(unmapped.errors());
  EXPECT_NE(message.find("no joint found for the role 'left_ball' (map one with --map left_ball=JOINT)"),
            std::string::npos)
      << message;
  EXPECT_EQ(unmapped.errors().size(), 1u) << message;
  CaptureSettings settings;
  settings.mapping = {{"left_ball", "Zeh_L_custom"}};
  const auto mapped = extract_sagittal(*bvh, settings);
  ASSERT_TRUE(mapped.ok()) << to_string(mapped.errors());
  EXPECT_NEAR(mapped->clip.frames[40].legs[kLeft].knee_deg, clip.frames[40].legs[kLeft].knee_deg, 0.01);
  settings.mapping = {{"left_toe", "Zeh_L_custom"}, {"left_ball", "Nope"}};
  const auto bad = extract_sagittal(*bvh, settings);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(to_string(bad.errors()).find("mapping: unknown role 'left_toe'"), std::string::npos);
  EXPECT_NE(to_string(bad.errors()).find("mapping: left_ball=Nope: no joint named 'Nope'"),
            std::string::npos);
}

TEST(CaptureExtraction, BipedAndCmuNamingSchemesMap) {
  BvhClip bvh;
  for (const char* name :
       {"Bip01", "Bip01 Spine", "Bip01 Neck", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0",
        "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0"}) {
    bvh.joints.push_back({name, bvh.joints.empty() ? -1 : 0, {}, {}, 0, false, {}});
  }
  const auto map = map_capture_joints(bvh);
  ASSERT_TRUE(map.ok()) << to_string(map.errors());
  EXPECT_EQ((*map)[CaptureRole::kLeftKnee], 4);
  EXPECT_EQ((*map)[CaptureRole::kRightBall], 10);
  EXPECT_EQ((*map)[CaptureRole::kTrunkTop], 2);
  const BvhClip cmu = read_capture("cmu_02_01_walk.bvh");
  const auto cmu_map = map_capture_joints(cmu);
  ASSERT_TRUE(cmu_map.ok());
  EXPECT_EQ(cmu.joints[static_cast<std::size_t>((*cmu_map)[CaptureRole::kLeftHip])].name, "LeftUpLeg");
  EXPECT_EQ(cmu.joints[static_cast<std::size_t>((*cmu_map)[CaptureRole::kLeftBall])].name, "LeftToeBase");
}

}  // namespace
}  // namespace fuzzygait::motion
