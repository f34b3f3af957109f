#pragma once
// A judged walk's cycle-normalized joint curves against Winter's (2009) reference stride, and the walk's
// limits on them: one computation for the default walk's test and the coarse time steps' test.
#include <gtest/gtest.h>

#include <string>

#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "support/paths.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {

// Both legs' mean curves (strides heel strike to heel strike after the first) against the shared table.
inline motion::CurveComparison winter_of(const JudgedWalk& judged) {
  auto reference = motion::read_reference_curves(fuzzygait::testing::shared_dir() / "reference/winter2009_stride.csv");
  EXPECT_TRUE(reference.ok());
  if (!reference.ok()) return {};
  const auto events = motion::events_from_contacts(judged.clip);
  const auto left = motion::strides_of(events.legs[0], 0), right = motion::strides_of(events.legs[1], 1);
  const auto curves = motion::average(motion::mean_joint_curves(judged.clip, 0, left),
                                      motion::mean_joint_curves(judged.clip, 1, right));
  return motion::compare_joint_curves(curves, reference.value());
}

// Hip <= 8 deg / r >= 0.9, knee <= 10 / 0.9, ankle <= 8 / 0.6; stance 55-68 %, swing knee peak 50-80 deg.
inline void expect_winter_limits(const std::string& label, const JudgedWalk& judged, const motion::CurveComparison& w) {
  EXPECT_LE(w.hip.rmse_deg, 8.0) << label;
  EXPECT_GE(w.hip.r, 0.9) << label;
  EXPECT_LE(w.knee.rmse_deg, 10.0) << label;
  EXPECT_GE(w.knee.r, 0.9) << label;
  EXPECT_LE(w.ankle.rmse_deg, 8.0) << label;
  EXPECT_GE(w.ankle.r, 0.6) << label;
  for (int side = 0; side < 2; ++side) {
    EXPECT_GE(judged.gait.stance_fraction[side], 0.55) << label;
    EXPECT_LE(judged.gait.stance_fraction[side], 0.68) << label;
    EXPECT_GE(judged.gait.swing_knee_peak_deg[side], 50.0) << label;
    EXPECT_LE(judged.gait.swing_knee_peak_deg[side], 80.0) << label;
  }
}

}  // namespace fuzzygait::gait::testing
