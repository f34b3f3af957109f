// FLL reader: what it accepts, and every problem it reports (file:line:column and what was expected).
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

constexpr std::string_view kDimmer = R"(Engine: dimmer
description: a light that dims  # comments are ignored
InputVariable: Ambient
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: DARK Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750 0.5
  term: BRIGHT Discrete 0.5 0 0.75 1 1 0
OutputVariable: Power
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: LOW Triangle 0.000 0.250 0.500
  term: HIGH Function 1 - Ambient
RuleBlock: main
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if Ambient is DARK then Power is HIGH
  rule: if Ambient is very not MEDIUM or (Ambient is BRIGHT and Ambient is any) then Power is LOW with 0.5
)";

std::vector<std::string> messages(const Result<Engine>& result) {
  std::vector<std::string> out;
  for (const auto& d : result.errors()) out.push_back(d.to_string());
  return out;
}

TEST(FllReader, ReadsEveryPart) {
  auto result = read_fll(kDimmer, "dimmer.fll");
  ASSERT_TRUE(result.ok()) << to_string(result.errors());
  const Engine& engine = *result;
  EXPECT_EQ(engine.name, "dimmer");
  EXPECT_EQ(engine.description, "a light that dims");
  ASSERT_EQ(engine.inputs.size(), 1u);
  ASSERT_EQ(engine.inputs[0].terms.size(), 3u);
  EXPECT_EQ(engine.inputs[0].terms[1].parameters, (std::vector<double>{0.25, 0.5, 0.75}));
  EXPECT_EQ(engine.inputs[0].terms[1].height, 0.5);
  EXPECT_EQ(engine.inputs[0].terms[2].type, TermType::Discrete);
  EXPECT_EQ(engine.inputs[0].terms[2].parameters.size(), 6u);
  const auto& power = engine.outputs.at(0);
  EXPECT_EQ(power.aggregation, SNorm::Maximum);
  EXPECT_EQ(power.defuzzifier.type, DefuzzifierType::Centroid);
  EXPECT_EQ(power.defuzzifier.resolution, 200);
  EXPECT_TRUE(std::isnan(power.default_value));
  EXPECT_EQ(power.terms[1].formula, "1 - Ambient");
  const auto& block = engine.rule_blocks.at(0);
  EXPECT_EQ(block.name, "main");
  ASSERT_EQ(block.rules.size(), 2u);
  const Rule& rule = block.rules[1];
  EXPECT_EQ(rule.weight, 0.5);
  ASSERT_EQ(rule.antecedent.size(), 5u);  // postfix: p1 p2 p3 and or
  EXPECT_EQ(rule.antecedent[0].proposition.hedges, (std::vector<Hedge>{Hedge::Very, Hedge::Not}));
  EXPECT_EQ(rule.antecedent[2].proposition.hedges, (std::vector<Hedge>{Hedge::Any}));
  EXPECT_EQ(rule.antecedent[3].kind, AntecedentToken::Kind::And);
  EXPECT_EQ(rule.antecedent[4].kind, AntecedentToken::Kind::Or);
  EXPECT_EQ(rule.line, 27u);
}

TEST(FllReader, AcceptsWindowsLineEndingsAndNumberSpellings) {
  auto result = read_fll("Engine: e\r\nInputVariable: x\r\n  range: -inf +inf\r\n  term: t Triangle -1e3 0 1E3\r\n",
                         "crlf.fll");
  ASSERT_TRUE(result.ok()) << to_string(result.errors());
  EXPECT_EQ(result->inputs[0].minimum, -kInf);
  EXPECT_EQ(result->inputs[0].maximum, kInf);
  EXPECT_EQ(result->inputs[0].terms[0].parameters[0], -1000.0);
}

TEST(FllReader, ReportsEveryProblemWithLineColumnAndExpectation) {
  const std::string text =
      "Engine: broken\n"                       // 1
      "InputVariable: in\n"                    // 2
      "  range: 0 one\n"                       // 3
      "  term: a Triangle 0 1\n"               // 4
      "  term: b Blob 1 2\n"                   // 5
      "  enabled: maybe\n"                     // 6
      "  colour: red\n"                        // 7
      "OutputVariable: out\n"                  // 8
      "  range: 0 1\n"                         // 9
      "  defuzzifier: Centroid -5\n"           // 10
      "  aggregation: Sum\n"                   // 11
      "  term: lo Triangle 0 0.5 1\n"          // 12
      "RuleBlock:\n"                           // 13
      "  activation: Sometimes\n"              // 14
      "  rule: if in is a then out lo\n"       // 15
      "  rule: if nothing is a then out is lo\n"  // 16
      "this line has no colon\n";              // 17
  auto result = read_fll(text, "broken.fll");
  ASSERT_FALSE(result.ok());
  const auto m = messages(result);
  const auto has = [&](std::string_view prefix, std::string_view words) {
    for (const auto& s : m)
      if (s.rfind(prefix, 0) == 0 && s.find(words) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("broken.fll:3:12: ", "expected the range maximum (a number), found `one`")) << to_string(result.errors());
  EXPECT_TRUE(has("broken.fll:4:20: ", "expected 3 (or 4 with a height) parameters for a Triangle term, found 2"));
  EXPECT_TRUE(has("broken.fll:5:11: ", "expected a term type"));
  EXPECT_TRUE(has("broken.fll:6:12: ", "expected `true` or `false`, found `maybe`"));
  EXPECT_TRUE(has("broken.fll:7:3: ", "unknown key `colour` in InputVariable"));
  EXPECT_TRUE(has("broken.fll:10:25: ", "expected a resolution"));
  EXPECT_TRUE(has("broken.fll:11:16: ", "expected an S-norm"));
  EXPECT_TRUE(has("broken.fll:14:15: ", "expected an activation method"));
  EXPECT_TRUE(has("broken.fll:15:29: ", "expected `is` after the variable name, found `lo`"));
  EXPECT_TRUE(has("broken.fll:16:12: ", "expected a variable, found unknown `nothing`"));
  EXPECT_TRUE(has("broken.fll:17:1: ", "expected `key: value`"));
  EXPECT_GE(m.size(), 11u);
  // A problem the reader found is not reported a second time by the semantic checks.
  EXPECT_FALSE(has("broken.fll:4: ", "expected 3 parameters")) << to_string(result.errors());
}

TEST(FllReader, ChecksRulesAgainstTheEngine) {
  const std::string text =
      "Engine: e\n"
      "InputVariable: x\n  range: 0 1\n  term: lo Ramp 1 0\n"
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: Centroid 100\n  term: lo Ramp 1 0\n"
      "RuleBlock: r\n"
      "  rule: if x is lo and x is hi then y is lo\n"   // 10: no conjunction; no term hi; no implication
      "  rule: if x is lo then x is lo\n"               // 11: conclusion on an input
      "  rule: if x is lo then y is lo with 0.5 0.6\n"  // 12: trailing token
      "  rule: x is lo then y is lo\n";                 // 13: missing if
  auto result = read_fll(text, "rules.fll");
  ASSERT_FALSE(result.ok());
  const std::string all = to_string(result.errors());
  EXPECT_NE(all.find("rules.fll:10: rule uses `and` but its rule block has `conjunction: none`"), std::string::npos) << all;
  EXPECT_NE(all.find("rules.fll:10:24: variable `x` has no term `hi`"), std::string::npos) << all;
  EXPECT_NE(all.find("rules.fll:10:37: rule concludes on `y` (Centroid) but its rule block has `implication: none`"),
            std::string::npos) << all;
  EXPECT_NE(all.find("rules.fll:10:37: rule concludes on `y` (Centroid) which has `aggregation: none`"),
            std::string::npos) << all;
  EXPECT_NE(all.find("rules.fll:11:25: expected an output variable, found unknown `x`"), std::string::npos) << all;
  EXPECT_NE(all.find("rules.fll:12:42: expected `and`, `with` or the end of the rule, found `0.6`"), std::string::npos)
      << all;
  EXPECT_NE(all.find("rules.fll:13:9: expected `if` to begin the rule, found `x`"), std::string::npos) << all;
}

TEST(FllReader, ReportsBadFormulasAndParameters) {
  const std::string text =
      "Engine: e\n"
      "InputVariable: x\n  range: 0 1\n"
      "  term: d Discrete 0 1 0.5\n"         // 4: odd count: the last is a height, leaving one pair: fine
      "  term: u Discrete 1 0 0 1\n"         // 5: x not increasing
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage TakagiSugeno\n"
      "  term: f Function 2 * (x + zz\n"     // 9: unclosed, unknown zz
      "  term: g Function sin(x, 1)\n"       // 10: arity
      "  term: h Linear 1 2 3\n"             // 11: one input -> 2 coefficients
      "  term: i Function -x\n";             // 12: fuzzylite negates with ~
  auto result = read_fll(text, "terms.fll");
  ASSERT_FALSE(result.ok());
  const std::string all = to_string(result.errors());
  EXPECT_EQ(all.find("terms.fll:4:"), std::string::npos) << all;
  EXPECT_NE(all.find("terms.fll:5: input variable `x`, term `u` (Discrete): expected the x values in increasing order"),
            std::string::npos) << all;
  EXPECT_NE(all.find("terms.fll:9: "), std::string::npos) << all;
  EXPECT_NE(all.find("unknown variable `zz`"), std::string::npos) << all;
  EXPECT_NE(all.find("terms.fll:10: "), std::string::npos) << all;
  EXPECT_NE(all.find("function `sin` takes 1 argument(s), found 2"), std::string::npos) << all;
  EXPECT_NE(all.find("terms.fll:11: output variable `y`, term `h` (Linear): expected 2 coefficients"),
            std::string::npos) << all;
  EXPECT_NE(all.find("terms.fll:12: "), std::string::npos) << all;
  EXPECT_NE(all.find("negate with `~`"), std::string::npos) << all;
}

TEST(FllReader, RejectsTextThatIsNotFll) {
  for (const std::string_view garbage : {"\x01\x02\x03 binary", "{\"json\": true}", "key: value", "Engine: e\n  range: 0 1"}) {
    auto result = read_fll(garbage, "junk");
    EXPECT_FALSE(result.ok()) << garbage;
    for (const auto& d : result.errors()) EXPECT_GT(d.line, 0u) << d.to_string();
  }
}

TEST(FllReader, MissingFileIsReported) {
  auto result = read_fll_file("/nonexistent/controller.fll");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.errors()[0].to_string().find("/nonexistent/controller.fll"), std::string::npos);
}

TEST(FllNumbers, ShortestRoundTrip) {
  for (const double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 1.0, 0.0}) {
    const auto text = format_number(v);
    EXPECT_EQ(parse_number(text), v) << text;
  }
  EXPECT_EQ(format_number(0.25), "0.25");
  EXPECT_EQ(format_number(kInf), "inf");
  EXPECT_EQ(format_number(-kInf), "-inf");
  EXPECT_EQ(format_number(kNaN), "nan");
  EXPECT_FALSE(parse_number("1.0.0"));
  EXPECT_FALSE(parse_number("12abc"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("1e999")) << "out of range: whoever means infinity writes inf";
  EXPECT_FALSE(parse_number("-1e999"));
  EXPECT_EQ(parse_number("+inf"), kInf);
}

}  // namespace
}  // namespace fuzzygait::fuzzy

namespace fuzzygait::fuzzy {
namespace {

std::string engine_with(std::string_view formula_or_rule_line, bool is_rule) {
  std::string text =
      "Engine: hostile\nInputVariable: x\n  range: 0 1\n  term: t Ramp 0 1\n"
      "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage\n";
  if (is_rule) return text + "  term: c Constant 1\nRuleBlock: r\n  rule: " + std::string(formula_or_rule_line) + "\n";
  return text + "  term: c Function " + std::string(formula_or_rule_line) + "\n";
}

std::string all_messages(std::string_view text) {
  auto result = read_fll(text, "hostile.fll");
  EXPECT_FALSE(result.ok());
  return to_string(result.errors());
}

TEST(FllReaderHostile, DeepNestingIsRefusedNotACrash) {
  const std::string deep_rule = "if " + std::string(20000, '(') + "x is t" + std::string(20000, ')') + " then y is c";
  EXPECT_NE(all_messages(engine_with(deep_rule, true)).find("hostile.fll:10:"), std::string::npos);
  const std::string parens = std::string(30000, '(') + "x" + std::string(30000, ')');
  EXPECT_NE(all_messages(engine_with(parens, false)).find("nests deeper than"), std::string::npos);
  EXPECT_NE(all_messages(engine_with(std::string(60000, '~') + "x", false)).find("nests deeper than"),
            std::string::npos);
  std::string powers = "x";
  for (int i = 0; i < 5000; ++i) powers += "^x";
  EXPECT_NE(all_messages(engine_with(powers, false)).find("nests deeper than"), std::string::npos);
  // Nesting within the limit still works.
  auto fine = read_fll(engine_with("if ((x is t)) then y is c", true), "fine.fll");
  EXPECT_TRUE(fine.ok()) << to_string(fine.errors());
}

TEST(FllReaderHostile, LongLinesEmptyFilesControlCharactersAndHugeNumbers) {
  EXPECT_NE(all_messages("Engine: e\ndescription: " + std::string(100000, 'a') + "\n")
                .find("hostile.fll:2:65537: line too long (at most 65536 characters)"),
            std::string::npos);
  EXPECT_NE(all_messages("").find("hostile.fll:1:1: expected `Engine: NAME` to begin the file, found an empty file"),
            std::string::npos);
  EXPECT_NE(all_messages("InputVariable: x\n  range: 0 1\n").find("hostile.fll:1:1: expected `Engine: NAME` before"),
            std::string::npos);
  EXPECT_NE(all_messages(std::string("Engine: h\0ip\n", 12)).find("hostile.fll:1:10: unexpected control character (code 0)"),
            std::string::npos);
  EXPECT_NE(all_messages("Engine: e\nInputVariable: x\n  range: -1e999 1\n")
                .find("hostile.fll:3:10: expected the range minimum (a number), found `-1e999`"),
            std::string::npos);
}

TEST(FllReaderHostile, ReportsAtMostAHundredProblemsThenACount) {
  std::string text = "Engine: e\n";
  for (int i = 0; i < 300000; ++i) text += "bad line\n";
  auto result = read_fll(text, "many.fll");
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.errors().size(), 101u);
  EXPECT_EQ(result.errors().back().message, "... and 299900 more problems");
}

}  // namespace
}  // namespace fuzzygait::fuzzy
