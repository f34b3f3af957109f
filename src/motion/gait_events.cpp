#include "fuzzygait/motion/gait_events.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzygait::motion {
namespace {

// Flips runs of equal flags shorter than `min_frames` that lie between two runs of the other value.
void merge_short_runs(std::vector<char>& flags, std::size_t min_frames) {
  std::size_t start = 0;
  while (start < flags.size()) {
    std::size_t end = start;
    while (end < flags.size() && flags[end] == flags[start]) ++end;
    const bool inside = start > 0 && end < flags.size();
    if (inside && end - start < min_frames) {
      std::fill(flags.begin() + static_cast<std::ptrdiff_t>(start), flags.begin() + static_cast<std::ptrdiff_t>(end),
                static_cast<char>(!flags[start]));
    }
    start = end;
  }
}

// Contact of one foot point: low relative to the local ground and slow.
std::vector<char> point_contact(const std::vector<Vec2>& path, double fps, const ContactDetection& s) {
  const std::size_t n = path.size();
  const auto window = static_cast<std::size_t>(std::lround(s.ground_window_s * fps));
  std::vector<char> flags(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i > window ? i - window : 0;
    const std::size_t hi = std::min(n - 1, i + window);
    double ground = path[lo].y;
    for (std::size_t j = lo; j <= hi; ++j) ground = std::min(ground, path[j].y);
    const std::size_t a = i > 0 ? i - 1 : i;
    const std::size_t b = i + 1 < n ? i + 1 : i;
    const double speed = b > a ? std::abs(path[b].x - path[a].x) * fps / static_cast<double>(b - a) : 0.0;
    flags[i] = static_cast<char>(path[i].y - ground <= s.height_above_ground_m && speed <= s.speed_m_per_s);
  }
  return flags;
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

void detect_contacts(Clip& clip, const ContactDetection& settings) {
  const std::size_t n = clip.frames.size();
  if (n == 0) return;
  const auto min_run = static_cast<std::size_t>(std::max(1L, std::lround(settings.min_run_s * clip.fps)));
  for (int side = 0; side < 2; ++side) {
    std::vector<Vec2> ankle(n), ball(n);
    for (std::size_t i = 0; i < n; ++i) {
      ankle[i] = clip.frames[i].legs[side].ankle;
      ball[i] = clip.frames[i].legs[side].ball;
    }
    const auto by_ankle = point_contact(ankle, clip.fps, settings);
    const auto by_ball = point_contact(ball, clip.fps, settings);
    std::vector<char> contact(n);
    for (std::size_t i = 0; i < n; ++i) contact[i] = static_cast<char>(by_ankle[i] || by_ball[i]);
    merge_short_runs(contact, min_run);
    for (std::size_t i = 0; i < n; ++i) clip.frames[i].legs[side].contact = contact[i] != 0;
  }
}

}  // namespace fuzzygait::motion
