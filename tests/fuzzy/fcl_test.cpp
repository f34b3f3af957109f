// The Fuzzy Control Language (fuzzy/fcl.hpp) against fuzzylite 6, its oracle: every FLL example fuzzylite
// ships, exported to FCL by fuzzylite, reads here as fuzzylite imports it (its outputs on the FCL, and the
// example's own where FCL carries the whole engine); the FCL files it ships too; an engine written as FCL
// reads back in fuzzylite and here as the engine it was; the standard's spellings fuzzylite does not read;
// malformed files refused with their line, column and what was expected; `fuzzy convert` and the FCL-reading
// commands.
#include "fuzzygait/fuzzy/fcl.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fuzzy_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

// fuzzylite's outputs for an FCL file (as it imports it) on the input columns of `inputs`. fuzzylite exits 0
// on an import error, so its message on standard error fails the test.
fuzzy::Dataset fuzzylite_fcl_outputs(const fs::path& fcl, const fuzzy::Dataset& inputs,
                                     const std::string& tag) {
  const auto dir = scratch_dir();
  const auto in_path = dir / (tag + ".in.fld"), out_path = dir / (tag + ".out.fld");
  EXPECT_EQ(io::write_file_atomically(in_path, fuzzy::write_fld(inputs, 12)), "");
  const auto result = run_command("fuzzylite -i " + fcl.string() + " -if fcl -of fld -d " + in_path.string() +
                                  " -o " + out_path.string() + " -decimals 12");
  EXPECT_EQ(result.exit_code, 0) << result.err << result.out;
  EXPECT_EQ(result.err.find("error"), std::string::npos) << fcl << ": " << result.err;
  return read_dataset_or_fail(out_path);
}

// The FLL example as fuzzylite's FclExporter writes it, with 17 decimals.
fs::path fuzzylite_fcl_of(const fs::path& fll) {
  const auto path = scratch_dir() / (example_name(fll) + ".fuzzylite.fcl");
  const auto result =
      run_command("fuzzylite -i " + fll.string() + " -of fcl -decimals 17 -o " + path.string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("error"), std::string::npos) << result.err;
  return path;
}


// FCL's COGS and COGSS infer what the terms are (Automatic): the same reading as an explicit TakagiSugeno or
// Tsukamoto wherever write_fcl writes one, so the engine FCL carries says Automatic.
fuzzy::Engine as_fcl_carries_it(fuzzy::Engine engine) {
  for (auto& o : engine.outputs) o.defuzzifier.weighted_type = fuzzy::WeightedType::Automatic;
  return engine;
}

fuzzy::Dataset inputs_for(const fs::path& example, const fuzzy::Engine& engine) {
  fs::path dataset = example;
  dataset.replace_extension(".fld");
  return fs::exists(dataset) ? read_dataset_or_fail(dataset) : fuzzy::grid_dataset(engine, 9);
}

// The shipped examples fuzzylite's FCL cannot carry whole, and why (by the name example_name gives them).
// Resolution: FCL has no sampling resolution, so fuzzylite reads 100 for an example sampled at 200 or 500.
const std::map<std::string, std::string> kNotCarried{
    {"mamdani_AllTerms", "resolution 200"},
    {"mamdani_Laundry", "resolution 500"},
    {"mamdani_SimpleDimmer", "resolution 200"},
    {"mamdani_SimpleDimmerChained", "resolution 500"},
    {"mamdani_SimpleDimmerInverse", "resolution 500"},
    {"mamdani_octave_investment_portfolio", "resolution 200"},
    {"mamdani_octave_mamdani_tip_calculator", "resolution 200"},
    {"original_mamdani_AllTerms", "resolution 200"},
    {"original_mamdani_Laundry", "resolution 500"},
    {"original_mamdani_SimpleDimmer", "resolution 200"},
    {"original_mamdani_SimpleDimmerInverse", "resolution 500"},
    {"original_mamdani_octave_investment_portfolio", "resolution 200"},
    {"original_mamdani_octave_mamdani_tip_calculator", "resolution 200"},
    // Its inputs lock their range; FCL locks outputs only. Its dataset's inputs lie inside the range, where
    // the lock changes nothing, so its outputs there are still the example's.
    {"hybrid_tipper", "input service locks its range"},
};

class FuzzyliteFcl : public ::testing::TestWithParam<fs::path> {};

// fuzzylite writes the example as FCL; read here, it gives what fuzzylite gives on that FCL, and where FCL
// carries the whole engine (write_fcl says so), the example's own outputs: its dataset, or fuzzylite on the
// FLL.
TEST_P(FuzzyliteFcl, ReadsAsFuzzyliteImportsIt) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const fs::path fll = GetParam();
  const std::string name = example_name(fll);
  const auto original = read_engine_or_fail(fll);
  const auto fcl = fuzzylite_fcl_of(fll);
  const auto engine = read_engine_or_fail(fcl);
  const auto inputs = inputs_for(fll, original);
  expect_same_dataset(fuzzylite_fcl_outputs(fcl, inputs, name), ours(engine, inputs), 1e-6,
                      name + " (fuzzylite's FCL)");

  const auto carried = fuzzy::write_fcl(original);
  const auto refused = kNotCarried.find(name);
  if (refused == kNotCarried.end()) {
    ASSERT_TRUE(carried.ok()) << to_string(carried.errors());
    fs::path dataset = fll;
    dataset.replace_extension(".fld");
    const auto expected =
        fs::exists(dataset) ? inputs : fuzzylite_outputs(fuzzy::write_fll(original), inputs, name + "_fll");
    expect_same_dataset(expected, ours(engine, inputs), 1e-6, name + " (the example's outputs)");
    return;
  }
  ASSERT_FALSE(carried.ok()) << name << " is listed as not carried by FCL, but write_fcl writes it";
  EXPECT_NE(to_string(carried.errors()).find(refused->second), std::string::npos)
      << to_string(carried.errors());
  if (name == "hybrid_tipper")
    expect_same_dataset(inputs, ours(engine, inputs), 1e-6, name + " (inside the range)");
}

std::vector<fs::path> shipped_fll_all() {
  return example_files(".fll");
}

INSTANTIATE_TEST_SUITE_P(Examples, FuzzyliteFcl, ::testing::ValuesIn(shipped_fll_all()),
                         [](const ::testing::TestParamInfo<fs::path>& p) { return example_name(p.param); });

TEST(FuzzyliteFclCount, ThirtyOneExamplesFourteenNotCarriedWhole) {
  EXPECT_EQ(shipped_fll_all().size(), 31u);
  int not_carried = 0;
  for (const auto& f : shipped_fll_all()) not_carried += !fuzzy::write_fcl(read_engine_or_fail(f)).ok();
  EXPECT_EQ(not_carried, static_cast<int>(kNotCarried.size()));
}

class ShippedFcl : public ::testing::TestWithParam<fs::path> {};

// The FCL files fuzzylite ships (3 decimals, so not the FLL's numbers): fuzzylite's outputs on them.
TEST_P(ShippedFcl, ReadsAsFuzzyliteImportsIt) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const fs::path fcl = GetParam();
  const auto engine = read_engine_or_fail(fcl);
  const auto inputs = inputs_for(fcl, engine);
  expect_same_dataset(fuzzylite_fcl_outputs(fcl, inputs, example_name(fcl) + "_shipped"),
                      ours(engine, inputs), 1e-6, fcl.string());
}

std::vector<fs::path> shipped_fcl() {
  return example_files(".fcl");
}

INSTANTIATE_TEST_SUITE_P(Examples, ShippedFcl, ::testing::ValuesIn(shipped_fcl()),
                         [](const ::testing::TestParamInfo<fs::path>& p) { return example_name(p.param); });

TEST(ShippedFclCount, Eighteen) {
  EXPECT_EQ(shipped_fcl().size(), 18u);
}

class ShippedFllAsFcl : public ::testing::TestWithParam<fs::path> {};

// An engine FCL can say, written as FCL here: fuzzylite reading that file gives what it gives on the FLL, and
// it reads back here as an engine with the same outputs. What FCL cannot say is refused, naming it.
TEST_P(ShippedFllAsFcl, ReadsBackInFuzzyliteAndHere) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const fs::path fll = GetParam();
  const auto engine = read_engine_or_fail(fll);
  const auto fcl = fuzzy::write_fcl(engine);
  if (!fcl) {
    EXPECT_NE(to_string(fcl.errors()).find("FCL cannot say this: "), std::string::npos);
    return;
  }
  const std::string tag =
      fll.stem().string() + "_" + std::to_string(std::hash<std::string>{}(fll.string()) % 100000);
  const auto path = scratch_dir() / (tag + ".written.fcl");
  ASSERT_EQ(io::write_file_atomically(path, *fcl), "");
  const auto inputs = fuzzy::grid_dataset(engine, 7);
  const auto from_fll = fuzzylite_outputs(fuzzy::write_fll(engine), inputs, tag + "_fll");
  expect_same_dataset(from_fll, fuzzylite_fcl_outputs(path, inputs, tag + "_fcl"), 1e-9, fll.string());
  const auto back = read_engine_or_fail(path);
  expect_same_dataset(ours(engine, inputs), ours(back, inputs), 0.0, fll.string() + " read back");
  EXPECT_EQ(fuzzy::write_fll(back), fuzzy::write_fll(as_fcl_carries_it(engine)))
      << "FCL did not carry the whole engine";
  EXPECT_EQ(*fuzzy::write_fcl(back), *fcl) << "written FCL is not a fixed point";
}

std::vector<fs::path> shipped_fll() {
  std::vector<fs::path> files;
  for (const auto& f : example_files(".fll"))
    if (f.string().find("/original/") == std::string::npos) files.push_back(f);
  for (const auto& f : walk_controller_files()) files.push_back(f);
  return files;
}

INSTANTIATE_TEST_SUITE_P(Examples, ShippedFllAsFcl, ::testing::ValuesIn(shipped_fll()),
                         [](const ::testing::TestParamInfo<fs::path>& p) {
                           return p.param.string().find("/data/controllers/") != std::string::npos
                                      ? "walk_" + p.param.parent_path().filename().string() + "_" +
                                            p.param.stem().string()
                                      : example_name(p.param);
                         });

TEST(ShippedFllAsFclCount, TenExamplesFclCanSay) {
  int written = 0;
  for (const auto& f : shipped_fll()) written += fuzzy::write_fcl(read_engine_or_fail(f)).ok();
  // The others: the 7 sampled at resolutions other than 100, hybrid/tipper and the walk's controllers, whose
  // inputs lock their range.
  EXPECT_EQ(written, 10);
}

// What write_fcl carries beyond fuzzylite's exporter, and what it refuses: an engine with all of it, through
// fuzzylite and back.
constexpr const char* kEveryFeature = R"(Engine: every
  description: what FCL carries
InputVariable: x
  enabled: true
  range: 0 1
  lock-range: false
  term: a Triangle 0 0.5 1 0.5
  term: b Discrete 0 0 0.5 1 1 0 0.75
  term: c Function x*x
  term: e Spike 0.5 0.1 0.75
InputVariable: w
  enabled: false
  range: -inf inf
  lock-range: false
  term: a Triangle 0 0.5 1
OutputVariable: y
  enabled: true
  range: 0 1
  lock-range: true
  aggregation: EinsteinSum
  defuzzifier: Bisector 100
  default: 0.25
  lock-previous: true
  term: c Triangle 0 0.5 1
  term: d Trapezoid 0 0.1 0.2 0.3
OutputVariable: z
  enabled: true
  range: 0 2
  lock-range: false
  aggregation: none
  defuzzifier: WeightedSum Tsukamoto
  default: nan
  lock-previous: false
  term: c Ramp 0 1
  term: d Constant 1.5
RuleBlock: rb1
  enabled: true
  conjunction: HamacherProduct
  disjunction: NilpotentMaximum
  implication: AlgebraicProduct
  activation: General
  rule: if x is very a and (x is not b or x is seldom somewhat c) then y is c with 0.5
  rule: if x is any then y is d and z is c
  rule: if x is extremely e then y is very c and z is d
RuleBlock: off
  enabled: false
  conjunction: none
  disjunction: none
  implication: Minimum
  activation: General
  rule: if x is a then y is d
)";

TEST(Fcl, WritesWhatFuzzylitesImporterReadsBeyondItsExporter) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  const auto engine = fuzzy::read_fll(kEveryFeature, "every.fll");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  const auto fcl = fuzzy::write_fcl(*engine);
  ASSERT_TRUE(fcl.ok()) << to_string(fcl.errors());
  for (const char* said : {"ENABLED : FALSE;", "LOCK : RANGE;", "DEFAULT := 0.25 | NC;", "(1, 0) 0.75;",
                           "TERM d := 1.5;", "// what FCL carries"})
    EXPECT_NE(fcl->find(said), std::string::npos) << said << "\n" << *fcl;
  const auto path = scratch_dir() / "every.fcl";
  ASSERT_EQ(io::write_file_atomically(path, *fcl), "");
  const auto inputs = fuzzy::grid_dataset(*engine, 41);
  expect_same_dataset(fuzzylite_outputs(fuzzy::write_fll(*engine), inputs, "every_fll"),
                      fuzzylite_fcl_outputs(path, inputs, "every_fcl"), 1e-9, "fuzzylite on the written FCL");
  const auto back = read_engine_or_fail(path);
  auto described = back;
  described.description = engine->description;  // a comment in FCL: not read back
  EXPECT_EQ(fuzzy::write_fll(described), fuzzy::write_fll(as_fcl_carries_it(*engine)));
}

TEST(Fcl, RefusesWhatItCannotSayNamingIt) {
  std::string text = kEveryFeature;
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("  activation: General\n  rule: if x is very", "  activation: Highest 2\n  rule: if x is very");
  replace("defuzzifier: Bisector 100", "defuzzifier: Bisector 300");
  replace("range: 0 1\n  lock-range: false\n  term: a Triangle 0 0.5 1 0.5",
          "range: 0 1\n  lock-range: true\n  term: a Triangle 0 0.5 1 0.5");
  replace("WeightedSum Tsukamoto", "WeightedSum TakagiSugeno");
  const auto engine = fuzzy::read_fll(text, "refused.fll");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  const auto fcl = fuzzy::write_fcl(*engine);
  ASSERT_FALSE(fcl.ok());
  const std::string all = to_string(fcl.errors());
  EXPECT_EQ(fcl.errors().size(), 4u) << all;
  for (const char* why : {"rule block rb1 activates by Highest (FCL activates every rule)",
                          "output y samples at resolution 300 (FCL gives no resolution: fuzzylite reads 100)",
                          "input x locks its range (fuzzylite's FCL locks outputs only)",
                          "output z reads its monotonic terms as Takagi-Sugeno"})
    EXPECT_NE(all.find(std::string("FCL cannot say this: ") + why), std::string::npos) << all;
}

constexpr const char* kValidFcl = R"(FUNCTION_BLOCK t

VAR_INPUT
  x : REAL;
END_VAR

VAR_OUTPUT
  y : REAL;
END_VAR

FUZZIFY x
  RANGE := (0 .. 1);
  TERM a := Triangle 0 0.5 1;
  TERM b := (0, 1) (1, 0);
END_FUZZIFY

DEFUZZIFY y
  RANGE := (0 .. 1);
  TERM c := Triangle 0 0.2 1;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := 0;
END_DEFUZZIFY

RULEBLOCK rules
  AND : MIN;
  ACT : MIN;
  RULE 1 : if x is a then y is c;
  RULE 2 : if x is b then y is c with 0.5;
END_RULEBLOCK

END_FUNCTION_BLOCK
)";

// The standard's spellings, which fuzzylite 6 does not read (it never fires an IF ... THEN rule, refuses
// DEFAULT := NC and ACCU in a RULEBLOCK, and (* comments *)): read here as fuzzylite reads its own spelling.
TEST(Fcl, ReadsTheStandardsSpellingsAsFuzzyliteReadsItsOwn) {
  if (!fuzzylite_available()) GTEST_FAIL() << "the fuzzylite binary (Debian package fuzzylite) is the oracle";
  std::string standard = kValidFcl;
  const auto replace = [&](const std::string& from, const std::string& to) {
    standard.replace(standard.find(from), from.size(), to);
  };
  replace("FUNCTION_BLOCK t", "(* the IEC 61131-7\n   spelling *)\nFUNCTION_BLOCK t");
  replace("RULE 1 : if x is a then y is c;", "RULE 1 : IF x IS a THEN y IS c; (* upper case *)");
  replace("RULE 2 : if x is b then y is c with 0.5;", "RULE 2 : IF x IS NOT b THEN y IS c WITH 0.5;");
  replace("  ACCU : MAX;\n  DEFAULT := 0;", "  DEFAULT := NC;");
  replace("  ACT : MIN;", "  ACT : MIN;\n  ACCU : MAX;");
  std::string fuzzylite_spelling = kValidFcl;
  fuzzylite_spelling.replace(fuzzylite_spelling.find("if x is b"), 9, "if x is not b");
  fuzzylite_spelling.replace(fuzzylite_spelling.find("DEFAULT := 0;"), 13, "DEFAULT := nan | NC;");
  const auto engine = fuzzy::read_fcl(standard, "standard.fcl");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  EXPECT_EQ(engine->outputs[0].aggregation, fuzzy::SNorm::Maximum);
  EXPECT_TRUE(engine->outputs[0].lock_previous);
  const auto path = scratch_dir() / "fuzzylite_spelling.fcl";
  ASSERT_EQ(io::write_file_atomically(path, fuzzylite_spelling), "");
  const auto inputs = fuzzy::grid_dataset(*engine, 21);
  expect_same_dataset(fuzzylite_fcl_outputs(path, inputs, "spelling"), ours(*engine, inputs), 1e-9,
                      "standard spelling");
  const auto fuzzylites = fuzzy::read_fcl(fuzzylite_spelling, "f.fcl");
  ASSERT_TRUE(fuzzylites.ok()) << to_string(fuzzylites.errors());
  EXPECT_EQ(fuzzy::write_fll(*fuzzylites), fuzzy::write_fll(*engine));
}

// Malformed FCL: each refused with its line and column and what was expected.
struct BadFcl {
  const char* name;
  const char* from;  // replaced in the valid text...
  const char* to;    // ...by this
  std::size_t line, column;
  const char* says;
};

const BadFcl kBad[] = {
    {"not_fcl", "FUNCTION_BLOCK t", "Engine: t", 1, 1, "expected `FUNCTION_BLOCK NAME` to begin the file"},
    {"unknown_block", "VAR_OUTPUT", "VAR_OUT", 7, 1,
     "expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK"},
    {"lower_case_block", "FUZZIFY x", "fuzzify x", 11, 1, "(in upper case), found `fuzzify x`"},
    {"unclosed_block", "END_FUZZIFY\n", "", 16, 1,
     "expected END_FUZZIFY (closing FUZZIFY at line 11) before `DEFUZZIFY`"},
    {"unclosed_function_block", "END_FUNCTION_BLOCK\n", "", 30, 14, "expected END_FUNCTION_BLOCK"},
    {"after_the_end", "END_FUNCTION_BLOCK\n", "END_FUNCTION_BLOCK\nFUZZIFY z\n", 33, 1,
     "expected nothing but comments after END_FUNCTION_BLOCK"},
    {"unclosed_comment", "  ACT : MIN;", "  ACT : MIN; (* why", 27, 14, "comment `(*` is not closed"},
    {"two_statements", "  x : REAL;", "  x : REAL; z : REAL;", 4, 11, "expected one statement per line"},
    {"not_real", "  x : REAL;", "  x : INT;", 4, 7, "expected the type REAL"},
    {"declaration", "  x : REAL;", "  x REAL;", 4, 3, "expected `NAME : REAL` in VAR_INPUT"},
    {"declared_twice", "  y : REAL;", "  y : REAL;\n  y : REAL;", 9, 3,
     "y is declared twice (first at line 8)"},
    {"undeclared", "FUZZIFY x", "FUZZIFY w", 11, 1, "w is not declared: expected it in VAR_INPUT"},
    {"fuzzify_an_output", "FUZZIFY x", "FUZZIFY y", 11, 1,
     "y is declared in VAR_OUTPUT: its terms go in DEFUZZIFY y"},
    {"range_form", "RANGE := (0 .. 1);\n  TERM a", "RANGE := (0, 1);\n  TERM a", 12, 3,
     "expected `RANGE := (MINIMUM .. MAXIMUM)`"},
    {"range_number", "RANGE := (0 .. 1);\n  TERM a", "RANGE := (0 .. one);\n  TERM a", 12, 18,
     "expected the maximum (a number), found `one`"},
    {"range_twice", "  RANGE := (0 .. 1);\n  TERM a", "  RANGE := (0 .. 1);\n  RANGE := (0 .. 2);\n  TERM a",
     13, 3, "RANGE is given twice in FUZZIFY x (first at line 12)"},
    {"unknown_shape", "Triangle 0 0.5 1;\n  TERM b", "Blob 0 0.5 1;\n  TERM b", 13, 13,
     "unknown term `Blob`"},
    {"parameter_count", "Triangle 0 0.5 1;\n  TERM b", "Triangle 0 0.5;\n  TERM b", 13, 22, "expected 3"},
    {"past_the_height", "Triangle 0 0.5 1;\n  TERM b", "Triangle 0 0.5 1 1 7;\n  TERM b", 13, 22,
     "expected 3"},
    {"parameter_number", "Triangle 0 0.5 1;\n  TERM b", "Triangle 0 half 1;\n  TERM b", 13, 24,
     "found `half`"},
    {"term_form", "TERM a := Triangle", "TERM a = Triangle", 13, 3, "expected `TERM NAME := SHAPE`"},
    {"points", "(0, 1) (1, 0)", "(0, 1) (1 0)", 14, 3, "expected points `(x, y) (x, y)...`"},
    {"point_number", "(0, 1) (1, 0)", "(0, 1) (1, o)", 14, 24,
     "expected a point's membership y (a number), found `o`"},
    {"lock_an_input", "  TERM b := (0, 1) (1, 0);", "  TERM b := (0, 1) (1, 0);\n  LOCK : RANGE;", 15, 3,
     "fuzzylite's FCL locks the range of outputs only"},
    {"unknown_in_fuzzify", "  TERM b := (0, 1) (1, 0);", "  TERM b := (0, 1) (1, 0);\n  METHOD : COG;", 15, 3,
     "expected TERM, RANGE or ENABLED in FUZZIFY x"},
    {"enabled", "  TERM b := (0, 1) (1, 0);", "  TERM b := (0, 1) (1, 0);\n  ENABLED : false;", 15, 3,
     "expected `ENABLED : TRUE` or `ENABLED : FALSE`"},
    {"unknown_method", "METHOD : COG;", "METHOD : CENTROID;", 20, 12,
     "METHOD: unknown `CENTROID`; expected COG, COA, MM, LM, RM, COGS, COGSS or NONE"},
    {"unknown_accu", "ACCU : MAX;", "ACCU : max;", 21, 10, "ACCU: unknown `max`; expected MAX, ASUM"},
    {"default_form", "DEFAULT := 0;", "DEFAULT := 0 | NONE;", 22, 3,
     "expected `DEFAULT := VALUE`, `DEFAULT := VALUE | NC` or `DEFAULT := NC`"},
    {"lock_form", "DEFAULT := 0;", "DEFAULT := 0;\n  LOCK : PREVIOUS, RANGE;", 23, 3,
     "expected `LOCK : PREVIOUS`, `LOCK : RANGE` or `LOCK : PREVIOUS | RANGE`"},
    {"unknown_in_defuzzify", "DEFAULT := 0;", "DEFAULT := 0;\n  RESOLUTION : 200;", 23, 3,
     "expected TERM, RANGE, METHOD, ACCU, DEFAULT, LOCK or ENABLED in DEFUZZIFY y"},
    {"unknown_and", "AND : MIN;", "AND : MINIMUM;", 26, 9, "AND: unknown `MINIMUM`; expected MIN, PROD"},
    {"unknown_in_ruleblock", "AND : MIN;", "AND : MIN;\n  ACTIVATION : HIGHEST;", 27, 3,
     "expected RULE, AND, OR, ACT, ACCU or ENABLED in RULEBLOCK rules"},
    {"rule_form", "RULE 1 : if x is a", "RULE 1 if x is a", 28, 3, "expected `RULE N : IF ... THEN ...`"},
    {"rule_unknown_term", "if x is a then", "if x is q then", 28, 15, "variable `x` has no term `q`"},
    {"rule_weight", "with 0.5", "with half", 29, 39, "expected a number (the rule weight) after `with`"},
    {"accu_disagree", "  ACT : MIN;", "  ACT : MIN;\n  ACCU : ASUM;", 21, 3,
     "ACCU here and ACCU in the RULEBLOCK at line 28 differ for y"},
};

class MalformedFcl : public ::testing::TestWithParam<BadFcl> {};

TEST_P(MalformedFcl, IsRefusedWithItsLineAndColumn) {
  std::string text = kValidFcl;
  const auto at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos) << GetParam().from;
  text.replace(at, std::string(GetParam().from).size(), GetParam().to);
  const auto engine = fuzzy::read_fcl(text, "bad.fcl");
  ASSERT_FALSE(engine.ok()) << text;
  const std::string all = to_string(engine.errors());
  EXPECT_NE(all.find(GetParam().says), std::string::npos) << all;
  bool at_place = false;
  for (const auto& d : engine.errors())
    at_place =
        at_place || (d.file == "bad.fcl" && d.line == GetParam().line && d.column == GetParam().column);
  EXPECT_TRUE(at_place) << "expected at " << GetParam().line << ":" << GetParam().column << "\n" << all;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedFcl, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadFcl>& p) { return std::string(p.param.name); });

TEST(Fcl, TheValidTextReadsAndEmptyTextIsNotAnFcl) {
  const auto engine = fuzzy::read_fcl(kValidFcl, "t.fcl");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  EXPECT_EQ(engine->inputs[0].terms[1].type, fuzzy::TermType::Discrete);
  EXPECT_EQ(engine->rule_blocks[0].rules[1].weight, 0.5);
  const auto empty = fuzzy::read_fcl("(* nothing *)\n", "empty.fcl");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(to_string(empty.errors()).find("expected `FUNCTION_BLOCK NAME` to begin the file, found nothing"),
            std::string::npos);
}

// Through the real binary: convert both ways, eval, check and format read FCL, and a refusal names the file.
TEST(FclCommand, ConvertEvalCheckAndFormat) {
  const auto dir = scratch_dir();
  const auto fll = fuzzylite_examples() / "mamdani/ObstacleAvoidance.fll";
  const auto fcl = dir / "ObstacleAvoidance.fcl";
  auto run = run_cli("fuzzy convert " + fll.string() + " --to fcl -o " + fcl.string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto from_fll = run_cli("fuzzy eval " + fll.string() + " --grid 11");
  const auto from_fcl = run_cli("fuzzy eval " + fcl.string() + " --grid 11");
  ASSERT_EQ(from_fcl.exit_code, 0) << from_fcl.err;
  EXPECT_EQ(from_fcl.out, from_fll.out);
  run = run_cli("fuzzy check " + fcl.string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("output mSteer"), std::string::npos) << run.out;
  EXPECT_EQ(run_cli("fuzzy format " + fcl.string()).out, run_cli("fuzzy format " + fll.string()).out);
  run = run_cli("fuzzy convert " + fcl.string() + " --to fll");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("rule: if obstacle is left then mSteer is right"), std::string::npos) << run.out;
  // FIS to FCL, through the engine both describe.
  const auto fis = fuzzylite_examples() / "takagi-sugeno/octave/linear_tip_calculator.fis";
  run = run_cli("fuzzy convert " + fis.string() + " --to fcl");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("METHOD : COGS;"), std::string::npos) << run.out;
  // The walk's controllers clamp their inputs to the range, which FCL cannot say.
  run = run_cli("fuzzy convert " + (source_dir() / "data/controllers/default/knee_lift.fll").string() +
                " --to fcl");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("FCL cannot say this: input alpha locks its range"), std::string::npos) << run.err;
  const auto dimmer = fuzzylite_examples() / "mamdani/SimpleDimmer.fll";
  run = run_cli("fuzzy convert " + dimmer.string() + " --to fcl -o " + (dir / "refused.fcl").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err.rfind(dimmer.string() + ": FCL cannot say this: output Power samples at resolution 200", 0), 0u)
      << run.err;
  EXPECT_FALSE(fs::exists(dir / "refused.fcl"));
  // A malformed FCL: file, line and column.
  ASSERT_EQ(io::write_file_atomically(
                dir / "bad.fcl", "FUNCTION_BLOCK t\nVAR_INPUT\n  x : INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n"),
            "");
  run = run_cli("fuzzy check " + (dir / "bad.fcl").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind((dir / "bad.fcl").string() + ":3:7: expected the type REAL", 0), 0u) << run.err;
  run = run_cli("fuzzy convert " + fll.string() + " --to fld");
  EXPECT_EQ(run.exit_code, 2) << run.err;
}

}  // namespace
}  // namespace fuzzygait::testing
