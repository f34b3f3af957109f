#include "fuzzygait/motion/gait_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fuzzygait::motion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Strike {
  std::size_t frame;
  int side;
};

std::vector<Strike> merged_strikes(const GaitEvents& events) {
  std::vector<Strike> strikes;
  for (int side = 0; side < 2; ++side) {
    for (const std::size_t f : events.legs[side].heel_strikes) strikes.push_back({f, side});
  }
  std::sort(strikes.begin(), strikes.end(), [](Strike a, Strike b) { return a.frame < b.frame; });
  return strikes;
}

void measure_steps(const Clip& clip, const std::vector<Strike>& strikes, GaitMetrics& out) {
  std::vector<double> step_times;
  for (std::size_t k = 1; k < strikes.size(); ++k) {
    if (strikes[k].side == strikes[k - 1].side) continue;
    const double ahead = clip.frames[strikes[k].frame].legs[strikes[k].side].heel.x;
    const double behind = clip.frames[strikes[k - 1].frame].legs[strikes[k - 1].side].heel.x;
    out.step_lengths_m.push_back(ahead - behind);
    step_times.push_back(clip.frames[strikes[k].frame].time_s - clip.frames[strikes[k - 1].frame].time_s);
  }
  out.median_step_m = median(out.step_lengths_m);
  // From the median step time, so that a capture's pauses and turns do not dilute it.
  const double step_s = median(std::move(step_times));
  out.cadence_steps_per_min = step_s > 0.0 ? 60.0 / step_s : kNaN;
}

// Range of root height over the stride after removing the straight line from its start to its end,
// so a slope or a stair does not count as pelvis motion.
double detrended_range(const Clip& clip, const Stride& stride) {
  const double y0 = clip.frames[stride.begin_frame].root.y;
  const double y1 = clip.frames[stride.end_frame].root.y;
  const double length = static_cast<double>(stride.end_frame - stride.begin_frame);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t f = stride.begin_frame; f <= stride.end_frame; ++f) {
    const double t = static_cast<double>(f - stride.begin_frame) / length;
    const double y = clip.frames[f].root.y - (y0 + t * (y1 - y0));
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi - lo;
}

void measure_strides(const Clip& clip, const GaitEvents& events, GaitMetrics& out) {
  std::vector<double> excursions;
  for (int side = 0; side < 2; ++side) {
    const auto strides = steady_strides(strides_of(events.legs[side], side));
    out.stride_count[side] = static_cast<int>(strides.size());
    std::vector<double> stance, knee_peaks;
    for (const Stride& s : strides) {
      std::size_t contact_frames = 0;
      double peak = -std::numeric_limits<double>::infinity();
      for (std::size_t f = s.begin_frame; f < s.end_frame; ++f) {
        const LegFrame& leg = clip.frames[f].legs[side];
        if (leg.contact) ++contact_frames;
        if (f >= s.toe_off_frame) peak = std::max(peak, leg.knee_deg);
      }
      stance.push_back(static_cast<double>(contact_frames) /
                       static_cast<double>(s.end_frame - s.begin_frame));
      knee_peaks.push_back(peak);
      excursions.push_back(detrended_range(clip, s));
    }
    out.stance_fraction[side] = median(std::move(stance));
    out.swing_knee_peak_deg[side] = median(std::move(knee_peaks));
  }
  out.pelvis_vertical_excursion_m = median(std::move(excursions));
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

GaitMetrics measure_gait(const Clip& clip, const GaitEvents& events) {
  GaitMetrics out;
  if (clip.frames.empty()) return out;
  out.duration_s = clip.frames.back().time_s - clip.frames.front().time_s;
  out.progress_m = clip.frames.back().root.x - clip.frames.front().root.x;
  out.speed_m_per_s = out.duration_s > 0.0 ? out.progress_m / out.duration_s : kNaN;
  measure_steps(clip, merged_strikes(events), out);
  measure_strides(clip, events, out);
  return out;
}

}  // namespace fuzzygait::motion
