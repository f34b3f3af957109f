// fit-style through its binary: a short fit writes a set that loads, whose style.json no longer names the
// keys its style controller sets, whose style.fll reads as rules over the speed groups, and whose walk is
// closer to people's at the groups' speeds than the starting set's (the fit's own score, judged again here).
// A bad table is refused with its file and line, and nothing is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fuzzygait/gait/style.hpp"
#include "fuzzygait/training/style_fit.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"
#include "hardening/scratch_dir.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::training {
namespace {

namespace fs = std::filesystem;
using fuzzygait::testing::read_text;
using fuzzygait::testing::run_cli;

const auto kGroups = fuzzygait::testing::shared_dir() / "reference/schwartz2008_all_planes.csv";

class FitStyle : public ::testing::Test {
 protected:
  fuzzygait::testing::ScratchDir dir_{"fit_style"};
};

double loss_over_groups(const gait::ControllerSet& set, const std::vector<motion::SpeedGroup>& groups) {
  const auto level = world::Terrain::build(world::parse_terrain_spec("flat").value()).value();
  double loss = 0.0;
  for (const auto& g : groups) loss += group_loss(walk_group(set, level, 1.75, g, 10), g);
  return loss;
}

TEST_F(FitStyle, AShortFitWritesASetCloserToPeopleAtEverySpeed) {
  const auto out = dir_ / "fitted";
  const auto run = run_cli("fit-style --groups " + kGroups.string() +
                           " --rounds 1 --level-rounds 1 --heights 1.75 --steps 10 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"style.fll", "style.json", "report.txt", "knee_lift.fll", "hip_swing.fll", "frontal.fll"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_NE(run.out.find("very_fast (0.694), 1.75 m: stance"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("wrote " + out.string()), std::string::npos);

  const auto fitted = gait::ControllerSet::load(out);
  ASSERT_TRUE(fitted.ok()) << to_string(fitted.errors());
  ASSERT_NE(fitted->style_controller(), nullptr);
  EXPECT_TRUE(fitted->follows_speed("knee_loading_deg"));
  EXPECT_TRUE(fitted->follows_speed("double_support_share"));
  const std::string fll = read_text(out / "style.fll");
  EXPECT_NE(fll.find("rule: if speed is slow then step_length_leg_lengths is slow and "), std::string::npos);
  // style.json keeps the starting set's tempo and step (the walk asked for no speed), not the fitted keys.
  std::vector<std::string> keys;
  ASSERT_TRUE(gait::read_style_json(read_text(out / "style.json"), "style.json", {}, &keys).ok());
  EXPECT_EQ(keys, (std::vector<std::string>{"step_length_leg_lengths", "tempo_steps_per_min"}));

  const auto groups = motion::read_speed_groups(kGroups).value();
  const auto start = gait::ControllerSet::load_builtin("default").value();
  const double before = loss_over_groups(start, groups), after = loss_over_groups(*fitted, groups);
  std::printf("fit-style, one round: loss over the five groups %.1f before, %.1f after\n", before, after);
  EXPECT_LT(after, 0.8 * before);
}

TEST_F(FitStyle, ABadTableIsRefusedWithItsFileAndLine) {
  const auto table = dir_ / "groups.csv";
  std::ofstream(table) << "angle,percent_cycle\nknee_flexion,0\n";
  const auto out = dir_ / "never";
  const auto run = run_cli("fit-style --groups " + table.string() + " --out " + out.string());
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find(table.string() + ":1:1: expected the header angle,percent_cycle"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace fuzzygait::training
