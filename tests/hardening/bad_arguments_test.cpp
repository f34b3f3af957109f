// Nonsense on the command line: exit status 2 with a message that names the option or the file, no crash,
// and no output folder made.
#include <gtest/gtest.h>

#include <string>

#include "hardening/scratch_dir.hpp"

namespace fuzzygait::testing {
namespace {

struct BadArguments {
  const char* name;
  const char* arguments;  // after `fuzzygait`; OUT is replaced by the test's output folder
  const char* mentions;   // the message must contain this (the option, the spec or the file)
};

void PrintTo(const BadArguments& bad, std::ostream* out) { *out << bad.arguments; }

const BadArguments kBadArguments[] = {
    {"step_zero", "walk --step 0 --out OUT", "--step"},
    {"step_negative", "walk --step -0.5 --out OUT", "--step"},
    {"step_nan", "walk --step nan --out OUT", "--step"},
    {"step_word", "walk --step long --out OUT", "--step"},
    {"step_absurd", "walk --step 50 --out OUT", "--step"},
    {"height_zero", "walk --height 0 --out OUT", "--height"},
    {"height_negative", "walk --height -1.75 --out OUT", "--height"},
    {"height_infinite", "walk --height inf --out OUT", "--height"},
    {"height_absurd", "walk --height 40 --out OUT", "height"},
    {"fps_zero", "walk --fps 0 --out OUT", "--fps"},
    {"fps_negative", "walk --fps -60 --out OUT", "--fps"},
    {"fps_nan", "walk --fps nan --out OUT", "--fps"},
    {"steps_zero", "walk --steps 0 --out OUT", "--steps"},
    {"steps_negative", "walk --steps -4 --out OUT", "--steps"},
    {"steps_beyond_int", "walk --steps 99999999999 --out OUT", "--steps"},
    {"frames_beyond_memory", "walk --steps 100000 --fps 1000 --out OUT", "lower --steps or --fps"},
    {"tempo_zero", "walk --tempo 0 --out OUT", "--tempo"},
    {"tempo_negative", "walk --tempo -110 --out OUT", "--tempo"},
    {"knee_lift_negative", "walk --knee-lift -1 --out OUT", "--knee-lift"},
    {"toe_clearance_negative", "walk --toe-clearance -0.02 --out OUT", "--toe-clearance"},
    {"thigh_without_shank", "walk --thigh 0.4 --out OUT", "--thigh"},
    {"height_and_lengths", "walk --height 1.8 --thigh 0.4 --shank 0.4 --foot 0.26 --out OUT", "--height"},
    {"slope_60", "walk --terrain slope:60 --out OUT", "slope:60"},
    {"slope_minus_60", "walk --terrain slope:-60 --out OUT", "slope:-60"},
    {"slope_89", "walk --terrain slope:89 --out OUT", "slope:89"},
    {"slope_without_degrees", "walk --terrain slope: --out OUT", "slope:"},
    {"slope_word", "walk --terrain slope:steep --out OUT", "slope:steep"},
    {"slope_nan", "walk --terrain slope:nan --out OUT", "slope:nan"},
    {"slope_out_of_range", "walk --terrain slope:1e400 --out OUT", "slope:1e400"},
    {"stairs_two_values", "walk --terrain stairs:0.17:0.28 --out OUT", "stairs:0.17:0.28"},
    {"stairs_five_values", "walk --terrain stairs:0.17:0.28:4:5 --out OUT", "stairs:0.17:0.28:4:5"},
    {"stairs_zero_rise", "walk --terrain stairs:0:0.28:4 --out OUT", "stairs:0:0.28:4"},
    {"stairs_zero_run", "walk --terrain stairs:0.17:0:4 --out OUT", "stairs:0.17:0:4"},
    {"stairs_zero_count", "walk --terrain stairs:0.17:0.28:0 --out OUT", "stairs:0.17:0.28:0"},
    {"stairs_a_billion", "walk --terrain stairs:0.17:0.28:1000000000 --out OUT", "stairs:0.17:0.28:1000000000"},
    {"stairs_fractional_count", "walk --terrain stairs:0.17:0.28:2.5 --out OUT", "stairs:0.17:0.28:2.5"},
    {"unknown_terrain", "walk --terrain hills --out OUT", "hills"},
    {"terrain_and_scene", "walk --terrain flat --scene s.json --out OUT", "--scene"},
    {"missing_scene", "walk --scene no_such_scene.json --out OUT", "no_such_scene.json"},
    {"missing_controllers", "walk --controllers no_such_set --out OUT", "no_such_set"},
    {"start_pose_word", "walk --start-pose lying --out OUT", "--start-pose"},
    {"missing_fll_check", "fuzzy check no_such.fll", "no_such.fll"},
    {"missing_fll_eval", "fuzzy eval no_such.fll --grid 3", "no_such.fll"},
    {"missing_fll_format", "fuzzy format no_such.fll -o OUT/x.fll", "no_such.fll"},
    {"grid_zero", "fuzzy eval FLL --grid 0", "--grid"},
    {"eval_without_grid_or_data", "fuzzy eval FLL", "--grid"},
    {"missing_bvh", "analyze no_such.bvh --out OUT", "no_such.bvh"},
    {"analyze_unit_negative", "analyze BVH --unit-m -0.01 --out OUT", "--unit-m"},
    {"missing_walk_folder_plot", "plot curves no_such_walk --out OUT/c.png", "no_such_walk"},
    {"missing_walk_folder_render", "render no_such_walk --out OUT/f.png", "no_such_walk"},
    {"missing_fll_learn", "learn --fll no_such.fll --train no_such.fld --out OUT/t.fll", "no_such.fll"},
    {"learn_zero_epochs", "learn --fll FLL --train FLD --epochs 0 --out OUT/t.fll", "--epochs"},
    {"unknown_command", "sprint --out OUT", "subcommand"},
    {"unknown_option", "walk --sprint 3 --out OUT", "--sprint"},
    {"speed_negative", "walk --speed -1 --out OUT", "--speed"},
    {"speed_too_fast", "walk --speed 5 --out OUT", "--speed"},
    {"speed_step_and_tempo", "walk --speed 1.2 --step 0.6 --tempo 110 --out OUT", "at most two"},
    {"speed_beyond_the_body", "walk --speed 2.9 --height 0.8 --out OUT", "--speed"},
    {"fit_style_missing_groups", "fit-style --groups no_such.csv --out OUT", "no_such.csv"},
    {"fit_style_zero_rounds", "fit-style --groups GROUPS --rounds 0 --out OUT", "--rounds"},
    {"fit_style_height_nonsense", "fit-style --groups GROUPS --heights 0.1 --out OUT", "--heights"},
    {"fit_style_missing_set", "fit-style --groups GROUPS --from no_such_set --out OUT", "no_such_set"},
    {"compare_missing_bvh", "compare --bvh no_such.bvh", "no_such.bvh"},
    {"compare_without_bvh", "compare --controllers default", "--bvh"},
    {"compare_missing_set", "compare --bvh BVH --controllers no_such_set", "no_such_set"},
};

std::string bad_arguments_name(const ::testing::TestParamInfo<BadArguments>& info) { return info.param.name; }

std::string substituted(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class BadArgumentsTest : public ::testing::TestWithParam<BadArguments> {};

TEST_P(BadArgumentsTest, ExitsTwoWithAMessage) {
  const ScratchDir dir("arguments");
  const auto out = dir / "out";
  std::string arguments = substituted(GetParam().arguments, "OUT", out.string());
  arguments = substituted(arguments, "FLL", (source_dir() / "data/learn/sinc.fll").string());
  arguments = substituted(arguments, "FLD", (source_dir() / "data/learn/sinc_training.fld").string());
  arguments = substituted(arguments, "BVH", (shared_dir() / "mocap/cmu_02_01_walk.bvh").string());
  arguments = substituted(arguments, "GROUPS", (shared_dir() / "reference/schwartz2008_all_planes.csv").string());
  // Relative names resolve inside the scratch folder, where nothing else exists.
  const auto result = run_command("cd " + quoted(dir.path()) + " && timeout 120 " + cli_path() + " " + arguments);
  EXPECT_FALSE(looks_like_a_crash(result)) << result.err;
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find(GetParam().mentions), std::string::npos) << result.err;
  EXPECT_EQ(file_count(out), 0);
}

INSTANTIATE_TEST_SUITE_P(CommandLine, BadArgumentsTest, ::testing::ValuesIn(kBadArguments), bad_arguments_name);

}  // namespace
}  // namespace fuzzygait::testing
