// Terminal swing as a trained style shapes it. Heel strike on a flexed knee: with heel_strike_knee_deg the
// swing knee unfolds no further in terminal swing and the heel strikes with it flexed (the captures land at
// 10-20 deg); with 0, the starting sets' value, the knee straightens as the foot reaches and the walk is
// the one it always was. An early reach: with knee_reach_share below 1 the lift is down before the landing
// (the knee unfolds earlier, as in the captures); 1 keeps the walk as it was.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "support/paths.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

namespace fs = std::filesystem;

// The default set with `extra` keys ("\"key\": value, ...") added to its style.json.
Result<ControllerSet> default_with_style(const std::string& name, const std::string& extra) {
  return default_set_edited("heel_strike_" + name, "style.json", [&](std::string style) {
    return extra.empty() ? style : style.substr(0, style.rfind('}')) + ", " + extra + " }\n";
  });
}

struct Landing {
  double knee_at_strike = 0.0;       // median over heel strikes, first frame in contact
  double least_late_swing = 90.0;    // smallest knee over the second half of every swing
  double mean_terminal_swing = 0.0;  // mean knee over 70-90 % of every swing
};

Landing landings(const motion::Clip& clip) {
  Landing l;
  std::vector<double> strikes;
  double terminal_frames = 0.0;
  for (std::size_t side = 0; side < 2; ++side) {
    std::size_t off = 0;
    for (std::size_t f = 1; f < clip.frames.size(); ++f) {
      const bool was = clip.frames[f - 1].legs[side].contact, is = clip.frames[f].legs[side].contact;
      if (was && !is) off = f;
      if (!was && is && off > 0) {
        strikes.push_back(clip.frames[f].legs[side].knee_deg);
        for (std::size_t g = off + (f - off) / 2; g < f; ++g)
          l.least_late_swing = std::min(l.least_late_swing, clip.frames[g].legs[side].knee_deg);
        for (std::size_t g = off + 7 * (f - off) / 10; g < off + 9 * (f - off) / 10; ++g) {
          l.mean_terminal_swing += clip.frames[g].legs[side].knee_deg;
          terminal_frames += 1.0;
        }
      }
    }
  }
  std::sort(strikes.begin(), strikes.end());
  l.knee_at_strike = strikes.empty() ? 0.0 : strikes[strikes.size() / 2];
  l.mean_terminal_swing /= std::max(terminal_frames, 1.0);
  return l;
}

WalkResult walk_with(const ControllerSet& set, const world::Terrain& terrain) {
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto gait = Gait::build(settings, terrain, set);
  EXPECT_TRUE(gait.ok());
  return simulate_walk(*gait, {12, 240.0, {}});
}

// The walk's physical checks from its clip, over the ground it walked.
motion::PhysicalChecks physics_of(const WalkResult& walk, const world::Terrain& terrain) {
  auto clip = walk.clip;
  clip.body = body::from_height(1.75);
  return motion::check_physics(
      clip, motion::TerrainPolyline(terrain.vertices_between(walk.min_x - 0.5, walk.max_x + 0.5)));
}

TEST(HeelStrike, TheKneeStaysFlexedIntoContactWhenTheStyleAsks) {
  auto straight = default_with_style("straight", "");
  auto flexed = default_with_style("flexed", "\"heel_strike_knee_deg\": 15");
  ASSERT_TRUE(straight.ok() && flexed.ok());
  auto terrain = world::Terrain::build(spec("flat"));
  ASSERT_TRUE(terrain.ok());
  const auto a = walk_with(*straight, *terrain), b = walk_with(*flexed, *terrain);
  const auto la = landings(a.clip), lb = landings(b.clip);
  std::printf(
      "knee at heel strike: %.1f deg straight, %.1f deg with heel_strike_knee_deg 15 (late swing >= %.1f)\n",
      la.knee_at_strike, lb.knee_at_strike, lb.least_late_swing);
  EXPECT_LT(la.knee_at_strike, 6.0);
  EXPECT_GT(lb.knee_at_strike, 12.0);
  EXPECT_GT(lb.least_late_swing, 14.5);

  // Still a clean walk at the same pace.
  EXPECT_EQ(a.steps_taken, b.steps_taken);
  const auto checks = physics_of(b, *terrain);
  EXPECT_LE(checks.max_contact_slide_m, 0.005);
  EXPECT_LE(checks.max_penetration_m, 0.001);
  EXPECT_LE(checks.max_support_float_m, 0.010);
  EXPECT_GE(checks.min_swing_toe_clearance_m, 0.005);
}

TEST(EarlyReach, TheKneeUnfoldsEarlierWhenTheStyleAsks) {
  auto late = default_with_style("late", "");
  auto early = default_with_style("early", "\"knee_reach_share\": 0.8");
  ASSERT_TRUE(late.ok() && early.ok());
  auto terrain = world::Terrain::build(spec("flat"));
  ASSERT_TRUE(terrain.ok());
  const auto a = walk_with(*late, *terrain), b = walk_with(*early, *terrain);
  const auto la = landings(a.clip), lb = landings(b.clip);
  std::printf(
      "knee over 70-90 %% of the swing: %.1f deg reaching at the landing, %.1f with knee_reach_share 0.8\n",
      la.mean_terminal_swing, lb.mean_terminal_swing);
  EXPECT_LT(lb.mean_terminal_swing, la.mean_terminal_swing - 3.0);
  EXPECT_EQ(a.steps_taken, b.steps_taken);
  const auto checks = physics_of(b, *terrain);
  EXPECT_LE(checks.max_penetration_m, 0.001);
  EXPECT_LE(checks.max_support_float_m, 0.010);
  // Not asserted: the toes pass lower late in the swing (with the default set's timing, under 5 mm);
  // train keeps a share only where its walk still clears 7 mm (tests/gait/trained_walk_test.cpp).
}

TEST(HeelStrike, ZeroIsTheWalkAsItWas) {
  auto zero = default_with_style("zero", "\"heel_strike_knee_deg\": 0, \"knee_reach_share\": 1");
  ASSERT_TRUE(zero.ok());
  auto terrain = world::Terrain::build(spec("flat"));
  ASSERT_TRUE(terrain.ok());
  const auto a = walk_with(builtin_set("default"), *terrain), b = walk_with(*zero, *terrain);
  ASSERT_EQ(a.clip.frames.size(), b.clip.frames.size());
  for (std::size_t f = 0; f < a.clip.frames.size(); ++f) {
    for (std::size_t side = 0; side < 2; ++side) {
      ASSERT_EQ(a.clip.frames[f].legs[side].knee_deg, b.clip.frames[f].legs[side].knee_deg) << f;
      ASSERT_EQ(a.clip.frames[f].legs[side].hip_deg, b.clip.frames[f].legs[side].hip_deg) << f;
    }
    ASSERT_EQ(a.clip.frames[f].root.x, b.clip.frames[f].root.x) << f;
  }
}

}  // namespace
}  // namespace fuzzygait::gait::testing
