// Pre-swing: with the style's toe_off_knee_deg the trailing knee flexes in double support toward toe
// off (the heel rising as far as that takes, Winter's ~35-40 deg at toe off); without it the trailing leg
// reaches as straight as the pelvis asks. Both keep the planted ball fixed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "support/paths.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

namespace fs = std::filesystem;

// The knee of each leg on its last frame in contact before each toe off, median.
double knee_at_toe_off(const motion::Clip& clip) {
  std::vector<double> knees;
  for (std::size_t side = 0; side < 2; ++side) {
    for (std::size_t f = 1; f < clip.frames.size(); ++f) {
      if (clip.frames[f - 1].legs[side].contact && !clip.frames[f].legs[side].contact) {
        knees.push_back(clip.frames[f - 1].legs[side].knee_deg);
      }
    }
  }
  std::sort(knees.begin(), knees.end());
  return knees.empty() ? 0.0 : knees[knees.size() / 2];
}

// The default controllers with a captured walk's stance knees (snu_walk_normal: 11 deg at contact, 26
// loading, 16.6 mid stance, 21 trailing), and the pre-swing flexion on or off.
Result<ControllerSet> set_with_style(const std::string& name, const std::string& extra) {
  return default_set_edited("pre_swing_" + name, "style.json", [&](const std::string&) {
    return "{ \"lead_knee_contact_deg\": 11, \"knee_loading_deg\": 26, \"knee_midstance_deg\": 16.6, "
           "\"trail_knee_contact_deg\": 21" + extra + " }\n";
  });
}

TEST(PreSwing, TheTrailingKneeFlexesTowardToeOffWhenTheStyleAsks) {
  // Named in style.json, the key is style.json's at every speed (the style controller may name it too).
  auto follows = set_with_style("follows", ", \"toe_off_knee_deg\": 0");
  auto flexing = set_with_style("flexing", ", \"toe_off_knee_deg\": 40");
  ASSERT_TRUE(follows.ok() && flexing.ok());
  EXPECT_DOUBLE_EQ(follows->style().toe_off_knee_deg, 0.0);
  EXPECT_DOUBLE_EQ(flexing->style().toe_off_knee_deg, 40.0);

  auto terrain = world::Terrain::build(spec("flat"));
  ASSERT_TRUE(terrain.ok());
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto plain = Gait::build(settings, *terrain, *follows);
  auto flexed = Gait::build(settings, *terrain, *flexing);
  ASSERT_TRUE(plain.ok() && flexed.ok());
  const auto a = simulate_walk(*plain, {12, 240.0, {}});
  const auto b = simulate_walk(*flexed, {12, 240.0, {}});
  const double knee_plain = knee_at_toe_off(a.clip), knee_flexed = knee_at_toe_off(b.clip);
  std::printf("knee at toe off: %.1f deg following, %.1f deg with toe_off_knee_deg 40\n", knee_plain, knee_flexed);
  EXPECT_GT(knee_flexed, 25.0);
  EXPECT_GT(knee_flexed, knee_plain + 10.0);

  // Still a clean walk: the planted ball does not slide, no foot point goes into the ground.
  auto clip = b.clip;
  clip.body = settings.body;
  const auto checks = motion::check_physics(clip, motion::TerrainPolyline(terrain->vertices_between(b.min_x - 0.5, b.max_x + 0.5)));
  EXPECT_LE(checks.max_contact_slide_m, 0.005);
  EXPECT_LE(checks.max_penetration_m, 0.001);
  EXPECT_LE(checks.max_support_float_m, 0.010);
  EXPECT_GE(checks.min_swing_toe_clearance_m, 0.005);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
