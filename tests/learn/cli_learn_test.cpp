// `fuzzygait learn` and `fuzzygait learn-example` through the real binary, messages included.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fuzzygait/fuzzy/fld.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

class LearnCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fuzzygait_cli_learn_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  fs::path dir_;
};

// Jang's APE of a dataset's last column evaluated by the fuzzylite 6 binary on a controller.
double fuzzylite_ape(const std::string& fll, const std::string& fld, const std::string& out) {
  const auto run = run_command("fuzzylite -i " + fll + " -of fld -d " + fld + " -o " + out + " -decimals 9");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto expected = fuzzy::read_fld(read_text(fld), fld).value();
  const auto actual = fuzzy::read_fld(read_text(out), out).value();
  EXPECT_EQ(expected.rows.size(), actual.rows.size());
  double sum = 0;
  for (std::size_t r = 0; r < expected.rows.size(); ++r)
    sum += std::abs(expected.rows[r].back() - actual.rows[r].back()) / std::abs(expected.rows[r].back());
  return 100.0 * sum / static_cast<double>(expected.rows.size());
}

// The shipped benchmark files are what the command writes: they cannot drift from the code.
TEST_F(LearnCommand, ExampleFilesAreTheShippedOnes) {
  for (const std::string name : {"sinc", "three-input", "mackey-glass"}) {
    const auto run = run_cli("learn-example " + name + " --out " + dir_.string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const std::string suffix : {".fll", "_training.fld", "_checking.fld"}) {
      const auto shipped = source_dir() / "data/learn" / (name + suffix);
      if (name == "sinc" && suffix == "_checking.fld") {
        EXPECT_FALSE(fs::exists(dir_ / (name + suffix)));
        continue;
      }
      EXPECT_EQ(read_text(dir_ / (name + suffix)), read_text(shipped)) << shipped;
    }
  }
}

// Jang's example 2 trained by the command and evaluated by fuzzylite: APE at most 0.05 % on training and
// 1.1 % on checking (200 epochs at k = 0.5 here; Jang: 0.043 % and 1.066 %).
TEST_F(LearnCommand, TrainsJangsThreeInputExample) {
  const auto data = source_dir() / "data/learn";
  const auto run = run_cli("learn --fll " + (data / "three-input.fll").string() + " --train " +
                           (data / "three-input_training.fld").string() + " --check " +
                           (data / "three-input_checking.fld").string() + " --epochs 200 --step-size 0.5 --out " +
                           path("trained.fll") + " --progress-every 50");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("epoch 1/200  training RMSE 0.605402  checking RMSE 0.83187  step size 0.5\n"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("epoch 50/200"), std::string::npos);
  EXPECT_EQ(run.err.find("epoch 51/200"), std::string::npos);
  EXPECT_NE(run.err.find("epoch 200/200"), std::string::npos);
  EXPECT_NE(run.out.find("kept epoch "), std::string::npos);
  EXPECT_NE(run.out.find("wrote " + path("trained.fll")), std::string::npos);
  EXPECT_LE(fuzzylite_ape(path("trained.fll"), (data / "three-input_training.fld").string(), path("a.fld")), 0.05);
  EXPECT_LE(fuzzylite_ape(path("trained.fll"), (data / "three-input_checking.fld").string(), path("b.fld")), 1.1);
  const std::string trained = read_text(path("trained.fll"));
  EXPECT_NE(trained.find("if x is mf1 and y is mf1 and z is mf1 then output is r1"), std::string::npos);
}

// Jang's own setting (k = 0.1, 200 epochs) reaches Jang's figures when the terms may move past the range as
// MATLAB's anfis lets them (a shoulder term's centre goes below 1).
TEST_F(LearnCommand, JangsOwnStepSizeReachesJangsFiguresWithFreeTerms) {
  const auto data = source_dir() / "data/learn";
  const std::string base = "learn --fll " + (data / "three-input.fll").string() + " --train " +
                           (data / "three-input_training.fld").string() + " --check " +
                           (data / "three-input_checking.fld").string() + " --epochs 200 --step-size 0.1 ";
  const auto free = run_cli(base + "--free-terms --out " + path("free.fll"));
  ASSERT_EQ(free.exit_code, 0) << free.err;
  EXPECT_LE(fuzzylite_ape(path("free.fll"), (data / "three-input_training.fld").string(), path("a.fld")), 0.05);
  EXPECT_LE(fuzzylite_ape(path("free.fll"), (data / "three-input_checking.fld").string(), path("b.fld")), 1.1);
  // The lowest centre of the terms named mf1 (the shoulders at the range's low end, 1).
  const std::string trained = read_text(path("free.fll"));
  double lowest = 1.0;
  for (auto at = trained.find("mf1 Bell "); at != std::string::npos; at = trained.find("mf1 Bell ", at + 1))
    lowest = std::min(lowest, std::stod(trained.substr(at + 9)));
  EXPECT_LT(lowest, 1.0);
}

TEST_F(LearnCommand, MissingFilesAreUsageErrors) {
  const auto data = source_dir() / "data/learn";
  const auto run = run_cli("learn --fll " + (data / "three-input.fll").string() + " --train " + path("none.fld") +
                           " --out " + path("o.fll"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(path("none.fld") + ": no such file"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(path("o.fll")));
}

TEST_F(LearnCommand, NonsenseOptionsAreUsageErrors) {
  const auto data = source_dir() / "data/learn";
  const std::string base = "learn --fll " + (data / "three-input.fll").string() + " --train " +
                           (data / "three-input_training.fld").string() + " --out " + path("o.fll");
  auto run = run_cli(base + " --epochs 0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--epochs must be at least 1"), std::string::npos) << run.err;
  run = run_cli(base + " --step-size -1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--step-size must be positive"), std::string::npos) << run.err;
  run = run_cli("learn-example nothing --out " + dir_.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown example `nothing`"), std::string::npos) << run.err;
}

TEST_F(LearnCommand, MalformedDatasetNamesFileAndLine) {
  const auto data = source_dir() / "data/learn";
  write("bad.fld", "x y z output\n1 2 3 4\n1 2 3\n1 2 x 4\n");
  const auto run = run_cli("learn --fll " + (data / "three-input.fll").string() + " --train " + path("bad.fld") +
                           " --out " + path("o.fll"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(path("bad.fld") + ":3:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(path("bad.fld") + ":4:5: expected a number, found `x`"), std::string::npos) << run.err;
  write("narrow.fld", "x y output\n1 2 3\n");
  const auto narrow = run_cli("learn --fll " + (data / "three-input.fll").string() + " --train " + path("narrow.fld") +
                              " --out " + path("o.fll"));
  EXPECT_EQ(narrow.exit_code, 1);
  EXPECT_NE(narrow.err.find(path("narrow.fld") + ":1:1: expected 4 columns (the controller's 3 inputs, then its "
                                                  "output), the header names 3"),
            std::string::npos)
      << narrow.err;
  EXPECT_FALSE(fs::exists(path("o.fll")));
}

TEST_F(LearnCommand, UnsupportedControllerSaysWhichAndWhy) {
  const auto data = source_dir() / "data/learn";
  const std::string mamdani = "/usr/share/doc/fuzzylite/examples/mamdani/SimpleDimmer.fll";
  const auto run = run_cli("learn --fll " + mamdani + " --train " + (data / "three-input_training.fld").string() +
                           " --out " + path("o.fll"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(mamdani + ":9: output variable `Power` aggregates with Maximum"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace fuzzygait::testing
