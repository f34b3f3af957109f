// The speed sweep: the default set asked for each of Schwartz's (2008) five speed groups, by three bodies,
// takes the group's step length and cadence and walks cleanly; its figures beside the group's are printed
// (docs/benchmarks.md carries them). The walk's shape at each speed is the fitted sets' to follow
// (fit_style_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fuzzygait/training/group_walk.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"

namespace fuzzygait::training {
namespace {

TEST(SpeedSweep, TheDefaultSetTakesEachGroupsStepAndCadenceAndWalksCleanly) {
  const auto groups = motion::read_speed_groups(fuzzygait::testing::shared_dir() / "reference/schwartz2008_all_planes.csv");
  ASSERT_TRUE(groups.ok()) << to_string(groups.errors());
  const auto set = gait::ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  const auto level = world::Terrain::build(world::parse_terrain_spec("flat").value()).value();
  for (double height : {1.55, 1.75, 1.95}) {
    for (const auto& g : *groups) {
      // Asked for the speed alone: the set's style controller chooses the step.
      const auto w = walk_group(*set, level, height, g, 14, true);
      ASSERT_TRUE(w.walked) << g.name << " " << height;
      const double leg = w.leg_length_m;
      EXPECT_NEAR(w.step_m, g.step_leg_lengths * leg, 1e-9) << g.name;
      const double cadence = w.tempo_steps_per_min / 60.0 / std::sqrt(gait::kGravityM_S2 / leg);
      EXPECT_NEAR(cadence, g.speed / g.step_leg_lengths, 1e-9) << g.name;
      EXPECT_TRUE(physically_clean(w.checks)) << g.name << " " << height;
      const auto& c = w.curves;
      std::printf("%.2f m %-9s stance %.1f (%.0f), swing peak %.1f (%.1f), loading %.1f (%.1f); knee %.1f/%.3f/%.0f%%, "
                  "hip %.1f/%.3f/%.0f%%, ankle %.1f/%.3f/%.0f%%; excursion %.1f cm\n",
                  height, g.name.c_str(), w.stance_percent, g.foot_off_percent, c.swing_knee_peak_deg,
                  c.group_swing_knee_peak_deg, c.knee_loading_peak_deg, c.group_knee_loading_peak_deg,
                  c.knee.rmse_deg, c.knee.r, 100.0 * c.knee.inside_sd, c.hip.rmse_deg, c.hip.r,
                  100.0 * c.hip.inside_sd, c.ankle.rmse_deg, c.ankle.r, 100.0 * c.ankle.inside_sd,
                  100.0 * w.pelvis_excursion_m);
    }
  }
}

}  // namespace
}  // namespace fuzzygait::training
