#pragma once
// How closely a controller set walks like a capture: the set walked on level ground with the capture's body at
// the capture's step and cadence, its cycle-normalized hip, knee and ankle (both legs, steady strides, events
// from contacts) against the capture's, with the stance share and the swing knee peak. This is how a set
// trained on some captures is judged on one it has not seen (`fuzzygait compare`, leave-one-out).
#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/reference_curves.hpp"

namespace fuzzygait::training {

// A capture's pace: the medians over its steady strides (heel strike to heel strike of one foot, both feet).
struct CapturePace {
  double step_m = 0.0;              // half the root's progress over a stride
  double tempo_steps_per_min = 0.0;  // two steps per stride
  double speed = 0.0;               // v / sqrt(g L), L the capture's leg length
  std::size_t strides = 0;
};
Result<CapturePace> pace_of(const motion::Clip& capture);

struct CaptureComparison {
  CapturePace pace;
  // Hip with the mean offset removed (a capture's hip is measured from its own pelvis, whose tilt the
  // sagittal rig does not share); knee and ankle as they are.
  motion::CurveSimilarity hip, knee, ankle;
  double stance_percent = 0.0, capture_stance_percent = 0.0;
  double swing_peak_deg = 0.0, capture_swing_peak_deg = 0.0;
};
Result<CaptureComparison> compare_with_capture(const gait::ControllerSet& set, const motion::Clip& capture);

}  // namespace fuzzygait::training
