// The frontal controller (frontal.fll): the shipped sets carry one, its shapes run on from one stride into the
// next, and a malformed file is refused naming the file, the line and what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "fuzzygait/gait/frontal.hpp"
#include "support/run_cli.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

TEST(Frontal, EveryShippedSetHasOneWithPeoplesFiguresAtFreeSpeed) {
  for (const char* name : {"default", "light", "heavy"}) {
    const FrontalController* frontal = builtin_set(name).frontal();
    ASSERT_NE(frontal, nullptr) << name;
    const FrontalStyle s = frontal->style_at(0.429);
    EXPECT_NEAR(s.obliquity_peak_deg, 3.45, 1e-9) << name;
    EXPECT_NEAR(s.rotation_peak_deg, 4.4, 1e-9) << name;
    EXPECT_NEAR(s.step_width_leg_lengths, 0.13, 1e-9) << name;
    EXPECT_NEAR(s.foot_progression_deg, -7.0, 1e-9) << name;
  }
}

// The 3D body reads the shapes from their samples: they follow the rules within 2e-5 between the samples,
// equal them at the samples, and within the last sample before the stride's end, where the rules' curve
// steps back to its start by a little (ShapesRunOnFromOneStrideIntoTheNext), they ease across the step.
TEST(Frontal, SampledCurveFollowsTheRules) {
  constexpr double kSample = 1.0 / FrontalController::kShapeSamples;
  for (const char* name : {"default", "light", "heavy"}) {
    const FrontalController* frontal = builtin_set(name).frontal();
    ASSERT_NE(frontal, nullptr);
    auto ws = frontal->make_workspace();
    const FrontalShape end = frontal->shape_at(1.0 - 1e-12, ws), start = frontal->shape_at(0.0, ws);
    const double step = std::max({std::abs(end.obliquity - start.obliquity), std::abs(end.rotation - start.rotation),
                                  std::abs(end.shift - start.shift)});
    double inside = 0.0, at_end = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double phase = -0.5 + 2.0 * i / 20000.0;
      const FrontalShape rules = frontal->shape_at(phase, ws), curve = frontal->curve_at(phase);
      const double wrapped = phase - std::floor(phase);
      double& worst = wrapped > 1.0 - kSample ? at_end : inside;
      for (auto [a, b] : {std::pair{rules.obliquity, curve.obliquity}, {rules.rotation, curve.rotation},
                          {rules.shift, curve.shift}})
        worst = std::max(worst, std::abs(a - b));
    }
    EXPECT_LT(inside, 2e-5) << name;
    EXPECT_LE(at_end, step + 1e-5) << name;
    const FrontalShape at_sample = frontal->curve_at(7.0 * kSample);
    EXPECT_EQ(at_sample.obliquity, frontal->shape_at(7.0 * kSample, ws).obliquity);
    std::printf("frontal %s: sampled curve within %.2g of the rules, %.2g in the last sample (the rules step %.2g)\n",
                name, inside, at_end, step);
  }
}

TEST(Frontal, ShapesRunOnFromOneStrideIntoTheNext) {
  const FrontalController* frontal = builtin_set("default").frontal();
  ASSERT_NE(frontal, nullptr);
  auto ws = frontal->make_workspace();
  const FrontalShape end = frontal->shape_at(1.0 - 1e-9, ws), start = frontal->shape_at(0.0, ws);
  // The terms beside the ends mirror the nearest phases only: a thousandth of the peak is left (under 0.01 deg).
  EXPECT_NEAR(end.obliquity, start.obliquity, 1e-3);
  EXPECT_NEAR(end.rotation, start.rotation, 1e-3);
  EXPECT_NEAR(end.shift, start.shift, 1e-3);
  // The side that takes the weight comes up through loading and is furthest under the pelvis in mid stance;
  // half a stride on, the other side does.
  EXPECT_GT(frontal->shape_at(0.12, ws).obliquity, 0.8);
  EXPECT_LT(frontal->shape_at(0.65, ws).obliquity, -0.8);
  EXPECT_GT(frontal->shape_at(0.25, ws).shift, 0.8);
  EXPECT_LT(frontal->shape_at(0.78, ws).shift, -0.8);
  EXPECT_GT(frontal->shape_at(0.0, ws).rotation, 0.8);
  EXPECT_LT(frontal->shape_at(0.52, ws).rotation, -0.8);
}

std::string first_message(const Result<ControllerSet>& set) {
  return set.ok() || set.errors().empty() ? "" : to_string(set.errors());
}

TEST(Frontal, AMissingOutputIsNamed) {
  const auto set = default_set_edited("frontal_missing", "frontal.fll", [](std::string text) {
    const auto at = text.find("OutputVariable: pelvis_shift");
    const auto next = text.find("OutputVariable:", at + 10);
    text.erase(at, next - at);
    // and its rules
    std::string kept;
    for (std::size_t i = 0, j; i < text.size(); i = j + 1) {
      j = text.find('\n', i);
      if (j == std::string::npos) j = text.size();
      const std::string line = text.substr(i, j - i);
      if (line.find("then pelvis_shift") == std::string::npos) kept += line + "\n";
    }
    return kept;
  });
  ASSERT_FALSE(set.ok());
  const std::string m = first_message(set);
  EXPECT_NE(m.find("frontal.fll"), std::string::npos) << m;
  EXPECT_NE(m.find("expected an output variable named pelvis_shift"), std::string::npos) << m;
}

TEST(Frontal, AnUnknownInputIsRefused) {
  const auto set = default_set_edited("frontal_input", "frontal.fll", [](std::string text) {
    const auto at = text.find("InputVariable: speed");
    text.replace(at, 20, "InputVariable: pace ");
    std::string::size_type p;
    while ((p = text.find("if speed is")) != std::string::npos) text.replace(p, 11, "if pace is");
    return text;
  });
  ASSERT_FALSE(set.ok());
  const std::string m = first_message(set);
  EXPECT_NE(m.find("frontal.fll"), std::string::npos) << m;
  EXPECT_NE(m.find("expected two input variables, phase"), std::string::npos) << m;
}

TEST(Frontal, AFigureOutsideItsRangeNamesTheLine) {
  const auto set = default_set_edited("frontal_range", "frontal.fll", [](std::string text) {
    const auto block = text.find("OutputVariable: step_width_leg_lengths");
    const auto at = text.find("term: free Constant 0.13", block);
    text.replace(at, 24, "term: free Constant 0.90");
    return text;
  });
  ASSERT_FALSE(set.ok());
  const std::string m = first_message(set);
  EXPECT_NE(m.find("frontal.fll:"), std::string::npos) << m;
  EXPECT_NE(m.find("output step_width_leg_lengths: expected 0.02 to 0.3 at every speed"), std::string::npos) << m;
}

TEST(Frontal, AMalformedFileFailsTheWalkNamingFileAndLine) {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / ("fuzzygait_frontal_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir / "set");
  for (const auto& entry : fs::directory_iterator(fuzzygait::testing::source_dir() / "data/controllers/default"))
    fs::copy_file(entry.path(), dir / "set" / entry.path().filename(), fs::copy_options::overwrite_existing);
  std::ofstream(dir / "set/frontal.fll") << "Engine: frontal\nInputVariable: phase\n  range: 0 oops\n";
  const auto r = fuzzygait::testing::run_cli("walk --controllers " + (dir / "set").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("frontal.fll:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "motion.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
