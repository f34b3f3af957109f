// The trailing knee flexes without a pause from pre-swing, through toe off, to its swing peak (Winter: the
// knee flexes continuously from about 40 % of the stride to the ~70 % peak). Before the fix the heel reached
// its highest (max_heel_rise_deg) some 30 ms before the planned toe off and the planted ball held the foot
// while the pelvis went on, so the knee unfolded just before the foot left: by 8 to 23 deg in these walks
// (26 -> 21 deg at 60 fps in the default level walk, with a kink in the hip curve); and where the pelvis
// sank onto a slope down and flexed the trailing knee past its aim, it unfolded back to the aim (1.4-1.8).
// Judged in process at 240 frames/s, fine enough to see a dip of a few internal steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

constexpr double kToleranceDeg = 0.5;

struct KneeRun {
  int swings = 0;           // toe offs judged
  double worst_drop = 0.0;  // deg: the knee's largest fall below its highest so far, strike to peak
  double mean_peak = 0.0;   // deg: the swing knee's peak
};

// One leg's swing from the other foot's strike (pre-swing begins) through toe off to the knee's peak in
// the swing: how far the knee falls below the highest it reached on the way (0 when it only flexes).
double drop_to_peak(const motion::Clip& clip, std::size_t side, std::size_t strike, std::size_t toe_off,
                    double* peak) {
  std::size_t landing = toe_off;
  while (landing < clip.frames.size() && !clip.frames[landing].legs[side].contact) ++landing;
  std::size_t at_peak = toe_off;
  for (std::size_t f = toe_off; f < landing; ++f) {
    if (clip.frames[f].legs[side].knee_deg > clip.frames[at_peak].legs[side].knee_deg) at_peak = f;
  }
  double highest = clip.frames[strike].legs[side].knee_deg, drop = 0.0;
  for (std::size_t f = strike; f <= at_peak; ++f) {
    highest = std::max(highest, clip.frames[f].legs[side].knee_deg);
    drop = std::max(drop, highest - clip.frames[f].legs[side].knee_deg);
  }
  *peak = clip.frames[at_peak].legs[side].knee_deg;
  return drop;
}

// Every toe off with a strike of the other foot before it in the clip (the first step from standing has
// none) and a landing after it.
KneeRun judge_knees(const motion::Clip& clip) {
  KneeRun run;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t other = 1 - side;
    std::size_t strike = 0;
    for (std::size_t f = 1; f < clip.frames.size(); ++f) {
      const auto& before = clip.frames[f - 1].legs;
      const auto& now = clip.frames[f].legs;
      if (!before[other].contact && now[other].contact) strike = f;
      if (!(before[side].contact && !now[side].contact) || strike == 0) continue;
      const bool lands = std::any_of(clip.frames.begin() + static_cast<std::ptrdiff_t>(f), clip.frames.end(),
                                     [&](const motion::Frame& x) { return x.legs[side].contact; });
      if (!lands) continue;
      double peak = 0.0;
      run.worst_drop = std::max(run.worst_drop, drop_to_peak(clip, side, strike, f, &peak));
      run.mean_peak += peak;
      run.swings += 1;
      strike = 0;
    }
  }
  if (run.swings > 0) run.mean_peak /= run.swings;
  return run;
}

struct KneeCase {
  const char* controllers;
  double height_m;
  const char* terrain;
};

class SwingKnee : public ::testing::TestWithParam<KneeCase> {};

TEST_P(SwingKnee, FlexesFromPreSwingThroughToeOffToItsPeak) {
  const KneeCase& k = GetParam();
  auto terrain = world::Terrain::build(spec(k.terrain));
  ASSERT_TRUE(terrain.ok());
  WalkSettings settings;
  settings.body = body::from_height(k.height_m);
  auto gait = Gait::build(settings, *terrain, builtin_set(k.controllers));
  ASSERT_TRUE(gait.ok()) << to_string(gait.errors());
  const auto walk = simulate_walk(*gait, {12, 240.0, {}});
  ASSERT_EQ(walk.steps_taken, 12);
  const KneeRun run = judge_knees(walk.clip);
  std::printf("%s, %.2f m, %s: %d swings, knee drop before its peak %.2f deg at most, peak %.1f deg\n",
              k.controllers, k.height_m, k.terrain, run.swings, run.worst_drop, run.mean_peak);
  EXPECT_GE(run.swings, 8);
  EXPECT_LE(run.worst_drop, kToleranceDeg);
}

std::vector<KneeCase> knee_cases() {
  std::vector<KneeCase> cases;
  for (const char* set : {"default", "light", "heavy"}) {
    for (double height : {1.50, 1.75, 1.95}) {
      for (const char* ground : {"flat", "slope:8", "slope:-8", "slope:15", "slope:-15"}) {
        cases.push_back({set, height, ground});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Presets, SwingKnee, ::testing::ValuesIn(knee_cases()));

}  // namespace
}  // namespace fuzzygait::gait::testing
