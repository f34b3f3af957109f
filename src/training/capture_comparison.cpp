// A set walked at a capture's pace, judged against the capture.
#include "fuzzygait/training/capture_comparison.hpp"

#include <cmath>
#include <vector>

#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/style_controller.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/curves_csv.hpp"
#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::training {
namespace {

// Sixteen steps: the first stride starts from standing and is left out, leaving six or seven steady ones a leg.
constexpr int kSteps = 16;
constexpr double kFramesPerSecond = 120.0;

struct Figures {
  motion::JointCurves curves;
  double stance_percent = 0.0, swing_peak_deg = 0.0;
};

Figures figures_of(const motion::Clip& clip) {
  const auto events = motion::events_from_contacts(clip);
  const auto legs = motion::leg_curves(clip, events);
  const auto metrics = motion::measure_gait(clip, events);
  return {motion::average(legs[0], legs[1]), 50.0 * (metrics.stance_fraction[0] + metrics.stance_fraction[1]),
          0.5 * (metrics.swing_knee_peak_deg[0] + metrics.swing_knee_peak_deg[1])};
}

motion::CurveSimilarity without_offset(motion::CycleCurve walk, const motion::CycleCurve& capture) {
  double offset = 0.0;
  for (std::size_t i = 0; i < motion::kCycleSamples; ++i) offset += capture[i] - walk[i];
  offset /= static_cast<double>(motion::kCycleSamples);
  for (auto& v : walk) v += offset;
  return motion::compare_curves(walk, capture);
}

}  // namespace

Result<CapturePace> pace_of(const motion::Clip& capture) {
  const auto events = motion::events_from_contacts(capture);
  std::vector<double> durations, lengths;
  for (int side : {motion::kLeft, motion::kRight})
    for (const auto& s : motion::steady_strides(motion::strides_of(events.legs[side], side))) {
      durations.push_back(static_cast<double>(s.end_frame - s.begin_frame) / capture.fps);
      lengths.push_back(std::abs(capture.frames[s.end_frame].root.x - capture.frames[s.begin_frame].root.x));
    }
  if (durations.empty())
    return Diagnostics{{"", 0, 0, "the capture has no steady stride (heel strike, toe off, heel strike)"}};
  CapturePace pace;
  pace.strides = durations.size();
  pace.step_m = 0.5 * motion::median(lengths);
  pace.tempo_steps_per_min = 120.0 / motion::median(durations);
  pace.speed = gait::dimensionless_speed(pace.step_m * pace.tempo_steps_per_min / 60.0, capture.body.leg_length_m());
  return pace;
}

Result<CaptureComparison> compare_with_capture(const gait::ControllerSet& set, const motion::Clip& capture) {
  auto pace = pace_of(capture);
  if (!pace) return pace.errors();
  auto terrain = world::Terrain::build(world::parse_terrain_spec("flat").value());
  if (!terrain) return terrain.errors();
  gait::WalkSettings settings;
  settings.body = capture.body;
  settings.step_length_m = pace->step_m;
  settings.tempo_steps_per_min = pace->tempo_steps_per_min;
  auto gait = gait::Gait::build(settings, *terrain, set);
  if (!gait) return gait.errors();
  const auto walk = gait::simulate_walk(*gait, {kSteps, kFramesPerSecond, {}});
  if (walk.stalled) return Diagnostics{{"", 0, 0, "the walk at the capture's pace stalled"}};
  const Figures got = figures_of(walk.clip), want = figures_of(capture);
  CaptureComparison c;
  c.pace = *pace;
  c.hip = without_offset(got.curves.hip, want.curves.hip);
  c.knee = motion::compare_curves(got.curves.knee, want.curves.knee);
  c.ankle = motion::compare_curves(got.curves.ankle, want.curves.ankle);
  c.stance_percent = got.stance_percent;
  c.capture_stance_percent = want.stance_percent;
  c.swing_peak_deg = got.swing_peak_deg;
  c.capture_swing_peak_deg = want.swing_peak_deg;
  return c;
}

}  // namespace fuzzygait::training
