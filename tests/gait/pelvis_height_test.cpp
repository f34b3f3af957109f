// The pelvis's height goes on smoothly through the stance's events (src/gait/pelvis_height.cpp): the hip's
// vertical velocity, from one internal step to the next, changes by little (its acceleration stays
// bounded), instead of jumping at every heel strike as the stance passes to the new leg and at the
// stance's key poses. Before, in one step of 1/480 s: 0.35-0.57 m/s on level ground, 0.67 on a slope up,
// 1.6 on stairs up and 7.7 on stairs down (a forefoot settling flat dropped the hip 1.6 cm at once).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct HeightCase {
  const char* controllers;
  const char* terrain;
  double height_m;
  // m/s per step of 1/480 s (0.1: ~50 m/s^2). On stairs a landing resolved inside a step joins two legs'
  // courses in that step: going up, the old stance leg's course turns down (-0.36 m/s) in the last steps
  // before the landing, by up to 0.38 m/s over these bodies (0.47 over 42 flights of 15-18 cm before the
  // start from standing gathered speed; then the 1.75 m walk happened to see 0.29). Going down, 0.25 at most
  // since a stance leg that cannot take the whole offset takes what it can (it dropped it, 0.65 m/s).
  double limit = 0.15;
};

// The largest change of the hip's vertical velocity between consecutive internal steps after the first
// second (the start from standing), m/s, with the time it happens.
std::pair<double, double> largest_velocity_change(const HeightCase& p) {
  const auto walk = stepped_walk(p.controllers, p.terrain, p.height_m);
  if (!walk.gait) return {1e9, 0.0};
  const Gait* gait = &*walk.gait;
  auto ws = gait->controllers().make_workspace();
  auto state = gait->start({});
  double y = state.hip.y, vy = 0.0, t = 0.0;
  std::pair<double, double> largest{0.0, 0.0};
  while (state.steps < 12 && state.time_s < 20.0) {
    gait->step(state, ws);
    const double v = (state.hip.y - y) / (state.time_s - t);
    if (state.time_s > 1.0) largest = std::max(largest, std::pair<double, double>{std::abs(v - vy), state.time_s});
    y = state.hip.y, vy = v, t = state.time_s;
  }
  return largest;
}

class PelvisHeight : public ::testing::TestWithParam<HeightCase> {};

TEST_P(PelvisHeight, VerticalVelocityHasNoJumps) {
  const HeightCase& p = GetParam();
  const auto [change, at] = largest_velocity_change(p);
  std::printf("%s, %s, %.2f m: largest change of the hip's vertical velocity in one step %.3f m/s (at %.3f s)\n",
              p.controllers, p.terrain, p.height_m, change, at);
  EXPECT_LE(change, p.limit);
}

INSTANTIATE_TEST_SUITE_P(
    PresetsBodiesTerrains, PelvisHeight,
    ::testing::Values(HeightCase{"default", "flat", 1.75}, HeightCase{"default", "flat", 1.5},
                      HeightCase{"default", "flat", 1.95}, HeightCase{"light", "flat", 1.75},
                      HeightCase{"heavy", "flat", 1.75}, HeightCase{"default", "slope:8", 1.75},
                      HeightCase{"default", "slope:-8", 1.75},
                      HeightCase{"default", "stairs:0.17:0.28:8", 1.55, 0.45},
                      HeightCase{"default", "stairs:0.17:0.28:8", 1.75, 0.45},
                      HeightCase{"default", "stairs:0.17:0.28:8", 1.95, 0.45},
                      HeightCase{"default", "stairs:-0.17:0.28:8", 1.55, 0.35},
                      HeightCase{"default", "stairs:-0.17:0.28:8", 1.75, 0.35},
                      HeightCase{"default", "stairs:-0.17:0.28:8", 1.95, 0.35}));

// The hip is highest at mid-stance and falls from there to the next landing (Winter: it moves up and down
// twice a stride, highest at mid-stance), instead of dipping and rising again as the heel leaves the ground:
// the default heel_rise began at its full rate (5.3 mm down and up again in every step); it now starts slow,
// a little earlier (heel_rise_share 0.5), and slows the fall. The largest rise after a fall from the step's
// peak, per step from landing to landing after the first second, of the hip's height over the ground, mm. On
// level ground only: on a slope the stance leg's push lifts the hip over the ground late in the step.
double largest_rebound_mm(const char* controllers, const char* terrain_spec, double height_m) {
  const auto walk = stepped_walk(controllers, terrain_spec, height_m);
  if (!walk.gait) return 1e9;
  const Gait* gait = &*walk.gait;
  auto ws = gait->controllers().make_workspace();
  auto state = gait->start({});
  std::vector<double> step_heights;
  double largest = 0.0;
  const auto judge = [&] {
    if (step_heights.size() < 4) return;
    const auto half = step_heights.begin() + static_cast<std::ptrdiff_t>(step_heights.size() / 2);
    auto at = std::max_element(step_heights.begin(), half);
    double lowest = *at;
    for (; at != step_heights.end(); ++at) {
      lowest = std::min(lowest, *at);
      largest = std::max(largest, *at - lowest);
    }
  };
  auto steps = state.steps;
  while (state.steps < 12 && state.time_s < 20.0) {
    gait->step(state, ws);
    if (state.steps != steps) {
      if (state.time_s > 1.0) judge();
      step_heights.clear();
      steps = state.steps;
    }
    step_heights.push_back(state.hip.y -
                           walk.terrain->height_at(state.hip.x));  // over the ground: slopes too
  }
  return 1000.0 * largest;
}

struct PeakCase {
  const char* controllers;
  const char* terrain;
  double height_m;
};

class PelvisPeak : public ::testing::TestWithParam<PeakCase> {};

TEST_P(PelvisPeak, HighestAtMidStanceThenFallsToTheLanding) {
  const PeakCase& p = GetParam();
  const double rebound = largest_rebound_mm(p.controllers, p.terrain, p.height_m);
  std::printf("%s, %s, %.2f m: largest rise after the hip's fall from its peak in a step %.2f mm\n",
              p.controllers, p.terrain, p.height_m, rebound);
  EXPECT_LE(rebound, 1.5);
}

// The presets rose again by 5.5 (light) and 7.3 mm (heavy); heavy's heel now rises from 0.6 of the step, not
// 0.68.
INSTANTIATE_TEST_SUITE_P(ShippedSets, PelvisPeak,
                         ::testing::Values(PeakCase{"default", "flat", 1.5},
                                           PeakCase{"default", "flat", 1.75},
                                           PeakCase{"default", "flat", 1.95}, PeakCase{"light", "flat", 1.75},
                                           PeakCase{"heavy", "flat", 1.75}));

}  // namespace
}  // namespace fuzzygait::gait::testing
