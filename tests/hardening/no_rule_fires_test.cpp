// A controller that fires no rule somewhere in its metric: with `default: nan`
// the set is refused when loaded, naming the file, so NaN can never reach a joint; with a finite default
// the default is the defined fallback and the walk stays finite.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "hardening/bad_file.hpp"

namespace fuzzygait::testing {
namespace {

// hip_swing without its `center` rule: at delta = 0 neither `start` nor `end` (two ramps meeting at 0) fires.
std::string hip_swing_with_a_gap(const std::string& default_value) {
  std::string text = read_text(source_dir() / "data/controllers/default/hip_swing.fll");
  text = replaced(text, "rule: if delta is center then velocity is fast", "");
  return replaced(text, "default: nan", "default: " + default_value);
}

TEST(NoRuleFires, TheControllerGivesItsDefault) {
  const auto engine = fuzzy::read_fll(hip_swing_with_a_gap("0.8"), "hip_swing.fll");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  for (const bool exact : {false, true}) {
    const auto controller = fuzzy::Controller::build(engine.value(), {exact});
    ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
    auto workspace = controller->make_workspace();
    double inputs[] = {0.0};
    double outputs[] = {fuzzy::kNaN};
    controller->evaluate(inputs, outputs, workspace);
    EXPECT_EQ(outputs[0], 0.8) << (exact ? "exact" : "sampled");
  }
}

TEST(NoRuleFires, NanDefaultIsRefusedBeforeTheWalk) {
  const ScratchDir dir("no_rule");
  const auto set = dir / "set";
  std::filesystem::copy(source_dir() / "data/controllers/default", set);
  write_text(set / "hip_swing.fll", hip_swing_with_a_gap("nan"));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("walk --controllers " + quoted(set) + " --steps 4 --out " + quoted(out));
  EXPECT_FALSE(looks_like_a_crash(result)) << result.err;
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("hip_swing.fll"), std::string::npos) << result.err;
  EXPECT_EQ(file_count(out), 0);
}

TEST(NoRuleFires, FiniteDefaultWalksWithFiniteOutput) {
  const ScratchDir dir("no_rule_default");
  const auto set = dir / "set";
  std::filesystem::copy(source_dir() / "data/controllers/default", set);
  write_text(set / "hip_swing.fll", hip_swing_with_a_gap("1.0"));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("walk --controllers " + quoted(set) + " --steps 6 --out " + quoted(out));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string motion = read_text(out / "motion.csv");
  EXPECT_GT(motion.size(), 1000u);
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(motion.find(bad), std::string::npos) << bad << " in motion.csv";
}

}  // namespace
}  // namespace fuzzygait::testing
