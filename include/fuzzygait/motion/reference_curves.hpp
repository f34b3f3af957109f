#pragma once
// Comparison of cycle-normalized joint curves with a reference stride: RMSE (deg) and Pearson r per
// joint, and the sagittal Gait Profile Score (RMS of the joints' RMSE; Baker 2009, gait_facts.md).
#include <filesystem>
#include <string>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/cycle.hpp"

namespace fuzzygait::motion {

// Winter (2009), Biomechanics and Motor Control of Human Movement, 4th ed., Appendix A: one adult
// stride, right leg, resampled to 0..100 %. Built into the library so every walk can report it.
const JointCurves& winter2009_stride();

// A reference table from a file with Winter's columns (percent_stride, hip_flexion_deg, knee_flexion_deg,
// ankle_dorsiflexion_deg; '#' comment lines allowed), resampled to 0..100 %.
Result<JointCurves> read_reference_curves(const std::filesystem::path& path);

struct CurveSimilarity {
  double rmse_deg = 0.0;
  double r = 0.0;  // Pearson correlation; NaN when either curve is constant
};

struct CurveComparison {
  CurveSimilarity hip, knee, ankle;
  double gait_profile_score_deg = 0.0;
};

CurveSimilarity compare_curves(const CycleCurve& curve, const CycleCurve& reference);
CurveComparison compare_joint_curves(const JointCurves& curves, const JointCurves& reference);

}  // namespace fuzzygait::motion
