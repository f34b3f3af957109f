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

// Twelve steps of a shipped set from standing, sampled at `fps`.
WalkResult twelve_steps(const char* controllers, const char* terrain_spec, double height_m, double fps) {
  auto terrain = world::Terrain::build(spec(terrain_spec));
  EXPECT_TRUE(terrain.ok());
  if (!terrain.ok()) return {};
  WalkSettings settings;
  settings.body = body::from_height(height_m);
  auto gait = Gait::build(settings, *terrain, builtin_set(controllers));
  EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
  if (!gait.ok()) return {};
  return simulate_walk(*gait, {12, fps, {}});
}

TEST_P(SwingKnee, FlexesFromPreSwingThroughToeOffToItsPeak) {
  const KneeCase& k = GetParam();
  const auto walk = twelve_steps(k.controllers, k.terrain, k.height_m, 240.0);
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

// How fast the knee folds in early swing, seen at 60 frames/s. The shipped knee_lift rushed the lift in
// at once and then crept into its peak ("start fast, end stay"): the knee snapped by 13 deg in the frame
// after toe off, then stood still (0.7 deg a frame) before it went on to its peak; its fastest fold was
// 860-1040 deg/s on level ground, 1470-1860 deg/s up an 8 deg slope (Winter: about 390 deg/s at toe off).
// Now the lift starts slow and eases into the peak slowly: 630-730 and 820-950 deg/s.
double fastest_early_fold_deg_per_s(const motion::Clip& clip) {
  double fastest = 0.0;
  for (std::size_t side = 0; side < 2; ++side) {
    const auto knee = [&](std::size_t f) { return clip.frames[f].legs[side].knee_deg; };
    for (std::size_t f = 1; f < clip.frames.size(); ++f) {
      if (!(clip.frames[f - 1].legs[side].contact && !clip.frames[f].legs[side].contact)) continue;
      std::size_t landing = f;
      while (landing < clip.frames.size() && !clip.frames[landing].legs[side].contact) ++landing;
      if (landing == clip.frames.size()) continue;
      std::size_t at_peak = f;
      for (std::size_t g = f; g < landing; ++g) at_peak = knee(g) > knee(at_peak) ? g : at_peak;
      for (std::size_t g = f; g <= at_peak; ++g) {
        const double dt = clip.frames[g].time_s - clip.frames[g - 1].time_s;
        fastest = std::max(fastest, (knee(g) - knee(g - 1)) / dt);
      }
    }
  }
  return fastest;
}

struct FoldCase {
  const char* controllers;
  double height_m;
  const char* terrain;
  double limit_deg_per_s;
};

class EarlySwing : public ::testing::TestWithParam<FoldCase> {};

TEST_P(EarlySwing, TheKneeFoldsWithoutASnapAtToeOff) {
  const FoldCase& k = GetParam();
  const auto walk = twelve_steps(k.controllers, k.terrain, k.height_m, 60.0);
  ASSERT_EQ(walk.steps_taken, 12);
  const double fastest = fastest_early_fold_deg_per_s(walk.clip);
  std::printf("%s, %.2f m, %s: fastest knee fold toe off to peak %.0f deg/s\n", k.controllers, k.height_m,
              k.terrain, fastest);
  EXPECT_GT(fastest, 200.0);  // it does fold
  EXPECT_LE(fastest, k.limit_deg_per_s);
}

std::vector<FoldCase> fold_cases() {
  std::vector<FoldCase> cases;
  for (double height : {1.50, 1.75, 1.95}) {
    cases.push_back({"default", height, "flat", 800.0});
    cases.push_back({"default", height, "slope:-8", 800.0});
    cases.push_back(
        {"default", height, "slope:8", 1100.0});  // uphill the knee folds further: the ground rises ahead
  }
  // The presets had the same rules: light 958 deg/s, heavy (a slow walk) 1754; now about 860 both.
  cases.push_back({"light", 1.75, "flat", 900.0});
  cases.push_back({"heavy", 1.75, "flat", 900.0});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(ShippedSets, EarlySwing, ::testing::ValuesIn(fold_cases()));

}  // namespace
}  // namespace fuzzygait::gait::testing
