#pragma once
// Spatio-temporal figures of a walk from its contact flags and point positions (gait_facts.md),
// computed the same way for a synthesized walk and for a capture's extracted sagittal clip.
#include <array>
#include <vector>

#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/gait_events.hpp"

namespace fuzzygait::motion {

struct GaitMetrics {
  // Successive heel strikes of alternate feet: the heel of the striking foot ahead of the heel of the
  // other foot at its own strike, along x.
  std::vector<double> step_lengths_m;
  double median_step_m = 0.0;
  std::array<double, 2> stance_fraction{};      // median over the leg's strides of contact frames / stride
  std::array<int, 2> stride_count{};            // steady strides (steady_strides) per leg, those measured
  double cadence_steps_per_min = 0.0;           // 60 / the median time between those heel strikes
  double speed_m_per_s = 0.0;                   // progress over the clip's duration (pauses included)
  double progress_m = 0.0;                      // root x, last frame minus first
  double pelvis_vertical_excursion_m = 0.0;     // median per stride of root y range, slope trend removed
  std::array<double, 2> swing_knee_peak_deg{};  // median per stride of the knee maximum in swing
  double duration_s = 0.0;
};

// NaN marks a figure the clip has no events for (e.g. no complete stride).
GaitMetrics measure_gait(const Clip& clip, const GaitEvents& events);

double median(std::vector<double> values);  // NaN when empty

}  // namespace fuzzygait::motion
