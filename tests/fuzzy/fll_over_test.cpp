// write_fll_over: a trained engine written over its original text keeps the author's comments, rules and
// layout, with the terms' new shapes; where the texts do not match, the canonical FLL.
#include <gtest/gtest.h>

#include <string>

#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

const char* kOriginal =
    "# A comment the animator wrote\n"
    "Engine: knee\n"
    "InputVariable: alpha\n"
    "  range: 0.000 1.000\n"
    "  term: start Ramp 0.550 1.000\n"
    "  term: center Triangle 0.100 0.500 0.900  # the fold's middle\n"
    "OutputVariable: velocity\n"
    "  range: 0.000 2.500\n"
    "  aggregation: UnboundedSum\n"
    "  defuzzifier: Centroid 100\n"
    "  term: slow Triangle 0.200 0.450 0.700\n"
    "RuleBlock: timing\n"
    "  implication: AlgebraicProduct\n"
    "  # ease in\n"
    "  rule: if alpha is start then velocity is slow\n"
    "  rule: if alpha is center then velocity is slow\n";

TEST(WriteFllOver, KeepsTheAuthorsTextAndTakesTheNewShapes) {
  auto engine = read_fll(kOriginal, "knee.fll");
  ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
  engine->inputs[0].terms[1].parameters = {0.15, 0.75, 0.95};
  engine->outputs[0].terms[0].parameters = {0.5, 0.8, 1.1};
  const std::string text = write_fll_over(kOriginal, *engine);
  EXPECT_EQ(text.rfind("# A comment the animator wrote\nEngine: knee\n", 0), 0u) << text;
  EXPECT_NE(text.find("  term: center Triangle 0.15 0.75 0.95 # the fold's middle\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  term: slow Triangle 0.5 0.8 1.1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  term: start Ramp 0.55 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  # ease in\n  rule: if alpha is start then velocity is slow\n"), std::string::npos);
  const auto again = read_fll(text, "again.fll");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(write_fll(*again), write_fll(*engine));
}

TEST(WriteFllOver, TextsThatDoNotMatchGiveTheCanonicalFll) {
  auto engine = read_fll(kOriginal, "knee.fll");
  ASSERT_TRUE(engine.ok());
  engine->inputs[0].terms[1].name = "middle";  // the original has no term of that name
  EXPECT_EQ(write_fll_over(kOriginal, *engine), write_fll(*engine));
  EXPECT_EQ(write_fll_over("not an FLL at all", *engine), write_fll(*engine));
}

}  // namespace
}  // namespace fuzzygait::fuzzy
