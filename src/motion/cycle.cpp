#include "fuzzygait/motion/cycle.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace fuzzygait::motion {

CycleCurve normalize_cycle(std::span<const double> samples, std::size_t begin, std::size_t end) {
  assert(begin < end && end < samples.size());
  CycleCurve curve{};
  const double length = static_cast<double>(end - begin);
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    const double position = static_cast<double>(begin) + length * static_cast<double>(k) / 100.0;
    const auto i = std::min(static_cast<std::size_t>(position), end - 1);
    const double t = position - static_cast<double>(i);
    curve[k] = samples[i] + t * (samples[i + 1] - samples[i]);
  }
  return curve;
}

CycleCurve resample_percent(std::span<const double> percent, std::span<const double> values) {
  assert(percent.size() == values.size() && !percent.empty());
  CycleCurve curve{};
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    const double p = static_cast<double>(k);
    const auto right = std::upper_bound(percent.begin(), percent.end(), p);
    if (right == percent.begin()) {
      curve[k] = values.front();
    } else if (right == percent.end()) {
      curve[k] = values.back();
    } else {
      const auto i = static_cast<std::size_t>(right - percent.begin());
      const double t = (p - percent[i - 1]) / (percent[i] - percent[i - 1]);
      curve[k] = values[i - 1] + t * (values[i] - values[i - 1]);
    }
  }
  return curve;
}

CycleCurve mean_cycle(std::span<const double> samples, std::span<const Stride> strides) {
  CycleCurve mean{};
  if (strides.empty()) {
    mean.fill(std::numeric_limits<double>::quiet_NaN());
    return mean;
  }
  const std::size_t first = strides.size() >= 3 ? 1 : 0;
  for (std::size_t s = first; s < strides.size(); ++s) {
    const CycleCurve one = normalize_cycle(samples, strides[s].begin_frame, strides[s].end_frame);
    for (std::size_t k = 0; k < kCycleSamples; ++k) mean[k] += one[k];
  }
  const auto count = static_cast<double>(strides.size() - first);
  for (double& value : mean) value /= count;
  return mean;
}

std::vector<double> joint_series(const Clip& clip, int side, Joint joint) {
  std::vector<double> values;
  values.reserve(clip.frames.size());
  for (const Frame& frame : clip.frames) {
    const LegFrame& leg = frame.legs[side];
    switch (joint) {
      case Joint::kHip:
        values.push_back(leg.hip_deg);
        break;
      case Joint::kKnee:
        values.push_back(leg.knee_deg);
        break;
      case Joint::kAnkle:
        values.push_back(leg.ankle_deg);
        break;
      case Joint::kBall:
        values.push_back(leg.ball_deg);
        break;
    }
  }
  return values;
}

JointCurves mean_joint_curves(const Clip& clip, int side, std::span<const Stride> strides) {
  return {mean_cycle(joint_series(clip, side, Joint::kHip), strides),
          mean_cycle(joint_series(clip, side, Joint::kKnee), strides),
          mean_cycle(joint_series(clip, side, Joint::kAnkle), strides)};
}

namespace {
// A leg without strides (NaN curve) leaves the other leg's curve as the average.
double mean_of_available(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return 0.5 * (a + b);
}
}  // namespace

JointCurves average(const JointCurves& a, const JointCurves& b) {
  JointCurves mean;
  for (std::size_t k = 0; k < kCycleSamples; ++k) {
    mean.hip[k] = mean_of_available(a.hip[k], b.hip[k]);
    mean.knee[k] = mean_of_available(a.knee[k], b.knee[k]);
    mean.ankle[k] = mean_of_available(a.ankle[k], b.ankle[k]);
  }
  return mean;
}

}  // namespace fuzzygait::motion
