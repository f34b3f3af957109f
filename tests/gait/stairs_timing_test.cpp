// On stairs people keep a double support in every stride and spend about 66 % of it in stance going up
// (McFadyen & Winter 1988), 60-70 % going down (Beaulieu et al. 2008), folding the swing knee to about
// 95-100 deg (Protopapadaki et al. 2007, 18 cm risers): the default set's walk up and down 15-18 cm risers
// on 26-32 cm treads, for short to tall adults.
#include <gtest/gtest.h>

#include <string>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct StairsCase {
  double height_m;
  const char* stairs;  // rise:run
  double min_stance;   // the share this body keeps on these stairs (people: 0.62-0.70)
};

class StairsUp : public ::testing::TestWithParam<StairsCase> {};

JudgedWalk walk_stairs(const StairsCase& c) {
  WalkCase w{"stairs", body::from_height(c.height_m), spec(std::string("stairs:") + c.stairs + ":12")};
  w.steps = 14;
  return run_and_judge(w);
}

// Landings on the stairs (past the level run-up) where the other foot is already off the ground.
int landings_without_double_support(const motion::Clip& clip, double stairs_x) {
  int hops = 0;
  for (std::size_t i = 1; i < clip.frames.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const auto& now = clip.frames[i].legs[side];
      if (!now.contact || clip.frames[i - 1].legs[side].contact || now.ankle.x < stairs_x) continue;
      if (!clip.frames[i].legs[1 - side].contact) ++hops;
    }
  }
  return hops;
}

TEST_P(StairsUp, KeepsADoubleSupportAndFoldsTheKneeAsPeopleDo) {
  const auto c = GetParam();
  const auto judged = walk_stairs(c);
  const std::string name = std::to_string(c.height_m) + " m, stairs " + c.stairs;
  for (int side = 0; side < 2; ++side) {
    RecordProperty(side == 0 ? "stance_left" : "stance_right", std::to_string(judged.gait.stance_fraction[side]));
    EXPECT_GE(judged.gait.stance_fraction[side], c.min_stance) << name;
    EXPECT_LE(judged.gait.stance_fraction[side], 0.70) << name;
    EXPECT_GE(judged.gait.swing_knee_peak_deg[side], 85.0) << name;
    EXPECT_LE(judged.gait.swing_knee_peak_deg[side], 110.0) << name;
  }
  EXPECT_EQ(landings_without_double_support(judged.clip, 2.3), 0) << name;
}

// Down, the swing foot eases down over the tread between instead of staying at the height it left until
// the last edge (which folded the knee to 113-122 deg under the lowering pelvis of a 1.55 m body).
class StairsDown : public ::testing::TestWithParam<StairsCase> {};

TEST_P(StairsDown, KeepsTheStanceAndFoldsTheKneeAsPeopleDo) {
  const auto c = GetParam();
  const auto judged = walk_stairs(c);
  const std::string name = std::to_string(c.height_m) + " m, stairs " + c.stairs;
  for (int side = 0; side < 2; ++side) {
    EXPECT_GE(judged.gait.stance_fraction[side], c.min_stance) << name;
    EXPECT_LE(judged.gait.stance_fraction[side], 0.70) << name;
    EXPECT_GE(judged.gait.swing_knee_peak_deg[side], 85.0) << name;
    EXPECT_LE(judged.gait.swing_knee_peak_deg[side], 111.0) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(DefaultSet, StairsDown,
                         ::testing::Values(StairsCase{1.55, "-0.15:0.26", 0.59}, StairsCase{1.55, "-0.17:0.28", 0.59},
                                           StairsCase{1.55, "-0.18:0.32", 0.59}, StairsCase{1.75, "-0.15:0.26", 0.59},
                                           StairsCase{1.75, "-0.17:0.28", 0.59}, StairsCase{1.75, "-0.18:0.32", 0.59},
                                           StairsCase{1.95, "-0.15:0.26", 0.59}, StairsCase{1.95, "-0.17:0.28", 0.59},
                                           StairsCase{1.95, "-0.18:0.32", 0.59}));

INSTANTIATE_TEST_SUITE_P(DefaultSet, StairsUp,
                         ::testing::Values(StairsCase{1.55, "0.15:0.26", 0.59}, StairsCase{1.55, "0.17:0.28", 0.55},
                                           StairsCase{1.55, "0.18:0.32", 0.52}, StairsCase{1.75, "0.15:0.26", 0.62},
                                           StairsCase{1.75, "0.17:0.28", 0.60}, StairsCase{1.75, "0.18:0.32", 0.57},
                                           StairsCase{1.95, "0.15:0.26", 0.62}, StairsCase{1.95, "0.17:0.28", 0.62},
                                           StairsCase{1.95, "0.18:0.32", 0.60}));

}  // namespace
}  // namespace fuzzygait::gait::testing
