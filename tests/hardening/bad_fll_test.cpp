// Malformed FLL files through `fuzzygait fuzzy format FILE -o OUT`: every one rejected with a message
// naming the file and the line, no crash, nothing written.
#include <gtest/gtest.h>

#include <string>

#include "hardening/bad_file.hpp"

namespace fuzzygait::testing {
namespace {

// A shipped controller: Mamdani additive form, one input, one output, three rules.
std::string valid_fll() { return read_text(source_dir() / "data/controllers/default/hip_swing.fll"); }

std::string cut_after(const std::string& text, const std::string& marker, std::size_t extra) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return text.substr(0, at == std::string::npos ? text.size() : at + extra);
}

const BadFile kBadFll[] = {
    {"truncated_in_a_term", [](const std::string& v) { return cut_after(v, "Triangle -1.000", 4); }},
    {"truncated_in_a_rule", [](const std::string& v) { return cut_after(v, "rule: if delta is center", 14); }},
    {"binary_junk", [](const std::string&) { return binary_junk(4096, 1); }},
    {"binary_after_the_engine", [](const std::string&) { return "Engine: x\n" + binary_junk(4096, 2); }},
    {"unknown_term_type", [](const std::string& v) { return replaced(v, "Triangle -1.000", "Wobble -1.000"); }},
    {"unknown_t_norm", [](const std::string& v) {
       return replaced(v, "implication: AlgebraicProduct", "implication: AlgebraicMaximum"); }},
    {"unknown_s_norm", [](const std::string& v) {
       return replaced(v, "aggregation: UnboundedSum", "aggregation: UnboundedMax"); }},
    {"unknown_defuzzifier", [](const std::string& v) { return replaced(v, "Centroid 100", "Centre 100"); }},
    {"unknown_hedge", [](const std::string& v) { return replaced(v, "velocity is fast", "velocity is quite fast"); }},
    {"unknown_variable_in_a_rule", [](const std::string& v) {
       return replaced(v, "if delta is center", "if gamma is center"); }},
    {"unknown_term_in_a_rule", [](const std::string& v) {
       return replaced(v, "delta is center then", "delta is middle then"); }},
    {"unknown_key", [](const std::string& v) { return replaced(v, "lock-range: true", "lock-ranges: true"); }},
    {"unknown_section", [](const std::string& v) {
       return replaced(v, "OutputVariable: velocity", "OutputVar: velocity"); }},
    {"too_few_parameters", [](const std::string& v) {
       return replaced(v, "Triangle -1.000 0.000 1.000", "Triangle -1.000 0.000"); }},
    {"word_for_a_parameter", [](const std::string& v) {
       return replaced(v, "Triangle -1.000 0.000 1.000", "Triangle -1.000 zero 1.000"); }},
    {"absurd_resolution", [](const std::string& v) { return replaced(v, "Centroid 100", "Centroid 1000000000000"); }},
    {"number_out_of_range", [](const std::string& v) {
       return replaced(v, "range: -1.000 1.000", "range: -1e999 1.000"); }},
    {"inverted_range", [](const std::string& v) {
       return replaced(v, "range: -1.000 1.000", "range: 1.000 -1.000"); }},
    {"variable_defined_twice", [](const std::string& v) {
       return replaced(v, "OutputVariable: velocity", "InputVariable: delta\nOutputVariable: velocity"); }},
    {"nul_byte_in_a_name", [](const std::string& v) {
       return replaced(v, "Engine: hip_swing", std::string("Engine: hip\0swing", 17)); }},
    {"megabyte_line", [](const std::string& v) {
       return replaced(v, "Engine: hip_swing", "Engine: hip_swing\ndescription: " + std::string(3 << 20, 'a')); }},
    {"rule_nested_20000_deep", [](const std::string& v) {
       return replaced(v, "rule: if delta is start",
                       "rule: if " + std::string(20000, '(') + "delta is start" + std::string(20000, ')')); }},
    {"formula_nested_100000_deep", [](const std::string& v) {
       return replaced(v, "term: end Ramp 0.000 1.000",
                       "term: end Ramp 0.000 1.000\n  term: f Function " + std::string(100000, '(') + "delta" +
                           std::string(100000, ')')); }},
    {"formula_with_a_million_negations", [](const std::string& v) {
       return replaced(v, "term: end Ramp 0.000 1.000",
                       "term: end Ramp 0.000 1.000\n  term: f Function " + std::string(1000000, '~') + "delta"); }},
    {"formula_with_200000_powers", [](const std::string& v) {
       return replaced(v, "term: end Ramp 0.000 1.000",
                       "term: end Ramp 0.000 1.000\n  term: f Function delta" + repeated("^delta", 200000)); }},
    {"three_hundred_thousand_bad_lines", [](const std::string& v) { return v + repeated("bogus line\n", 300000); }},
    {"empty_file", [](const std::string&) { return std::string(); }, false},
    {"only_comments", [](const std::string&) { return std::string("# a controller\n# to come\n"); }, false},
};

class BadFll : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadFll, IsRejectedWithFileAndLine) {
  const ScratchDir dir("fll");
  const auto file = dir / "controller.fll";
  write_text(file, GetParam().make(valid_fll()));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("fuzzy format " + quoted(file) + " -o " + quoted(out / "canonical.fll"));
  expect_rejected(result, file, GetParam().names_a_line, out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFll, ::testing::ValuesIn(kBadFll), bad_file_name);

// The same reader behind `fuzzygait walk --controllers DIR`: a broken controller in a set stops the walk
// before anything is written, naming the controller's file.
TEST(BadControllerSet, BrokenControllerStopsTheWalk) {
  const ScratchDir dir("set");
  const auto set = dir / "set";
  std::filesystem::copy(source_dir() / "data/controllers/default", set);
  write_text(set / "knee_lift.fll", binary_junk(2048, 3));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("walk --controllers " + quoted(set) + " --steps 2 --out " + quoted(out));
  EXPECT_FALSE(looks_like_a_crash(result)) << result.err;
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("knee_lift.fll:1"), std::string::npos) << result.err;
  EXPECT_EQ(file_count(out), 0);
}

}  // namespace
}  // namespace fuzzygait::testing
