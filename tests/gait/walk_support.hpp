#pragma once
// Runs a walk in process and judges it the way the issue does: from motion.csv and terrain.csv alone,
// written to a temporary folder and read back with the motion layer's readers and checks.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <unistd.h>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"
#include "fuzzygait/motion/metrics_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/scene_json.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"

namespace fuzzygait::gait::testing {

struct WalkCase {
  WalkCase(std::string case_name, body::SegmentLengths lengths, world::SceneDescription ground, double step = 0.0)
      : name(std::move(case_name)), body(lengths), scene(std::move(ground)), step_leg_lengths(step) {}
  std::string name;
  body::SegmentLengths body;
  world::SceneDescription scene;
  double step_leg_lengths = 0.0;  // 0: the style's default
  double tempo = 0.0;
  int steps = 12;
  StartPose start;
  std::string controllers = "default";
  double time_step_s = 0.0;  // 0: WalkSettings' default internal step
};

struct JudgedWalk {
  WalkResult walk;
  motion::Clip clip;               // as read back from motion.csv
  motion::TerrainPolyline terrain; // as read back from terrain.csv
  motion::PhysicalChecks checks;
  motion::GaitMetrics gait;
  motion::WalkReport report;
  double requested_step_m = 0.0;
};

inline const ControllerSet& builtin_set(const std::string& name) {
  static const auto default_set = ControllerSet::load_builtin("default");
  static const auto light_set = ControllerSet::load_builtin("light");
  static const auto heavy_set = ControllerSet::load_builtin("heavy");
  const auto& set = name == "light" ? light_set : name == "heavy" ? heavy_set : default_set;
  EXPECT_TRUE(set.ok()) << to_string(set.errors());
  return set.value();
}

// A gait of a shipped set on a terrain spec, for tests that step it themselves (the terrain, held here, outlives
// the gait that points to it). tempo 0: the style's.
struct SteppedWalk {
  std::unique_ptr<world::Terrain> terrain;
  std::optional<Gait> gait;
};

inline SteppedWalk stepped_walk(const std::string& controllers, const std::string& terrain_spec, double height_m,
                                double tempo = 0.0) {
  SteppedWalk walk;
  auto terrain = world::Terrain::build(world::parse_terrain_spec(terrain_spec).value());
  EXPECT_TRUE(terrain.ok()) << to_string(terrain.errors());
  walk.terrain = std::make_unique<world::Terrain>(std::move(terrain).value());
  WalkSettings settings;
  settings.body = body::from_height(height_m);
  settings.tempo_steps_per_min = tempo;
  auto gait = Gait::build(settings, *walk.terrain, builtin_set(controllers));
  EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
  if (gait.ok()) walk.gait.emplace(std::move(gait).value());
  return walk;
}

inline JudgedWalk run_and_judge(const WalkCase& c) {
  JudgedWalk judged;
  auto terrain = world::Terrain::build(c.scene);
  EXPECT_TRUE(terrain.ok()) << to_string(terrain.errors());
  const auto& controllers = builtin_set(c.controllers);
  WalkSettings settings;
  settings.body = c.body;
  settings.step_length_m = c.step_leg_lengths * c.body.leg_length_m();
  settings.tempo_steps_per_min = c.tempo;
  if (c.time_step_s > 0.0) settings.time_step_s = c.time_step_s;
  auto gait = Gait::build(settings, terrain.value(), controllers);
  EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
  judged.requested_step_m = gait->step_length_m();
  judged.walk = simulate_walk(gait.value(), {c.steps, 60.0, c.start});

  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fuzzygait_gait_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  EXPECT_EQ(motion::write_motion_csv(dir / "motion.csv", judged.walk.clip), "");
  EXPECT_EQ(motion::write_terrain_csv(dir / "terrain.csv",
                                      terrain->vertices_between(judged.walk.min_x - 0.5, judged.walk.max_x + 0.5)),
            "");
  auto clip = motion::read_motion_csv(dir / "motion.csv");
  auto profile = motion::read_terrain_csv(dir / "terrain.csv");
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(clip.ok() && profile.ok());
  judged.clip = clip.value();
  judged.clip.body = c.body;
  judged.terrain = profile.value();
  judged.checks = motion::check_physics(judged.clip, judged.terrain);
  judged.gait = motion::measure_gait(judged.clip, motion::events_from_contacts(judged.clip));
  judged.report = motion::make_walk_report(judged.clip, &judged.terrain);
  return judged;
}

inline world::SceneDescription spec(const std::string& text) {
  auto scene = world::parse_terrain_spec(text);
  EXPECT_TRUE(scene.ok()) << text;
  return scene.ok() ? scene.value() : world::SceneDescription{};
}

// The shipped default set with one file's text edited (`edit` gets the shipped text, returns the new one),
// loaded from a temporary copy: an animator's edit, tried by a test.
inline Result<ControllerSet> default_set_edited(const std::string& tag, const std::string& file,
                                                const std::function<std::string(std::string)>& edit) {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / ("fuzzygait_set_" + std::to_string(::getpid()) + "_" + tag);
  fs::create_directories(dir);
  const auto from = fuzzygait::testing::source_dir() / "data/controllers/default";
  for (const auto& entry : fs::directory_iterator(from)) {
    fs::copy_file(entry.path(), dir / entry.path().filename(), fs::copy_options::overwrite_existing);
  }
  std::ifstream in(from / file);
  std::ofstream(dir / file) << edit(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  auto set = ControllerSet::load(dir);
  fs::remove_all(dir);
  return set;
}

}  // namespace fuzzygait::gait::testing
