// `fuzzygait fuzzy ...` through the real binary: outputs, messages and exit statuses.
#include "fuzzy_support.hpp"

namespace fuzzygait::testing {
namespace {

std::string example(std::string_view relative) { return (fuzzylite_examples() / relative).string(); }

TEST(FuzzyCli, EvalReproducesAShippedDataset) {
  const auto result = run_cli("fuzzy eval " + example("mamdani/SimpleDimmer.fll") + " --data " +
                              example("mamdani/SimpleDimmer.fld"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto ours = fuzzy::read_fld(result.out, "stdout");
  ASSERT_TRUE(ours.ok()) << to_string(ours.errors());
  expect_same_dataset(read_dataset_or_fail(example("mamdani/SimpleDimmer.fld")), *ours, 1e-6, "SimpleDimmer");
  EXPECT_EQ(result.out.substr(0, result.out.find('\n')), "Ambient Power");
  EXPECT_NE(result.out.find("\n0.000977517 "), std::string::npos) << "nine decimals";
}

TEST(FuzzyCli, EvalOnAGridAndExact) {
  const auto result = run_cli("fuzzy eval " + example("hybrid/tipper.fll") + " --grid 3 --exact");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.substr(0, result.out.find('\n')), "service food mTip tsTip");
  EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 10);
}

TEST(FuzzyCli, FormatPrintsCanonicalFll) {
  const auto result = run_cli("fuzzy format " + example("mamdani/SimpleDimmer.fll"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.rfind("Engine: SimpleDimmer\nInputVariable: Ambient\n  enabled: true\n  range: 0 1\n", 0), 0u)
      << result.out;
  EXPECT_NE(result.out.find("  rule: if Ambient is DARK then Power is HIGH\n"), std::string::npos);
  auto back = fuzzy::read_fll(result.out, "formatted");
  EXPECT_TRUE(back.ok()) << to_string(back.errors());
}

TEST(FuzzyCli, FormatWritesAFile) {
  const auto out = scratch_dir() / "formatted.fll";
  const auto result = run_cli("fuzzy format " + example("mamdani/SimpleDimmer.fll") + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(read_text(out).rfind("Engine: SimpleDimmer\n", 0), 0u);
}

TEST(FuzzyCli, CheckAcceptsAGoodFileAndListsEveryProblemOfABadOne) {
  const auto good = run_cli("fuzzy check " + example("hybrid/tipper.fll"));
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_NE(good.out.find("ok (2 inputs, 2 outputs, 2 rule blocks)"), std::string::npos) << good.out;

  const auto bad_path = scratch_dir() / "bad.fll";
  ASSERT_EQ(io::write_file_atomically(bad_path, "Engine: bad\nInputVariable: x\n  range: 0 nope\n"
                                                "  term: t Triangle 0 1\nRuleBlock: r\n  rule: if x is t\n"),
            "");
  const auto bad = run_cli("fuzzy check " + bad_path.string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(bad_path.string() + ":3:12: expected the range maximum (a number), found `nope`"),
            std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find(bad_path.string() + ":4:20: expected 3 (or 4 with a height) parameters"), std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find(bad_path.string() + ":6:"), std::string::npos) << bad.err;
}

TEST(FuzzyCli, UsageErrorsExitTwo) {
  const auto missing = run_cli("fuzzy eval /nonexistent.fll --grid 3");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.fll: no such file"), std::string::npos) << missing.err;
  const auto neither = run_cli("fuzzy eval " + example("hybrid/tipper.fll"));
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_NE(neither.err.find("give exactly one of --data FILE or --grid N"), std::string::npos) << neither.err;
  const auto nonsense = run_cli("fuzzy eval " + example("hybrid/tipper.fll") + " --grid -4");
  EXPECT_EQ(nonsense.exit_code, 2);
}

TEST(FuzzyCli, MalformedDatasetExitsOneWithItsLine) {
  const auto data = scratch_dir() / "bad.fld";
  ASSERT_EQ(io::write_file_atomically(data, "Ambient Power\n0.5 0.5\n0.25 x\n0.1\n"), "");
  const auto result = run_cli("fuzzy eval " + example("mamdani/SimpleDimmer.fll") + " --data " + data.string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(data.string() + ":3:6: expected a number, found `x`"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(data.string() + ":4:1: expected 2 values"), std::string::npos) << result.err;
  const auto wrong = scratch_dir() / "wrong.fld";
  ASSERT_EQ(io::write_file_atomically(wrong, "Light\n0.5\n"), "");
  const auto missing_column = run_cli("fuzzy eval " + example("mamdani/SimpleDimmer.fll") + " --data " + wrong.string());
  EXPECT_EQ(missing_column.exit_code, 1);
  EXPECT_NE(missing_column.err.find("expected a column for input variable `Ambient`"), std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::testing
