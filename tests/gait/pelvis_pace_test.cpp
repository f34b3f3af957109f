// The pelvis moves on at an even pace (Gait::paced_ankle): the hip joint centre neither surges while the
// landing foot rolls flat nor stops at toe off. Judged from motion.csv read back, over the strides after the
// first 1.5 s, as the forward speed between frames against its mean. Before the paced ankle, a level walk
// went from 2.26 m/s in double support to 0.05 (and back) every step, at a mean of 1.2.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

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
  EXPECT_GE(pace.slowest, pace.mean * (1.0 - p.spread));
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
                                           PaceCase{"stairs:0.15:0.3:8", "default", 1.4, 0.9}));

}  // namespace
}  // namespace fuzzygait::gait::testing
