// The pelvis moves on at an even pace (Gait::paced_ankle): the hip joint centre neither surges while the
// landing foot rolls flat nor stops at toe off. Judged from motion.csv read back, over the strides after the
// first 1.5 s, as the forward speed between frames against its mean. Before the paced ankle, a level walk
// went from 2.26 m/s in double support to 0.05 (and back) every step, at a mean of 1.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "support/paths.hpp"

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct Pace {
  double mean = 0.0, slowest = 0.0, fastest = 0.0;
};

Pace pace_of(const motion::Clip& clip) {
  std::vector<double> speeds;
  for (std::size_t f = 1; f < clip.frames.size(); ++f) {
    const auto& a = clip.frames[f - 1];
    const auto& b = clip.frames[f];
    if (a.time_s < 1.5) continue;
    speeds.push_back((b.root.x - a.root.x) / (b.time_s - a.time_s));
  }
  Pace pace;
  if (speeds.empty()) return pace;
  for (double v : speeds) pace.mean += v / static_cast<double>(speeds.size());
  pace.slowest = *std::min_element(speeds.begin(), speeds.end());
  pace.fastest = *std::max_element(speeds.begin(), speeds.end());
  return pace;
}

struct PaceCase {
  const char* terrain;
  const char* controllers;
  double height_m;
  double spread;  // the forward speed stays within mean * (1 -+ spread)
  double slowest_share = -1.0;  // >= 0: the slowest at least this share of the mean (instead of 1 - spread)
};

class PelvisPace : public ::testing::TestWithParam<PaceCase> {};

TEST_P(PelvisPace, NoSurgeNoStall) {
  const PaceCase& p = GetParam();
  WalkCase c(p.terrain, body::from_height(p.height_m), world::parse_terrain_spec(p.terrain).value());
  c.controllers = p.controllers;
  const auto judged = run_and_judge(c);
  ASSERT_EQ(judged.walk.steps_taken, c.steps);
  const Pace pace = pace_of(judged.clip);
  std::printf("%s, %s, %.2f m: hip forward speed %.3f m/s mean, %.3f .. %.3f\n", p.terrain, p.controllers, p.height_m,
              pace.mean, pace.slowest, pace.fastest);
  EXPECT_GT(pace.mean, 0.3);
  EXPECT_GT(pace.slowest, 0.0);  // never backward
  EXPECT_GE(pace.slowest, pace.mean * (p.slowest_share >= 0.0 ? p.slowest_share : 1.0 - p.spread));
  EXPECT_LE(pace.fastest, pace.mean * (1.0 + p.spread));
}

// Level ground is held tight; slopes and stairs (which begin after a level run-up, and change the pace where
// they start) loosely, but never backward and never a dash.
INSTANTIATE_TEST_SUITE_P(Walks, PelvisPace,
                         ::testing::Values(PaceCase{"flat", "default", 1.75, 0.12}, PaceCase{"flat", "default", 1.4, 0.12},
                                           PaceCase{"flat", "default", 1.95, 0.12}, PaceCase{"flat", "light", 1.75, 0.12},
                                           PaceCase{"flat", "heavy", 1.75, 0.12}, PaceCase{"slope:8", "default", 1.75, 0.3},
                                           PaceCase{"slope:-8", "default", 1.75, 0.3},
                                           PaceCase{"slope:15", "default", 1.75, 0.3},
                                           PaceCase{"slope:-15", "default", 1.75, 0.6},
                                           PaceCase{"stairs:0.17:0.28:8", "default", 1.75, 0.9},
                                           PaceCase{"stairs:0.15:0.3:8", "default", 1.4, 0.9},
                                           // Down, the stance ankle reaches its dorsiflexion limit while the knee
                                           // folds: the heel rises to keep the pace (it went back at -0.53 m/s).
                                           // Slow on the stairs against the level run-up's pace: the fastest
                                           // is that pace, about twice the mean.
                                           PaceCase{"stairs:-0.17:0.28:8", "default", 1.75, 1.2, 0.5},
                                           PaceCase{"stairs:-0.15:0.3:8", "default", 1.4, 1.2, 0.5},
                                           PaceCase{"stairs:-0.18:0.25:8", "default", 1.95, 1.2, 0.5},
                                           PaceCase{"stairs:-0.17:0.28:8", "heavy", 1.75, 1.2, 0.5},
                                           PaceCase{"stairs:-0.17:0.28:8", "light", 1.75, 1.2, 0.5}));


// The pace is the stance ankle's controller's to time: an animator who makes it start slow and end fast
// (ankle_stance.fll) gets a pelvis that eases out of each heel strike and hurries into the next.
// Mean forward speed over the first and the last third of each step (heel strike to heel strike).
struct Thirds {
  double early = 0.0, late = 0.0;
};

Thirds thirds_of(const motion::Clip& clip) {
  std::vector<std::size_t> strikes;
  for (std::size_t f = 1; f < clip.frames.size(); ++f)
    for (std::size_t side = 0; side < 2; ++side)
      if (clip.frames[f].legs[side].contact && !clip.frames[f - 1].legs[side].contact && clip.frames[f].time_s > 1.5)
        strikes.push_back(f);
  Thirds t;
  int steps = 0;
  for (std::size_t k = 1; k < strikes.size(); ++k) {
    const std::size_t a = strikes[k - 1], b = strikes[k], third = (b - a) / 3;
    auto speed = [&](std::size_t from, std::size_t to) {
      return (clip.frames[to].root.x - clip.frames[from].root.x) / (clip.frames[to].time_s - clip.frames[from].time_s);
    };
    t.early += speed(a, a + third), t.late += speed(b - third, b), ++steps;
  }
  if (steps > 0) t.early /= steps, t.late /= steps;
  return t;
}

TEST(PelvisPace, TheStanceAnkleControllerTimesIt) {
  auto edited = default_set_edited("pelvis_pace", "ankle_stance.fll", [](std::string fll) {
    auto replace = [&](const std::string& a, const std::string& b) {
      const auto at = fll.find(a);
      EXPECT_NE(at, std::string::npos) << a;
      if (at != std::string::npos) fll.replace(at, a.size(), b);
    };
    replace("  term: steady Triangle 0.700 1.000 1.300\n",
            "  term: slow Triangle 0.200 0.500 0.800\n  term: steady Triangle 0.700 1.000 1.300\n"
            "  term: fast Triangle 1.200 1.500 1.800\n");
    replace("rule: if alpha is start then velocity is steady", "rule: if alpha is start then velocity is slow");
    replace("rule: if alpha is end then velocity is steady", "rule: if alpha is end then velocity is fast");
    return fll;
  });
  ASSERT_TRUE(edited.ok()) << to_string(edited.errors());

  auto terrain = world::Terrain::build(world::parse_terrain_spec("flat").value());
  ASSERT_TRUE(terrain.ok());
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto walk = [&](const ControllerSet& set) {
    return simulate_walk(Gait::build(settings, *terrain, set).value(), {12, 60.0, {}});
  };
  const auto plain = walk(builtin_set("default")), eased = walk(*edited);
  ASSERT_EQ(plain.steps_taken, 12);
  ASSERT_EQ(eased.steps_taken, 12);
  const Thirds a = thirds_of(plain.clip), b = thirds_of(eased.clip);
  std::printf("hip forward speed, first / last third of a step: %.3f / %.3f m/s steady, %.3f / %.3f slow-fast\n",
              a.early, a.late, b.early, b.late);
  EXPECT_NEAR(a.early / a.late, 1.0, 0.1);
  EXPECT_LT(b.early / b.late, 0.8);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
