// The style controller (style.fll): the shipped default chooses Schwartz's step per speed, values between
// groups move linearly, a set's style.json keys stay its own, and a bad style.fll is refused with the file,
// line and what was expected. A walk asked for a speed walks at it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/style_controller.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"

namespace fuzzygait::gait {
namespace {

namespace fs = std::filesystem;

// A style controller over speed with one output of five constants at Schwartz's group speeds.
std::string style_fll(const std::string& output, const std::string& values, const std::string& input = "speed",
                      const std::string& range = "0 1") {
  std::string text = "Engine: style\nInputVariable: " + input + "\n  enabled: true\n  range: " + range +
                     "\n  lock-range: true\n"
                     "  term: very_slow Ramp 0.29 0.172\n  term: slow Triangle 0.172 0.29 0.429\n"
                     "  term: free Triangle 0.29 0.429 0.56\n  term: fast Triangle 0.429 0.56 0.694\n"
                     "  term: very_fast Ramp 0.56 0.694\n"
                     "OutputVariable: " + output + "\n  enabled: true\n  range: 0 100\n  lock-range: false\n"
                     "  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n"
                     "  lock-previous: false\n";
  const char* names[] = {"very_slow", "slow", "free", "fast", "very_fast"};
  std::size_t at = 0;
  for (const char* name : names) {
    const auto next = values.find(' ', at);
    text += std::string("  term: ") + name + " Constant " + values.substr(at, next - at) + "\n";
    at = next == std::string::npos ? values.size() : next + 1;
  }
  text += "RuleBlock: by_speed\n  enabled: true\n  conjunction: none\n  disjunction: none\n  implication: none\n"
          "  activation: General\n";
  for (const char* name : names)
    text += std::string("  rule: if ") + input + " is " + name + " then " + output + " is " + name + "\n";
  return text;
}

Result<StyleController> build(const std::string& text) {
  auto engine = fuzzy::read_fll(text, "style.fll");
  if (!engine) return engine.errors();
  return StyleController::build(*engine, "style.fll");
}

TEST(StyleController, TheDefaultSetChoosesSchwartzsStepAtEachGroupsSpeed) {
  const auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok()) << to_string(set.errors());
  ASSERT_NE(set->style_controller(), nullptr);
  const double speeds[] = {0.172, 0.290, 0.429, 0.560, 0.694}, steps[] = {0.51, 0.64, 0.76, 0.85, 0.92};
  for (int g = 0; g < 5; ++g) EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).step_length_leg_lengths, steps[g]);
  // Halfway between free and fast, halfway between their steps; beyond the groups, the nearest group's.
  EXPECT_NEAR(set->style_at(0.4945).step_length_leg_lengths, 0.805, 1e-12);
  EXPECT_DOUBLE_EQ(set->style_at(0.05).step_length_leg_lengths, 0.51);
  EXPECT_DOUBLE_EQ(set->style_at(0.95).step_length_leg_lengths, 0.92);
  // The knee's loading flexion, the pelvis at contact and the toes' clearance by group too (people's loading
  // peak: 8 deg very slow to 23 fast; the pelvis back between the feet, further back very slow).
  const double loading[] = {7.0, 14.0, 18.0, 22.0, 20.0}, split[] = {0.35, 0.45, 0.45, 0.45, 0.45};
  const double clearance[] = {0.01, 0.014, 0.02, 0.02, 0.02};
  // The swing ankle comes up early and further walking slowly, late walking fast.
  const double swing_ankle[] = {10.0, 7.0, 4.0, 2.0, 0.0}, clear_share[] = {0.3, 0.45, 0.45, 0.55, 0.65};
  for (int g = 0; g < 5; ++g) {
    EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).knee_loading_deg, loading[g]);
    EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).contact_split, split[g]);
    EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).toe_clearance_m, clearance[g]);
    EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).swing_sole_toes_up_deg, swing_ankle[g]);
    EXPECT_DOUBLE_EQ(set->style_at(speeds[g]).ankle_clear_share, clear_share[g]);
  }
  EXPECT_TRUE(set->follows_speed("knee_loading_deg"));
  // The key poses it does not name are style.json's (or the built-in ones) at every speed.
  EXPECT_FALSE(set->follows_speed("knee_midstance_deg"));
  EXPECT_EQ(set->style_at(0.2).knee_midstance_deg, set->style().knee_midstance_deg);
  EXPECT_EQ(set->style_at(0.2).toe_off_knee_deg, 35.0);
}

TEST(StyleController, ValuesBetweenGroupsMoveLinearly) {
  auto style = build(style_fll("knee_loading_deg", "8 12 19 24 23"));
  ASSERT_TRUE(style.ok()) << to_string(style.errors());
  EXPECT_TRUE(style->sets("knee_loading_deg"));
  EXPECT_FALSE(style->sets("knee_midstance_deg"));
  const Style base;
  EXPECT_NEAR(style->style_at(base, 0.172).knee_loading_deg, 8.0, 1e-12);
  EXPECT_NEAR(style->style_at(base, 0.231).knee_loading_deg, 10.0, 1e-12);
  EXPECT_NEAR(style->style_at(base, 0.627).knee_loading_deg, 23.5, 1e-12);
  const std::string keep[] = {"knee_loading_deg"};
  EXPECT_EQ(style->style_at(base, 0.3, keep).knee_loading_deg, base.knee_loading_deg);
}

void expect_refused(const std::string& text, const std::string& says) {
  const auto style = build(text);
  ASSERT_FALSE(style.ok()) << text;
  const std::string message = to_string(style.errors());
  EXPECT_NE(message.find("style.fll"), std::string::npos) << message;
  EXPECT_NE(message.find(says), std::string::npos) << message;
}

TEST(StyleController, RefusesWhatIsNotAStyleController) {
  expect_refused(style_fll("knee_loading_deg", "8 12 19 24 23", "alpha"), "named speed");
  expect_refused(style_fll("knee_bend", "8 12 19 24 23"), "output knee_bend: expected a style key");
  expect_refused(style_fll("tempo_steps_per_min", "80 90 100 110 120"), "tempo follows from the speed");
  // 60 deg of loading is beyond style.json's range (0 to 45): named with the speed where it happens.
  expect_refused(style_fll("knee_loading_deg", "8 12 19 24 60"), "expected 0 to 45 at every speed");
  expect_refused(style_fll("knee_loading_deg", "8 12 19 24 23", "speed", "0.5 0.2"), "minimum <= maximum");
  expect_refused(style_fll("knee_loading_deg", "8 12 19 24 23", "speed", "-1 1"), "finite range from 0");
  // A Mamdani output sampled by its defuzzifier (the bisector) is not a closed form.
  std::string sampled = style_fll("knee_loading_deg", "8 12 19 24 23");
  sampled.replace(sampled.find("aggregation: none"), 17, "aggregation: Maximum");
  sampled.replace(sampled.find("WeightedAverage TakagiSugeno"), 28, "Bisector 100");
  sampled.replace(sampled.find("implication: none"), 17, "implication: Minimum");
  for (const char* name : {"very_slow", "slow", "free", "fast", "very_fast"}) {
    const auto at = sampled.find(std::string("term: ") + name + " Constant", sampled.find("OutputVariable"));
    const auto end = sampled.find('\n', at);
    sampled.replace(at, end - at, std::string("term: ") + name + " Triangle 0 10 20");
  }
  expect_refused(sampled, "closed form");
}

// A set folder with a style.fll: a bad one names the file and line; style.json's keys stay the set's own.
class StyleFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fuzzygait_style_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    for (const auto& entry : fs::directory_iterator(fuzzygait::testing::source_dir() / "data/controllers/default"))
      fs::copy_file(entry.path(), dir_ / entry.path().filename(), fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& file, const std::string& text) { std::ofstream(dir_ / file) << text; }
  fs::path dir_;
};

TEST_F(StyleFolder, ABadStyleControllerIsRefusedWithItsFileAndLine) {
  write("style.fll", style_fll("knee_loading_deg", "8 12 19 24 60"));
  auto set = ControllerSet::load(dir_);
  ASSERT_FALSE(set.ok());
  const std::string message = to_string(set.errors());
  EXPECT_NE(message.find((dir_ / "style.fll").string() + ":11:1: output knee_loading_deg: expected 0 to 45"),
            std::string::npos)
      << message;
  write("style.fll", "Engine: style\nInputVariable: speed\n  range: 0 one\n");
  set = ControllerSet::load(dir_);
  ASSERT_FALSE(set.ok());
  EXPECT_NE(to_string(set.errors()).find((dir_ / "style.fll").string() + ":3:"), std::string::npos)
      << to_string(set.errors());
}

TEST_F(StyleFolder, StyleJsonKeysStayTheSetsOwn) {
  write("style.fll", style_fll("knee_loading_deg", "8 12 19 24 23"));
  write("style.json", "{\"tempo_steps_per_min\": 110, \"step_length_leg_lengths\": 0.7}");
  auto set = ControllerSet::load(dir_);
  ASSERT_TRUE(set.ok()) << to_string(set.errors());
  EXPECT_NEAR(set->style_at(0.29).knee_loading_deg, 12.0, 1e-12);
  EXPECT_TRUE(set->follows_speed("knee_loading_deg"));
  write("style.json", "{\"knee_loading_deg\": 17}");
  set = ControllerSet::load(dir_);
  ASSERT_TRUE(set.ok()) << to_string(set.errors());
  EXPECT_EQ(set->style_at(0.29).knee_loading_deg, 17.0);
  EXPECT_FALSE(set->follows_speed("knee_loading_deg"));
}

struct Flat {
  world::Terrain terrain = world::Terrain::build(world::parse_terrain_spec("flat").value()).value();
};

TEST(WalkAtASpeed, TheStepIsTheStylesAndTheCadenceFollows) {
  const Flat flat;
  const auto loaded = ControllerSet::load_builtin("default");
  const auto& set = loaded.value();
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  const double leg = settings.body.leg_length_m();
  for (double v : {0.6, 1.0, 1.3, 1.8}) {
    settings.speed_m_per_s = v;
    const auto gait = Gait::build(settings, flat.terrain, set);
    ASSERT_TRUE(gait.ok()) << to_string(gait.errors());
    const double speed = dimensionless_speed(v, leg);
    EXPECT_NEAR(gait->dimensionless_speed(), speed, 1e-12);
    EXPECT_NEAR(gait->step_length_m(), set.style_at(speed).step_length_leg_lengths * leg, 1e-12);
    EXPECT_NEAR(gait->step_length_m() / gait->step_period_s(), v, 1e-12);
  }
  // With a step length or a tempo given, the other follows.
  settings.speed_m_per_s = 1.2;
  settings.step_length_m = 0.6;
  auto gait = Gait::build(settings, flat.terrain, set);
  ASSERT_TRUE(gait.ok());
  EXPECT_NEAR(60.0 / gait->step_period_s(), 120.0, 1e-9);
  settings.step_length_m = 0.0;
  settings.tempo_steps_per_min = 100.0;
  gait = Gait::build(settings, flat.terrain, set);
  ASSERT_TRUE(gait.ok());
  EXPECT_NEAR(gait->step_length_m(), 0.72, 1e-12);
}

TEST(WalkAtASpeed, AllThreeOrANonsenseSpeedAreRefused) {
  const Flat flat;
  const auto loaded = ControllerSet::load_builtin("default");
  const auto& set = loaded.value();
  WalkSettings settings;
  settings.speed_m_per_s = 1.2;
  settings.step_length_m = 0.6;
  settings.tempo_steps_per_min = 110.0;
  auto gait = Gait::build(settings, flat.terrain, set);
  ASSERT_FALSE(gait.ok());
  EXPECT_NE(to_string(gait.errors()).find("give at most two"), std::string::npos);
  settings = {};
  settings.speed_m_per_s = -1.0;
  gait = Gait::build(settings, flat.terrain, set);
  ASSERT_FALSE(gait.ok());
  EXPECT_NE(to_string(gait.errors()).find("speed: expected a positive number"), std::string::npos);
  settings.speed_m_per_s = std::nan("");
  EXPECT_FALSE(Gait::build(settings, flat.terrain, set).ok());
}

// A set without a style controller walks at a speed with style.json's step length.
TEST_F(StyleFolder, WithoutAStyleControllerTheStepIsStyleJsons) {
  fs::remove(dir_ / "style.fll");
  auto set = ControllerSet::load(dir_);
  ASSERT_TRUE(set.ok());
  EXPECT_EQ(set->style_controller(), nullptr);
  const Flat flat;
  WalkSettings settings;
  settings.speed_m_per_s = 1.0;
  const auto gait = Gait::build(settings, flat.terrain, *set);
  ASSERT_TRUE(gait.ok());
  EXPECT_NEAR(gait->step_length_m(), 0.7 * settings.body.leg_length_m(), 1e-12);
}

}  // namespace
}  // namespace fuzzygait::gait
