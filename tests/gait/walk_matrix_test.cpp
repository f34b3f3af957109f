// The physics of a walk over the space the issue names: bodies from a child to a tall adult and odd
// proportions, step lengths 0.5 to 1.05 leg lengths, flat ground, slopes up and down to 15 degrees, stairs up
// and down with risers of 15 to 18 cm, and mixed scenes. Judged from motion.csv and terrain.csv alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct Body {
  const char* name;
  body::SegmentLengths lengths;
};

std::vector<Body> bodies() {
  auto odd = [](double thigh, double shank, double foot) {
    return body::build_segments_from_lengths(thigh, shank, foot).value();
  };
  return {{"child_1_20", body::from_height(1.20)}, {"adult_1_50", body::from_height(1.50)},
          {"adult_1_75", body::from_height(1.75)}, {"tall_1_95", body::from_height(1.95)},
          {"long_thighs", odd(0.50, 0.36, 0.26)},  {"long_shanks", odd(0.36, 0.50, 0.26)}};
}

struct Terrain {
  const char* name;
  world::SceneDescription scene;
  bool level;  // step accuracy is judged on level ground only
};

std::vector<Terrain> terrains() {
  auto mixed = world::read_scene_file(fuzzygait::testing::source_dir() / "tests/world/scenes/mixed.json");
  std::vector<Terrain> t = {
      {"flat", spec("flat"), true},
      {"slope_up_8", spec("slope:8"), false},
      {"slope_up_15", spec("slope:15"), false},
      {"slope_down_8", spec("slope:-8"), false},
      {"slope_down_15", spec("slope:-15"), false},
      {"stairs_up_15", spec("stairs:0.15:0.30:5"), false},
      {"stairs_up_18", spec("stairs:0.18:0.28:5"), false},
      {"stairs_down_15", spec("stairs:-0.15:0.30:5"), false},
      {"stairs_down_18", spec("stairs:-0.18:0.28:5"), false},
  };
  if (mixed.ok()) t.push_back({"mixed_scene", mixed.value(), false});
  return t;
}

struct MatrixCase {
  std::size_t body, terrain;
  double step;
};

std::vector<MatrixCase> all_cases() {
  std::vector<MatrixCase> all;
  const auto b = bodies();
  const auto t = terrains();
  for (std::size_t i = 0; i < b.size(); ++i) {
    for (std::size_t j = 0; j < t.size(); ++j) {
      for (double step : {0.5, 0.7, 0.85, 1.05}) all.push_back({i, j, step});
    }
  }
  return all;
}

// The physical checks on one walk, after one line of its figures for the report.
void expect_physics(const std::string& label, const WalkCase& c, const JudgedWalk& judged) {
  const auto& k = judged.checks;
  std::printf(
      "%s: drift %.2g mm, penetration %.2f mm, float %.2f mm, slide %.2f mm, clearance %.1f mm, "
      "median step %.4f of %.4f m, progress %.2f m\n",
      label.c_str(), k.max_segment_deviation_m * 1e3, k.max_penetration_m * 1e3, k.max_support_float_m * 1e3,
      k.max_contact_slide_m * 1e3, k.min_swing_toe_clearance_m * 1e3, judged.gait.median_step_m,
      judged.requested_step_m, judged.gait.progress_m);
  EXPECT_FALSE(judged.walk.stalled);  // no forced landing
  EXPECT_EQ(judged.walk.steps_taken, c.steps);
  EXPECT_LT(k.max_segment_deviation_m, 0.001);
  EXPECT_LE(k.max_penetration_m, 0.005);
  EXPECT_LE(k.max_support_float_m, 0.010);
  EXPECT_LE(k.max_contact_slide_m, 0.005);
  EXPECT_GE(k.min_swing_toe_clearance_m, 0.005);
  EXPECT_GT(judged.gait.progress_m, 0.5 * c.steps * judged.requested_step_m * 0.5);
}

// A GoogleTest name from a case's words: terrain specs' ':' '.' '-' become '_' '_' 'm'.
std::string test_name(std::string name) {
  for (char& ch : name) {
    if (ch == ':' || ch == '.') ch = '_';
    if (ch == '-') ch = 'm';
  }
  return name;
}

std::string step_suffix(double step) {
  return "_step" + std::to_string(static_cast<int>(std::lround(step * 100)));
}

void judge_case(const MatrixCase& param) {
  const auto body = bodies()[param.body];
  const auto terrain = terrains()[param.terrain];
  WalkCase c{terrain.name, body.lengths, terrain.scene, param.step};
  c.steps = 14;
  const auto judged = run_and_judge(c);
  expect_physics(std::string("matrix ") + body.name + " " + terrain.name + step_suffix(param.step), c,
                 judged);
  if (terrain.level) {
    EXPECT_NEAR(judged.gait.median_step_m, judged.requested_step_m, 0.05 * judged.requested_step_m);
  }
}

std::string case_name(const ::testing::TestParamInfo<MatrixCase>& info) {
  const auto& p = info.param;
  return std::string(bodies()[p.body].name) + "_" + terrains()[p.terrain].name + step_suffix(p.step);
}

class WalkMatrix : public ::testing::TestWithParam<MatrixCase> {};
TEST_P(WalkMatrix, PhysicsHolds) {
  judge_case(GetParam());
}

INSTANTIATE_TEST_SUITE_P(BodiesStepsTerrains, WalkMatrix, ::testing::ValuesIn(all_cases()), case_name);

// Points between and around the matrix above (other heights, risers, runs, grades and steps), so that the
// walk is not tuned to the grid: each case is judged the same way.
struct BetweenCase {
  double height_m;
  const char* terrain;
  double step;
};

std::vector<BetweenCase> between_cases() {
  std::vector<BetweenCase> all;
  for (double height : {1.3, 1.6, 1.85}) {
    for (const char* terrain : {"slope:12", "slope:-12", "stairs:0.16:0.25:5", "stairs:-0.16:0.25:5",
                                "stairs:0.17:0.32:5", "stairs:-0.17:0.32:5", "stairs:-0.18:0.30:6"}) {
      for (double step : {0.6, 0.9}) all.push_back({height, terrain, step});
    }
  }
  return all;
}

class WalkBetween : public ::testing::TestWithParam<BetweenCase> {};
TEST_P(WalkBetween, PhysicsHolds) {
  const auto& p = GetParam();
  WalkCase c{p.terrain, body::from_height(p.height_m), spec(p.terrain), p.step};
  c.steps = 14;
  const auto judged = run_and_judge(c);
  expect_physics("between " + std::to_string(std::lround(p.height_m * 100)) + " cm " + p.terrain + step_suffix(p.step), c,
                 judged);
}

std::string between_name(const ::testing::TestParamInfo<BetweenCase>& info) {
  return test_name(std::to_string(static_cast<int>(std::lround(info.param.height_m * 100))) + "cm_" +
                   info.param.terrain + step_suffix(info.param.step));
}

INSTANTIATE_TEST_SUITE_P(HeightsRisersRuns, WalkBetween, ::testing::ValuesIn(between_cases()), between_name);

// Down stairs where the foot is about as long as the tread or longer (tall walkers and 29-32 cm feet on
// 25-28 cm runs: the foot lands and stays on its ball, heel up, toes over the nosing; the toes leaving a
// tread swing back over its nosing) and where the legs can hardly reach the next tread (short shanks): the
// region a probe of 4816 walks found all its faults in.
struct LongFootCase {
  const char* name;
  body::SegmentLengths lengths;
  const char* terrain;
  double step;
};

std::vector<LongFootCase> long_foot_cases() {
  auto odd = [](double thigh, double shank, double foot) {
    return body::build_segments_from_lengths(thigh, shank, foot).value();
  };
  struct Walker {
    const char* name;
    body::SegmentLengths lengths;
    std::vector<const char*> terrains;
  };
  const std::vector<Walker> walkers = {
      {"tall_1_85", body::from_height(1.85), {"stairs:-0.17:0.25:5", "stairs:-0.18:0.25:5"}},
      {"tall_1_95",
       body::from_height(1.95),
       {"stairs:-0.15:0.25:5", "stairs:-0.17:0.25:5", "stairs:-0.18:0.25:5"}},
      {"foot_29_long_shanks", odd(0.42, 0.56, 0.29), {"stairs:-0.18:0.25:5", "stairs:-0.18:0.28:5"}},
      {"foot_29_long_thighs",
       odd(0.56, 0.40, 0.29),
       {"stairs:-0.15:0.28:5", "stairs:-0.16:0.28:5", "stairs:-0.18:0.25:5"}},
      {"foot_32",
       odd(0.40, 0.40, 0.32),
       {"stairs:-0.15:0.25:5", "stairs:-0.16:0.25:5", "stairs:-0.15:0.30:5", "stairs:-0.17:0.28:5",
        "stairs:-0.18:0.28:5"}},
      {"short_shanks", odd(0.36, 0.26, 0.19), {"stairs:-0.17:0.28:5", "stairs:-0.18:0.32:5"}},
  };
  std::vector<LongFootCase> all;
  for (const auto& w : walkers) {
    for (const char* terrain : w.terrains) {
      for (double step : {0.5, 0.7, 0.9, 1.05}) all.push_back({w.name, w.lengths, terrain, step});
    }
  }
  return all;
}

class WalkLongFeetDown : public ::testing::TestWithParam<LongFootCase> {};
TEST_P(WalkLongFeetDown, PhysicsHolds) {
  const auto& p = GetParam();
  WalkCase c{p.terrain, p.lengths, spec(p.terrain), p.step};
  c.steps = 14;
  const auto judged = run_and_judge(c);
  expect_physics(std::string("long feet ") + p.name + " " + p.terrain + step_suffix(p.step), c, judged);
}

std::string long_foot_name(const ::testing::TestParamInfo<LongFootCase>& info) {
  return test_name(std::string(info.param.name) + "_" + info.param.terrain + step_suffix(info.param.step));
}

INSTANTIATE_TEST_SUITE_P(TreadsShortForTheFoot, WalkLongFeetDown, ::testing::ValuesIn(long_foot_cases()),
                         long_foot_name);

}  // namespace
}  // namespace fuzzygait::gait::testing
