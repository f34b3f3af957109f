// The shipped controller sets load (from the folders and compiled in), give positive speeds everywhere,
// ease in and out, and bad sets are refused with the file and line named.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "fuzzygait/gait/controller_set.hpp"
#include "support/paths.hpp"

namespace fuzzygait::gait {
namespace {

const std::filesystem::path kSets = fuzzygait::testing::source_dir() / "data/controllers";

class ShippedSet : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedSet, LoadsFromItsFolderAndCompiledIn) {
  auto from_folder = ControllerSet::load(kSets / GetParam());
  ASSERT_TRUE(from_folder.ok()) << to_string(from_folder.errors());
  auto builtin = ControllerSet::load_builtin(GetParam());
  ASSERT_TRUE(builtin.ok()) << to_string(builtin.errors());
  auto ws_a = from_folder->make_workspace();
  auto ws_b = builtin->make_workspace();
  for (std::size_t k = 0; k < kControllerCount; ++k) {
    const auto id = static_cast<ControllerId>(k);
    EXPECT_TRUE(from_folder->controller(id).exact()) << controller_info(id).file;
    const auto& info = controller_info(id);
    for (int i = 0; i <= 20; ++i) {
      const double m = info.metric_min + (info.metric_max - info.metric_min) * i / 20.0;
      const double v = from_folder->speed(id, m, ws_a);
      EXPECT_GT(v, 0.0) << info.file << " at " << m;
      EXPECT_EQ(v, builtin->speed(id, m, ws_b));
    }
    EXPECT_GT(from_folder->travel_time(id, info.metric_min, info.metric_max), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Sets, ShippedSet, ::testing::Values("default", "light", "heavy"));

TEST(ShippedSet, SwingHipEasesInAndOut) {
  auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  auto ws = set->make_workspace();
  const double start = set->speed(ControllerId::kHipSwing, -1.0, ws);
  const double middle = set->speed(ControllerId::kHipSwing, 0.0, ws);
  const double end = set->speed(ControllerId::kHipSwing, 1.0, ws);
  EXPECT_GT(middle, 2.0 * start);
  EXPECT_GT(start, end);
}

TEST(ShippedSet, PresetsDiffer) {
  auto light = ControllerSet::load_builtin("light"), heavy = ControllerSet::load_builtin("heavy");
  ASSERT_TRUE(light.ok() && heavy.ok());
  EXPECT_GT(light->style().tempo_steps_per_min, heavy->style().tempo_steps_per_min);
  EXPECT_LT(light->style().knee_lift, heavy->style().knee_lift);
  auto wl = light->make_workspace(), wh = heavy->make_workspace();
  EXPECT_GT(light->speed(ControllerId::kHipSwing, 0.0, wl), heavy->speed(ControllerId::kHipSwing, 0.0, wh));
}

std::filesystem::path copy_default_set(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("fuzzygait_set_" + tag + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::copy(kSets / "default", dir);
  return dir;
}

TEST(BadSet, MissingFileIsNamed) {
  const auto dir = copy_default_set("missing");
  std::filesystem::remove(dir / "knee_reach.fll");
  auto set = ControllerSet::load(dir);
  ASSERT_FALSE(set.ok());
  EXPECT_NE(to_string(set.errors()).find("knee_reach.fll"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(BadSet, MalformedFllNamesFileAndLine) {
  const auto dir = copy_default_set("malformed");
  std::ofstream(dir / "hip_swing.fll") << "Engine: hip_swing\nInputVariable: delta\n  range: -1 one\n";
  auto set = ControllerSet::load(dir);
  ASSERT_FALSE(set.ok());
  EXPECT_NE(to_string(set.errors()).find("hip_swing.fll:3"), std::string::npos) << to_string(set.errors());
  std::filesystem::remove_all(dir);
}

TEST(BadSet, AGapWhereNoRuleFiresIsRefused) {
  const auto dir = copy_default_set("gap");
  std::ifstream in(dir / "ball_swing.fll");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const auto at = text.find("term: center Triangle 0.100 0.500 0.900");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 39, "term: center Triangle 0.460 0.500 0.540");
  const auto start = text.find("term: start Ramp 0.550 1.000");
  text.replace(start, 28, "term: start Ramp 0.900 1.000");
  const auto end = text.find("term: end Ramp 0.450 0.000");
  text.replace(end, 26, "term: end Ramp 0.100 0.000");
  std::ofstream(dir / "ball_swing.fll") << text;
  auto set = ControllerSet::load(dir);
  ASSERT_FALSE(set.ok());
  EXPECT_NE(to_string(set.errors()).find("no rule fires"), std::string::npos) << to_string(set.errors());
  std::filesystem::remove_all(dir);
}

TEST(BadSet, StyleErrorsNameLineAndKey) {
  auto style = read_style_json("{\n  \"knee_lift\": 1.2,\n  \"tempo_steps_per_min\": -3,\n  \"wobble\": 1\n}", "style.json");
  ASSERT_FALSE(style.ok());
  const auto text = to_string(style.errors());
  EXPECT_NE(text.find("style.json:3"), std::string::npos) << text;
  EXPECT_NE(text.find("tempo_steps_per_min"), std::string::npos);
  EXPECT_NE(text.find("style.json:4"), std::string::npos);
  EXPECT_NE(text.find("wobble"), std::string::npos);
  auto good = read_style_json("{\"knee_lift\": 1.2}", "style.json");
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good->knee_lift, 1.2);
  EXPECT_FALSE(read_style_json("{\"knee_lift\": ", "style.json").ok());
}

// What train writes reads back bit for bit, every member (a calibrated walk is the walk the set makes).
TEST(StyleJson, WritesEveryMemberAndReadsBackExactly) {
  Style style;
  style.tempo_steps_per_min = 97.29739459469188;
  style.contact_split = 0.1 + 0.3;  // not a short decimal
  style.heel_strike_ankle_deg = -5.0 / 3.0;
  style.toe_off_knee_deg = 39.017300000000006;
  style.swing_sole_toes_up_deg = 12.0;
  const std::string text = write_style_json(style);
  auto back = read_style_json(text, "style.json", Style{.tempo_steps_per_min = 1.0});
  ASSERT_TRUE(back.ok()) << to_string(back.errors()) << text;
  EXPECT_EQ(std::memcmp(&*back, &style, sizeof(Style)), 0) << text;
  EXPECT_NE(text.find("\"stair_ascent_trunk_deg\": 6"), std::string::npos) << text;
}

}  // namespace
}  // namespace fuzzygait::gait
