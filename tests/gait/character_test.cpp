// The character's step: a small plain state, no allocation per step, the same bits for the same inputs.
#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>

#include "support/allocation_counter.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

TEST(Character, StateIsASmallPlainStruct) {
  EXPECT_TRUE(std::is_trivially_copyable_v<CharacterState>);
  EXPECT_LT(sizeof(CharacterState), 1024u);
}

TEST(Character, StepDoesNotAllocate) {
  const auto t = world::Terrain::build(spec("stairs:0.17:0.28:4")).value();
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto gait = Gait::build(settings, t, builtin_set("default"));
  ASSERT_TRUE(gait.ok());
  auto ws = builtin_set("default").make_workspace();
  auto state = gait->start({});
  for (int i = 0; i < 100; ++i) gait->step(state, ws);
  const long before = fuzzygait::testing::allocation_count();
  for (int i = 0; i < 5000; ++i) gait->step(state, ws);
  EXPECT_EQ(fuzzygait::testing::allocation_count(), before);
  EXPECT_GT(state.steps, 4u);
}

TEST(Character, SameInputsSameBits) {
  const auto t = world::Terrain::build(spec("slope:6")).value();
  WalkSettings settings;
  settings.body = body::from_height(1.6);
  auto gait = Gait::build(settings, t, builtin_set("default"));
  auto ws = builtin_set("default").make_workspace();
  auto a = gait->start({true, 3}), b = gait->start({true, 3});
  for (int i = 0; i < 3000; ++i) {
    gait->step(a, ws);
    gait->step(b, ws);
  }
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

TEST(Character, BuildRefusesNonsense) {
  const world::Terrain t;
  WalkSettings settings;
  settings.step_length_m = -1.0;
  EXPECT_FALSE(Gait::build(settings, t, builtin_set("default")).ok());
  settings.step_length_m = 0.7;
  settings.time_step_s = 0.0;
  EXPECT_FALSE(Gait::build(settings, t, builtin_set("default")).ok());
}

TEST(Character, HeavierStyleWalksSlowerWithMoreKnee) {
  WalkCase light{"light", body::from_height(1.75), spec("flat")}, heavy = light;
  light.controllers = "light";
  heavy.controllers = "heavy";
  const auto a = run_and_judge(light), b = run_and_judge(heavy);
  EXPECT_GT(a.gait.cadence_steps_per_min, b.gait.cadence_steps_per_min + 15.0);
  EXPECT_GT(a.gait.median_step_m, b.gait.median_step_m);
  EXPECT_LT(a.gait.swing_knee_peak_deg[0], b.gait.swing_knee_peak_deg[0]);
  EXPECT_LE(b.checks.max_penetration_m, 0.005);
  EXPECT_LE(a.checks.max_penetration_m, 0.005);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
