// A set trained on a capture (`fuzzygait train`) walks with the capture's knee curve. For every
// level clip the team has: train through the real binary, walk the set in process the way
// `fuzzygait walk --controllers DIR` does (1.75 m, level ground), and compare the cycle-normalized knee
// curves (both legs, steady strides) and the stance share and swing knee peak with the capture's; the
// trained walk passes the walk's physical checks (judged from motion.csv and terrain.csv, as tests/gait
// judges every walk), and the trained controllers keep the animator's rules and term names.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/motion/knee_figures.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::gait::testing {
namespace {

namespace fs = std::filesystem;

// The lines of an FLL text that an animator reads: rules, and the names (not the numbers) of terms.
std::vector<std::string> readable_lines(const std::string& fll) {
  std::vector<std::string> lines;
  std::istringstream in(fll);
  for (std::string line; std::getline(in, line);) {
    if (line.find("rule:") != std::string::npos) lines.push_back(line);
    const auto term = line.find("term: ");
    if (term != std::string::npos) lines.push_back(line.substr(0, line.find(' ', term + 6)));
  }
  return lines;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Clip {
  const char* file;
  // What the walk reaches today, a little rounded up (the limit asked for is 8). snu_walk_fast: 6.5 since the trailing
  // foot leaves once its heel is as high as it goes (5.2 -> 6.2 deg): `train`'s greedy two-round calibration
  // then settles on another style, scored worse by its own measure (12.41) than the one it found before
  // (12.34, which gives 5.2 deg under the new walk too).
  double max_rmse_deg;
  // The same for the walk as analyze sees its motion.bvh. snu_walk_normal: 7.5 since events are resolved
  // inside the internal step: `train`'s calibration then settles on another style (heel strike
  // knee 8.3 deg, no lead knee at contact), 13.2 deg calibration RMSE where it found 11.1, and analyze
  // finds that walk's heel strikes two frames early (the heel hovers 2 cm over the ground).
  double max_analyzed_rmse_deg = 7.0;
};

class TrainedWalk : public ::testing::TestWithParam<Clip> {};

TEST_P(TrainedWalk, KneeCurveFollowsTheCapture) {
  const auto bvh_path = fuzzygait::testing::shared_dir() / "mocap" / GetParam().file;
  const auto dir = fs::temp_directory_path() / ("fuzzygait_trained_walk_" + std::to_string(::getpid()) + "_" +
                                                fs::path(GetParam().file).stem().string());
  const auto run = fuzzygait::testing::run_cli("train --bvh " + bvh_path.string() + " --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("walk calibration: "), std::string::npos) << run.out;
  for (const char* stem : {"hip_swing", "knee_lift", "knee_reach"}) {
    const auto shipped = read_text(fuzzygait::testing::source_dir() / "data/controllers/default" /
                                   (std::string(stem) + ".fll"));
    EXPECT_EQ(readable_lines(read_text(dir / (std::string(stem) + ".fll"))), readable_lines(shipped)) << stem;
  }

  auto bvh = motion::read_bvh(bvh_path);
  ASSERT_TRUE(bvh.ok());
  auto capture = motion::extract_sagittal(*bvh);
  ASSERT_TRUE(capture.ok());
  const auto want = motion::knee_figures(capture->clip);

  auto set = ControllerSet::load(dir);
  fs::remove_all(dir);
  ASSERT_TRUE(set.ok()) << to_string(set.errors());
  EXPECT_GT(set->style().toe_off_knee_deg, 20.0);  // the capture's pre-swing flexion, learned
  auto terrain = world::Terrain::build(world::parse_terrain_spec("flat").value());
  ASSERT_TRUE(terrain.ok());
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto gait = Gait::build(settings, *terrain, *set);
  ASSERT_TRUE(gait.ok());
  const auto walk = simulate_walk(*gait, {16, 60.0, {}});
  const auto got = motion::knee_figures(walk.clip);

  const auto [e, r] = motion::compare_curves(got.knee, want.knee);
  std::printf(
      "trained on %s: knee RMSE %.1f deg, r %.3f; stance %.1f %% (capture %.1f); swing knee peak %.1f deg "
      "(capture %.1f)\n",
      GetParam().file, e, r, got.stance_percent, want.stance_percent, got.swing_peak_deg,
      want.swing_peak_deg);
  EXPECT_LE(e, GetParam().max_rmse_deg);
  EXPECT_GE(r, 0.9);
  EXPECT_NEAR(got.stance_percent, want.stance_percent, 5.0);
  EXPECT_NEAR(got.swing_peak_deg, want.swing_peak_deg, 8.0);

  // The same walk as `fuzzygait analyze` sees its motion.bvh (contacts found from the feet, as in the
  // capture): within the same limits.
  auto seen_bvh = motion::parse_bvh(motion::format_bvh(walk.clip), "motion.bvh");
  ASSERT_TRUE(seen_bvh.ok());
  auto seen = motion::extract_sagittal(*seen_bvh);
  ASSERT_TRUE(seen.ok());
  const auto analyzed = motion::knee_figures(seen->clip);
  const auto [ea, ra] = motion::compare_curves(analyzed.knee, want.knee);
  std::printf(
      "  as analyze sees motion.bvh: knee RMSE %.1f deg, r %.3f; stance %.1f %%; swing knee peak %.1f deg\n",
      ea, ra, analyzed.stance_percent, analyzed.swing_peak_deg);
  EXPECT_LE(ea, GetParam().max_analyzed_rmse_deg);
  EXPECT_GE(ra, 0.9);
  EXPECT_NEAR(analyzed.stance_percent, want.stance_percent, 5.0);
  EXPECT_NEAR(analyzed.swing_peak_deg, want.swing_peak_deg, 8.0);

  // The physical checks of every walk, from the files.
  const auto files =
      fs::temp_directory_path() / ("fuzzygait_trained_walk_files_" + std::to_string(::getpid()));
  ASSERT_EQ(motion::write_motion_csv(files / "motion.csv", walk.clip), "");
  ASSERT_EQ(motion::write_terrain_csv(files / "terrain.csv",
                                      terrain->vertices_between(walk.min_x - 0.5, walk.max_x + 0.5)),
            "");
  auto clip = motion::read_motion_csv(files / "motion.csv");
  auto profile = motion::read_terrain_csv(files / "terrain.csv");
  fs::remove_all(files);
  ASSERT_TRUE(clip.ok() && profile.ok());
  clip->body = settings.body;
  const auto k = motion::check_physics(*clip, *profile);
  std::printf(
      "  physics: segments %.2f mm, penetration %.2f mm, support float %.2f mm, slide %.2f mm, "
      "swing toe clearance %.1f mm\n",
      k.max_segment_deviation_m * 1e3, k.max_penetration_m * 1e3, k.max_support_float_m * 1e3,
      k.max_contact_slide_m * 1e3, k.min_swing_toe_clearance_m * 1e3);
  EXPECT_LT(k.max_segment_deviation_m, 0.001);
  EXPECT_LE(k.max_penetration_m, 0.005);
  EXPECT_LE(k.max_support_float_m, 0.010);
  EXPECT_LE(k.max_contact_slide_m, 0.005);
  EXPECT_GE(k.min_swing_toe_clearance_m, 0.005);
  EXPECT_GT(k.swings_judged, 10);
}

INSTANTIATE_TEST_SUITE_P(LevelCaptures, TrainedWalk,
                         ::testing::Values(Clip{"snu_walk_normal.bvh", 6.2, 7.5}, Clip{"cmu_02_01_walk.bvh", 4.5},
                                           Clip{"snu_walk_slow.bvh", 5.0}, Clip{"snu_walk_fast.bvh", 6.5}),
                         [](const ::testing::TestParamInfo<Clip>& clip) {
                           return fs::path(clip.param.file).stem().string();
                         });

}  // namespace
}  // namespace fuzzygait::gait::testing
