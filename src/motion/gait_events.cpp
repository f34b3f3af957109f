#include "fuzzygait/motion/gait_events.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace fuzzygait::motion {
namespace {

// Flips runs of equal flags shorter than `min_frames` that lie between two runs of the other value. A
// flipped run merges with its neighbours, so the scan resumes at the merged run's start: a one-frame
// swing right after a flickering contact is then part of a long swing, not flipped on its own.
void merge_short_runs(std::vector<char>& flags, std::size_t min_frames) {
  std::size_t start = 0;
  std::size_t previous_start = 0;
  while (start < flags.size()) {
    std::size_t end = start;
    while (end < flags.size() && flags[end] == flags[start]) ++end;
    const bool inside = start > 0 && end < flags.size();
    if (inside && end - start < min_frames) {
      std::fill(flags.begin() + static_cast<std::ptrdiff_t>(start),
                flags.begin() + static_cast<std::ptrdiff_t>(end), static_cast<char>(!flags[start]));
      start = previous_start;
      continue;
    }
    previous_start = start;
    start = end;
  }
}

// The lowest height within +-window of each frame, by a monotonic queue: linear in the clip's length.
std::vector<double> local_ground(std::span<const double> height, std::size_t window) {
  const std::size_t n = height.size();
  std::vector<double> ground(n);
  std::deque<std::size_t> candidates;  // indices with increasing heights
  std::size_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t hi = std::min(n - 1, i + window);
    for (; next <= hi; ++next) {
      while (!candidates.empty() && height[candidates.back()] >= height[next]) candidates.pop_back();
      candidates.push_back(next);
    }
    while (candidates.front() + window < i) candidates.pop_front();
    ground[i] = height[candidates.front()];
  }
  return ground;
}

// Contact of one foot point: low relative to the local ground (its lowest height nearby) and slow.
std::vector<char> point_contact(std::span<const double> height, std::span<const double> speed, double fps,
                                const ContactDetection& s) {
  const std::size_t n = height.size();
  const auto window = static_cast<std::size_t>(std::lround(s.ground_window_s * fps));
  const std::vector<double> ground = local_ground(height, window);
  std::vector<char> flags(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    flags[i] =
        static_cast<char>(height[i] - ground[i] <= s.height_above_ground_m && speed[i] <= s.speed_m_per_s);
  }
  return flags;
}

// Central-difference horizontal speed of a sagittal path.
double horizontal_speed(const Clip& clip, int side, Vec2 LegFrame::*point, std::size_t i) {
  const std::size_t n = clip.frames.size();
  const std::size_t a = i > 0 ? i - 1 : i;
  const std::size_t b = i + 1 < n ? i + 1 : i;
  if (b == a) return 0.0;
  const double dx = (clip.frames[b].legs[side].*point).x - (clip.frames[a].legs[side].*point).x;
  return std::abs(dx) * clip.fps / static_cast<double>(b - a);
}

}  // namespace

GaitEvents events_from_contacts(const Clip& clip) {
  GaitEvents events;
  for (std::size_t i = 1; i < clip.frames.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const bool before = clip.frames[i - 1].legs[side].contact;
      const bool now = clip.frames[i].legs[side].contact;
      if (!before && now) events.legs[side].heel_strikes.push_back(i);
      if (before && !now) events.legs[side].toe_offs.push_back(i);
    }
  }
  return events;
}

std::vector<Stride> strides_of(const LegEvents& events, int side) {
  std::vector<Stride> strides;
  for (std::size_t k = 0; k + 1 < events.heel_strikes.size(); ++k) {
    const std::size_t begin = events.heel_strikes[k];
    const std::size_t end = events.heel_strikes[k + 1];
    const auto toe_off = std::upper_bound(events.toe_offs.begin(), events.toe_offs.end(), begin);
    if (toe_off == events.toe_offs.end() || *toe_off >= end) continue;
    strides.push_back({side, begin, *toe_off, end});
  }
  return strides;
}

std::vector<char> detect_foot_contact(std::span<const FootSample> samples, double fps,
                                      const ContactDetection& settings) {
  const std::size_t n = samples.size();
  std::vector<double> ankle_h(n), ankle_v(n), ball_h(n), ball_v(n);
  for (std::size_t i = 0; i < n; ++i) {
    ankle_h[i] = samples[i].ankle_height_m;
    ankle_v[i] = samples[i].ankle_speed_m_per_s;
    ball_h[i] = samples[i].ball_height_m;
    ball_v[i] = samples[i].ball_speed_m_per_s;
  }
  const auto by_ankle = point_contact(ankle_h, ankle_v, fps, settings);
  const auto by_ball = point_contact(ball_h, ball_v, fps, settings);
  std::vector<char> contact(n);
  for (std::size_t i = 0; i < n; ++i) contact[i] = static_cast<char>(by_ankle[i] || by_ball[i]);
  merge_short_runs(contact, static_cast<std::size_t>(std::max(1L, std::lround(settings.min_run_s * fps))));
  return contact;
}

std::vector<Stride> steady_strides(std::vector<Stride> strides) {
  if (strides.empty()) return strides;
  std::vector<std::size_t> lengths;
  for (const Stride& s : strides) lengths.push_back(s.end_frame - s.begin_frame);
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2),
                   lengths.end());
  const auto typical = static_cast<double>(lengths[lengths.size() / 2]);
  std::erase_if(strides, [typical](const Stride& s) {
    const auto length = static_cast<double>(s.end_frame - s.begin_frame);
    return length < typical * 2.0 / 3.0 || length > typical * 1.5;
  });
  return strides;
}

void detect_contacts(Clip& clip, const ContactDetection& settings) {
  const std::size_t n = clip.frames.size();
  for (int side = 0; side < 2; ++side) {
    std::vector<FootSample> samples(n);
    for (std::size_t i = 0; i < n; ++i) {
      const LegFrame& leg = clip.frames[i].legs[side];
      samples[i] = {leg.ankle.y, horizontal_speed(clip, side, &LegFrame::ankle, i), leg.ball.y,
                    horizontal_speed(clip, side, &LegFrame::ball, i)};
    }
    const auto contact = detect_foot_contact(samples, clip.fps, settings);
    for (std::size_t i = 0; i < n; ++i) clip.frames[i].legs[side].contact = contact[i] != 0;
  }
}

}  // namespace fuzzygait::motion
