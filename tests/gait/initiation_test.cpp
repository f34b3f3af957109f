// Gait initiation: a walk from standing starts with the pelvis at rest and gathers speed over the first step
// up to the walk's pace at the first landing (stance.cpp, initiation_pace_x). Before, the pelvis moved off at
// the first step's mean speed at once (0.70 m/s in the first 1/480 s of the default walk) and jumped again
// to the walk's pace at the first landing (0.70 -> 1.20 m/s within one step). Its joints start from rest too
// (character.cpp, moves_dt): over the first step of 1/480 s the fastest joint turned at 1830-3160 deg/s,
// now at 100-220.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct StartCase {
  const char* controllers;
  const char* terrain;
  double height_m;
};

struct StartRun {
  double first_speed = 0.0;     // m/s: the pelvis's forward speed over the first internal step
  double largest_change = 0.0;  // m/s: largest change of that speed from one step to the next, first 2 steps
  double speed_at_landing = 0.0;
  double first_joint_speed = 0.0;  // deg/s: the fastest joint of either leg over the first internal step
};

double fastest_joint_deg_per_s(const CharacterState& a, const CharacterState& b) {
  double fastest = 0.0;
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& p = a.legs[side].angles;
    const auto& q = b.legs[side].angles;
    for (double turn : {q.hip - p.hip, q.knee - p.knee, q.ankle - p.ankle, q.ball - p.ball})
      fastest = std::max(fastest, std::abs(radians_to_degrees(turn)) / (b.time_s - a.time_s));
  }
  return fastest;
}

StartRun run_start(const StartCase& c) {
  StartRun run;
  const auto walk = stepped_walk(c.controllers, c.terrain, c.height_m);
  if (!walk.gait) return {1e9, 1e9, 0.0, 1e9};
  const Gait& gait = *walk.gait;
  auto ws = gait.controllers().make_workspace();
  auto state = gait.start({});
  double x = state.hip.x, t = 0.0, vx = 0.0;
  bool first = true;
  while (state.steps < 2 && state.time_s < 5.0) {
    const int steps_before = static_cast<int>(state.steps);
    const CharacterState before = state;
    gait.step(state, ws);
    if (first) run.first_joint_speed = fastest_joint_deg_per_s(before, state);
    const double v = (state.hip.x - x) / (state.time_s - t);
    if (first) {
      run.first_speed = v;
    } else {
      run.largest_change = std::max(run.largest_change, std::abs(v - vx));
    }
    if (state.steps == 1 && steps_before == 0) run.speed_at_landing = v;
    first = false;
    x = state.hip.x, t = state.time_s, vx = v;
  }
  return run;
}

class Initiation : public ::testing::TestWithParam<StartCase> {};

TEST_P(Initiation, ThePelvisAndTheJointsGatherSpeedFromRest) {
  const StartCase& c = GetParam();
  const StartRun run = run_start(c);
  std::printf(
      "%s, %s, %.2f m: first step %.3f m/s, fastest joint %.0f deg/s; largest change %.3f m/s a step, "
      "%.2f m/s at the first landing\n",
      c.controllers, c.terrain, c.height_m, run.first_speed, run.first_joint_speed, run.largest_change,
      run.speed_at_landing);
  EXPECT_LT(run.first_speed, 0.05);         // at rest, not at 0.7 m/s
  EXPECT_LT(run.first_joint_speed, 250.0);  // before: 1830-3160 deg/s
  EXPECT_LT(run.largest_change, 0.05);
  EXPECT_GT(run.speed_at_landing, 0.5);  // walking by the first landing
}

INSTANTIATE_TEST_SUITE_P(PresetsBodiesTerrains, Initiation,
                         ::testing::Values(StartCase{"default", "flat", 1.75},
                                           StartCase{"default", "flat", 1.5},
                                           StartCase{"default", "flat", 1.95},
                                           StartCase{"light", "flat", 1.75}, StartCase{"heavy", "flat", 1.75},
                                           StartCase{"default", "slope:8", 1.75},
                                           StartCase{"default", "slope:-8", 1.75},
                                           StartCase{"default", "stairs:0.17:0.28:8", 1.75},
                                           StartCase{"default", "stairs:-0.17:0.28:8", 1.75}));

}  // namespace
}  // namespace fuzzygait::gait::testing
