#pragma once
// Cycle normalization: a quantity over one stride (heel strike to heel strike) resampled to 0..100 %
// in 101 samples by linear interpolation, and averaged over strides.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/gait_events.hpp"

namespace fuzzygait::motion {

constexpr std::size_t kCycleSamples = 101;  // 0, 1, ..., 100 % of the stride
using CycleCurve = std::array<double, kCycleSamples>;

// samples[begin] is 0 %, samples[end] is 100 %; requires begin < end < samples.size().
CycleCurve normalize_cycle(std::span<const double> samples, std::size_t begin, std::size_t end);

// A table given at arbitrary increasing percentages (e.g. Winter's every third frame) at 0..100 %.
CycleCurve resample_percent(std::span<const double> percent, std::span<const double> values);

// Mean of the normalized strides after the first (the first starts from standing); all of them when
// there are fewer than three. Empty strides give a curve of NaN.
CycleCurve mean_cycle(std::span<const double> samples, std::span<const Stride> strides);

struct JointCurves {
  CycleCurve hip{}, knee{}, ankle{};  // degrees, clinical conventions
};

// The cycle-normalized mean hip, knee and ankle curves of one leg over its strides.
JointCurves mean_joint_curves(const Clip& clip, int side, std::span<const Stride> strides);
// The two legs' mean curves averaged (each leg over its own strides).
JointCurves average(const JointCurves& a, const JointCurves& b);

// One joint angle of one leg for every frame.
enum class Joint { kHip, kKnee, kAnkle, kBall };
std::vector<double> joint_series(const Clip& clip, int side, Joint joint);

}  // namespace fuzzygait::motion
