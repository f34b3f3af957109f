#include "fuzzygait/motion/capture_extraction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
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
    worst_deg = std::max(worst_deg, std::abs(back.frames[f].trunk_pitch_deg - clip.frames[f].trunk_pitch_deg));
    for (int side = 0; side < 2; ++side) {
      const LegFrame& a = clip.frames[f].legs[side];
      const LegFrame& b = back.frames[f].legs[side];
      worst_deg = std::max({worst_deg, std::abs(a.hip_deg - b.hip_deg), std::abs(a.knee_deg - b.knee_deg),
                            std::abs(a.ankle_deg - b.ankle_deg), std::abs(a.ball_deg - b.ball_deg)});
      // x is measured from the first frame's root: compare displacements.
      const double dx = clip.frames[0].root.x;
      worst_m = std::max({worst_m, distance(b.knee, a.knee - Vec2{dx, 0.0}), distance(b.heel, a.heel - Vec2{dx, 0.0})});
    }
  }
  EXPECT_LT(worst_deg, 0.01);
  EXPECT_LT(worst_m, 1e-5);
  EXPECT_NEAR(back.body.thigh_m, clip.body.thigh_m, 1e-6);
  EXPECT_NEAR(back.body.shank_m, clip.body.shank_m, 1e-6);
  EXPECT_NEAR(back.body.ball_forward_m, clip.body.ball_forward_m, 1e-6);
  EXPECT_NEAR(back.body.toe_m, clip.body.toe_m, 1e-6);
}

struct CaptureFigures {
  const char* file;
  double unit_m;
};

TEST(CaptureExtraction, SharedCapturesGiveTheReadmesFigures) {
  for (const CaptureFigures c : {CaptureFigures{"cmu_02_01_walk.bvh", 0.056444}, CaptureFigures{"snu_walk_normal.bvh", 0.01},
                                 CaptureFigures{"snu_walk_slow.bvh", 0.01}, CaptureFigures{"snu_walk_fast.bvh", 0.01},
                                 CaptureFigures{"snu_slope_up_and_down.bvh", 0.01}, CaptureFigures{"snu_slope_10deg.bvh", 1.0}}) {
    const BvhClip bvh = read_capture(c.file);
    const auto extracted = extract_sagittal(bvh);
    ASSERT_TRUE(extracted.ok()) << c.file << to_string(extracted.errors());
    EXPECT_DOUBLE_EQ(extracted->unit_m, c.unit_m) << c.file;
    const Clip& clip = extracted->clip;
    const GaitMetrics m = measure_gait(clip, events_from_contacts(clip));
    std::printf("%s: leg %.3f strides %d/%d stance %.3f/%.3f knee peak %.1f/%.1f step %.3f cadence %.1f speed %.2f\n",
                c.file, clip.body.leg_length_m(), m.stride_count[0], m.stride_count[1], m.stance_fraction[0],
                m.stance_fraction[1], m.swing_knee_peak_deg[0], m.swing_knee_peak_deg[1], m.median_step_m,
                m.cadence_steps_per_min, m.speed_m_per_s);
  }
}

}  // namespace
}  // namespace fuzzygait::motion
