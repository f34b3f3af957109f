// MATLAB's FIS format (fuzzy/fis.hpp) against fuzzylite 6, its oracle: every FIS file fuzzylite ships reads as
// fuzzylite imports it (the same outputs on the file's dataset), the MATLAB-written originals too; an engine
// written as FIS reads back in fuzzylite and here as the engine it was; malformed files are refused with their
// line and what was expected; `fuzzy convert` and the FIS-reading commands through the real binary.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fuzzy_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"
#include "fuzzygait/fuzzy/fis.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

// fuzzylite's outputs for a FIS file (as it imports it) on the input columns of `inputs`.
fuzzy::Dataset fuzzylite_fis_outputs(const fs::path& fis, const fuzzy::Dataset& inputs, const std::string& tag) {
  const auto dir = scratch_dir();
  const auto in_path = dir / (tag + ".in.fld"), out_path = dir / (tag + ".out.fld");
  EXPECT_EQ(io::write_file_atomically(in_path, fuzzy::write_fld(inputs, 12)), "");
  const auto result = run_command("fuzzylite -i " + fis.string() + " -if fis -of fld -d " + in_path.string() +
                                  " -o " + out_path.string() + " -decimals 12");
  EXPECT_EQ(result.exit_code, 0) << result.err << result.out;
  return read_dataset_or_fail(out_path);
}


bool is_original(const fs::path& p) { return p.string().find("/original/") != std::string::npos; }

// These three chain rules on an output variable, which FIS cannot say (fuzzylite reads them with rules that never fire).
bool chains_outputs(const fs::path& p) {
  const std::string stem = p.stem().string();
  return stem == "Laundry" || stem == "SimpleDimmerChained" || stem == "SimpleDimmerInverse";
}

class ShippedFis : public ::testing::TestWithParam<fs::path> {};

TEST_P(ShippedFis, ReadsAsFuzzyliteImportsIt) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const fs::path fis = GetParam();
  if (chains_outputs(fis) && !is_original(fis)) {
    const auto refused = fuzzy::read_controller_file(fis);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(to_string(refused.errors()).find("FIS conditions rules on inputs only"), std::string::npos)
        << to_string(refused.errors());
    EXPECT_EQ(refused.errors().front().file, fis.string());
    EXPECT_GT(refused.errors().front().line, 0u);
    return;
  }
  if (is_original(fis) && fis.stem() == "AllTerms") {
    // MATLAB's own AllTerms.fis names output term 20 of 16: refused where it says so.
    const auto refused = fuzzy::read_controller_file(fis);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(to_string(refused.errors()).find("has terms 1 to 16"), std::string::npos);
    return;
  }
  const auto engine = read_engine_or_fail(fis);
  fs::path dataset = fis;
  dataset.replace_extension(".fld");
  const auto inputs = fs::exists(dataset) ? read_dataset_or_fail(dataset) : fuzzy::grid_dataset(engine, 9);
  const auto expected = fuzzylite_fis_outputs(fis, inputs, example_name(fis));
  expect_same_dataset(expected, ours(engine, expected), 1e-6, fis.string());
}

std::vector<fs::path> shipped_fis() { return example_files(".fis"); }

INSTANTIATE_TEST_SUITE_P(Examples, ShippedFis, ::testing::ValuesIn(shipped_fis()),
                         [](const ::testing::TestParamInfo<fs::path>& p) { return example_name(p.param); });

TEST(ShippedFisCount, EighteenWithDatasetsAndTheOriginals) {
  int with_data = 0;
  for (const auto& f : shipped_fis()) with_data += fs::exists(fs::path(f).replace_extension(".fld")) && !is_original(f);
  EXPECT_EQ(with_data, 18);
}

class ShippedFllAsFis : public ::testing::TestWithParam<fs::path> {};

// An engine FIS can say, written as FIS: fuzzylite reading that file gives what it gives on the FLL, and it
// reads back here as an engine with the same outputs. What FIS cannot say is refused, naming it.
TEST_P(ShippedFllAsFis, ReadsBackInFuzzyliteAndHere) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const fs::path fll = GetParam();
  const auto engine = read_engine_or_fail(fll);
  const auto fis = fuzzy::write_fis(engine);
  if (!fis) {
    EXPECT_NE(to_string(fis.errors()).find("FIS cannot say this: "), std::string::npos);
    return;
  }
  const auto path = scratch_dir() / (example_name(fll) + ".written.fis");
  ASSERT_EQ(io::write_file_atomically(path, *fis), "");
  const auto inputs = fuzzy::grid_dataset(engine, 7);
  const auto from_fll = fuzzylite_outputs(fuzzy::write_fll(engine), inputs, example_name(fll) + "_fll");
  expect_same_dataset(from_fll, fuzzylite_fis_outputs(path, inputs, example_name(fll) + "_fis"), 1e-9, fll.string());
  const auto back = read_engine_or_fail(path);
  expect_same_dataset(ours(engine, inputs), ours(back, inputs), 0.0, fll.string() + " read back");
  EXPECT_EQ(*fuzzy::write_fis(back), *fis) << "written FIS is not a fixed point";
}

std::vector<fs::path> shipped_fll() {
  std::vector<fs::path> files;
  for (const auto& f : example_files(".fll"))
    if (!is_original(f)) files.push_back(f);
  for (const auto& f : walk_controller_files()) files.push_back(f);
  return files;
}

INSTANTIATE_TEST_SUITE_P(Examples, ShippedFllAsFis, ::testing::ValuesIn(shipped_fll()),
                         [](const ::testing::TestParamInfo<fs::path>& p) {
                           return p.param.string().find("/data/controllers/") != std::string::npos
                                      ? "walk_" + p.param.parent_path().filename().string() + "_" + p.param.stem().string()
                                      : example_name(p.param);
                         });

TEST(ShippedFllAsFisCount, NineExamplesFisCanSay) {
  int written = 0;
  for (const auto& f : shipped_fll()) written += fuzzy::write_fis(read_engine_or_fail(f)).ok();
  EXPECT_EQ(written, 9);  // the others: two rule blocks, sampling resolutions other than 100, inputs that clamp
}

// Malformed FIS: each refused with the line (and column where there is one) and what was expected.
struct BadFis {
  const char* name;
  const char* from;  // replaced in the valid text...
  const char* to;    // ...by this
  std::size_t line;
  const char* says;
};

constexpr const char* kValidFis = R"([System]
Name='t'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 1]
NumMFs=2
MF1='a':'trimf',[0 0.5 1]
MF2='b':'gaussmf',[0.2 1]

[Output1]
Name='y'
Range=[0 1]
NumMFs=1
MF1='c':'trimf',[0 0.5 1]

[Rules]
1 , 1 (1) : 1
)";

const BadFis kBad[] = {
    {"unknown_method", "AndMethod='min'", "AndMethod='minimum'", 7, "unknown method 'minimum'"},
    {"unquoted_name", "Name='t'", "Name=t", 2, "expected a quoted text"},
    {"unknown_shape", "'gaussmf'", "'blobmf'", 18, "unknown membership function 'blobmf'"},
    {"wrong_parameter_count", "[0.2 1]", "[0.2]", 18, "'gaussmf' takes 2 parameters, found 1"},
    {"not_a_number", "[0 0.5 1]\nMF2", "[0 half 1]\nMF2", 17, "expected numbers, found half"},
    {"missing_mf", "NumMFs=2", "NumMFs=3", 13, "has NumMFs=3 but no MF3"},
    {"term_index_too_big", "1 , 1 (1) : 1", "3 , 1 (1) : 1", 27, "x has terms 1 to 2"},
    {"bad_hedge", "1 , 1 (1) : 1", "1.7 , 1 (1) : 1", 27, "a hedge is the index's fraction"},
    {"index_count", "1 , 1 (1) : 1", "1 1 , 1 (1) : 1", 27, "expected 1 input and 1 output indices"},
    {"bad_connection", "1 , 1 (1) : 1", "1 , 1 (1) : 3", 27, "expected 1 (and) or 2 (or)"},
    {"no_weight", "1 , 1 (1) : 1", "1 , 1 : 1", 27, "expected 'inputs , outputs (weight) : connection'"},
    {"duplicate_key", "Range=[0 1]\nNumMFs=2", "Range=[0 1]\nRange=[0 2]\nNumMFs=2", 16, "given twice"},
    {"unknown_key", "Type='mamdani'", "Flavour='mamdani'", 3, "unknown key Flavour"},
    {"missing_input_section", "[Input1]", "[Inputs]", 13, "unknown section [Inputs]"},
    {"range_of_three", "Range=[0 1]\nNumMFs=2", "Range=[0 1 2]\nNumMFs=2", 15, "expected [minimum maximum]"},
    {"bad_header", "[Rules]", "[Rules", 26, "expected a section header"},
};

class MalformedFis : public ::testing::TestWithParam<BadFis> {};

TEST_P(MalformedFis, IsRefusedWithItsLine) {
  std::string text = kValidFis;
  const auto at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos) << GetParam().from;
  text.replace(at, std::string(GetParam().from).size(), GetParam().to);
  const auto engine = fuzzy::read_fis(text, "bad.fis");
  ASSERT_FALSE(engine.ok()) << text;
  const std::string all = to_string(engine.errors());
  EXPECT_NE(all.find(GetParam().says), std::string::npos) << all;
  bool at_line = false;
  for (const auto& d : engine.errors()) at_line = at_line || (d.file == "bad.fis" && d.line == GetParam().line);
  EXPECT_TRUE(at_line) << all;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFis, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadFis>& p) { return std::string(p.param.name); });

TEST(Fis, TheValidTextReadsAndEmptyTextIsNotAFis) {
  EXPECT_TRUE(fuzzy::read_fis(kValidFis, "t.fis").ok());
  const auto empty = fuzzy::read_fis("", "empty.fis");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(to_string(empty.errors()).find("no [System] section"), std::string::npos);
}

TEST(Fis, NamesAreMadeReadableAsFuzzyliteDoes) {
  std::string text = kValidFis;
  text.replace(text.find("Name='x'"), 8, "Name='Food-Quality'");
  const auto engine = fuzzy::read_fis(text, "t.fis");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  EXPECT_EQ(engine->inputs[0].name, "FoodQuality");
}

// Through the real binary: convert both ways, eval and check read FIS, and a refusal names the file.
TEST(FisCommand, ConvertEvalAndCheck) {
  const auto dir = scratch_dir();
  const auto fll = fuzzylite_examples() / "takagi-sugeno/octave/linear_tip_calculator.fll";
  const auto fis = dir / "linear_tip_calculator.fis";
  auto run = run_cli("fuzzy convert " + fll.string() + " --to fis -o " + fis.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto from_fll = run_cli("fuzzy eval " + fll.string() + " --grid 11 --exact");
  const auto from_fis = run_cli("fuzzy eval " + fis.string() + " --grid 11 --exact");
  ASSERT_EQ(from_fis.exit_code, 0) << from_fis.err;
  EXPECT_EQ(from_fis.out, from_fll.out);
  run = run_cli("fuzzy check " + fis.string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("weighted average (exact)"), std::string::npos) << run.out;
  run = run_cli("fuzzy convert " + fis.string() + " --to fll");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("rule: if FoodQuality is Bad and Service is Bad then Tip is TenPercent"), std::string::npos) << run.out;
  // The walk's controllers clamp their inputs to the range, which FIS cannot say.
  run = run_cli("fuzzy convert " + (source_dir() / "data/controllers/default/knee_lift.fll").string() + " --to fis");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("input alpha locks its range"), std::string::npos) << run.err;
  // Two rule blocks: FIS cannot say it.
  const auto hybrid = fuzzylite_examples() / "hybrid/tipper.fll";
  run = run_cli("fuzzy convert " + hybrid.string() + " --to fis -o " + (dir / "refused.fis").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind(hybrid.string() + ": FIS cannot say this: several rule blocks", 0), 0u) << run.err;
  EXPECT_FALSE(fs::exists(dir / "refused.fis"));
  // A malformed FIS: file and line.
  ASSERT_EQ(io::write_file_atomically(dir / "bad.fis", "[System]\nName='t'\nNumInputs=x\n"), "");
  run = run_cli("fuzzy check " + (dir / "bad.fis").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind((dir / "bad.fis").string() + ":3:", 0), 0u) << run.err;
  run = run_cli("fuzzy convert " + fll.string() + " --to fld");
  EXPECT_EQ(run.exit_code, 2) << run.err;
}

}  // namespace
}  // namespace fuzzygait::testing
