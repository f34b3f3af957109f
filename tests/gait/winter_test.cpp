// The default adult walk against Winter's reference stride, and the gait facts the curves must follow
// when step length, tempo and terrain change (gait_facts.md).
#include <gtest/gtest.h>

#include <algorithm>

#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "support/paths.hpp"
#include "walk_support.hpp"
#include "winter_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

WalkCase adult(const world::SceneDescription& scene = spec("flat")) {
  return {"adult", body::from_height(1.75), scene};
}

TEST(Winter, DefaultAdultWalkMatchesTheReferenceStride) {
  const auto judged = run_and_judge(adult());
  const auto w = winter_of(judged);
  RecordProperty("hip_rmse_deg", std::to_string(w.hip.rmse_deg));
  expect_winter_limits("default adult", judged, w);
}

TEST(GaitFacts, StanceShareFallsAsTheWalkGetsFaster) {
  // Walkers go faster with longer steps and a quicker cadence together (Schwartz 2008: s/L 0.64 slow,
  // 0.85 fast).
  auto slow = adult(), fast = adult();
  slow.tempo = 95.0;
  slow.step_leg_lengths = 0.56;
  fast.tempo = 125.0;
  fast.step_leg_lengths = 0.8;
  const auto a = run_and_judge(slow), b = run_and_judge(fast);
  EXPECT_GT(a.gait.stance_fraction[0], b.gait.stance_fraction[0] + 0.03);
  EXPECT_GT(b.gait.speed_m_per_s, a.gait.speed_m_per_s);
}

double mean_contact_hip_deg(const JudgedWalk& judged) {
  const auto events = motion::events_from_contacts(judged.clip);
  double sum = 0.0;
  int n = 0;
  for (int side = 0; side < 2; ++side) {
    for (std::size_t k = 2; k < events.legs[side].heel_strikes.size(); ++k) {
      sum += judged.clip.frames[events.legs[side].heel_strikes[k]].legs[side].hip_deg;
      ++n;
    }
  }
  return n > 0 ? sum / n : 0.0;
}

TEST(GaitFacts, LongerStepsFlexTheHipMore) {
  auto short_steps = adult(), long_steps = adult();
  short_steps.step_leg_lengths = 0.55;
  long_steps.step_leg_lengths = 0.9;
  EXPECT_GT(mean_contact_hip_deg(run_and_judge(long_steps)), mean_contact_hip_deg(run_and_judge(short_steps)) + 3.0);
}

double max_stance_knee_deg(const JudgedWalk& judged, double from_x) {
  double peak = 0.0;
  for (const auto& f : judged.clip.frames) {
    for (const auto& leg : f.legs) {
      if (leg.contact && leg.ankle.x > from_x) peak = std::max(peak, leg.knee_deg);
    }
  }
  return peak;
}

TEST(GaitFacts, UphillFlexesTheHipAtContactMore) {
  EXPECT_GT(mean_contact_hip_deg(run_and_judge(adult(spec("slope:12")))),
            mean_contact_hip_deg(run_and_judge(adult())) + 3.0);
}

TEST(GaitFacts, DownhillAndStairsDownBendTheStanceKneeMore) {
  const double level = max_stance_knee_deg(run_and_judge(adult()), 2.5);
  EXPECT_GT(max_stance_knee_deg(run_and_judge(adult(spec("slope:-12"))), 2.5), level + 5.0);
  EXPECT_GT(max_stance_knee_deg(run_and_judge(adult(spec("stairs:-0.17:0.28:5"))), 2.2), level + 10.0);
}

TEST(GaitFacts, StairsUpFlexTheSwingKneeMore) {
  auto level = run_and_judge(adult());
  auto stairs = run_and_judge(adult(spec("stairs:0.17:0.28:6")));
  EXPECT_GT(stairs.gait.swing_knee_peak_deg[0], level.gait.swing_knee_peak_deg[0] + 5.0);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
