// `fuzzy compile`'s C (fuzzy/c_code.hpp): every shipped fuzzylite example and default walk controller it
// compiles, built by the system C compiler and run on 10,000 rows, gives Controller::evaluate's outputs
// within 1e-12 (NaN where it gives NaN); the others are refused, each with its reason.
#include "fuzzygait/fuzzy/c_code.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "fuzzy_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"

namespace fuzzygait::testing {
namespace {

constexpr int kRows = 10000;
const char* const kCompiler = "cc -std=c99 -Wall -Wextra -Werror -pedantic -O2";

// The engines fuzzylite ships that are not in closed form on the flat paths, and why.
const std::map<std::string, std::string> kRefused = {
    {"hybrid/tipper", "is defuzzified by Centroid"},
    {"mamdani/AllTerms", "is defuzzified by Centroid"},
    {"mamdani/Laundry", "is defuzzified by MeanOfMaximum"},
    {"mamdani/ObstacleAvoidance", "is defuzzified by"},
    {"mamdani/SimpleDimmer", "is defuzzified by Centroid"},
    {"mamdani/SimpleDimmerChained", "is defuzzified by"},
    {"mamdani/SimpleDimmerInverse", "is defuzzified by"},
    {"mamdani/octave/investment_portfolio", "is defuzzified by"},
    {"mamdani/octave/mamdani_tip_calculator", "is defuzzified by"},
    {"original/mamdani/AllTerms", "is defuzzified by Centroid"},
    {"original/mamdani/Laundry", "is defuzzified by MeanOfMaximum"},
    {"original/mamdani/SimpleDimmer", "is defuzzified by Centroid"},
    {"original/mamdani/SimpleDimmerInverse", "is defuzzified by Centroid"},
    {"original/mamdani/octave/investment_portfolio", "(aggregation EinsteinSum)"},
    {"original/mamdani/octave/mamdani_tip_calculator", "(aggregation AlgebraicSum)"},
    {"hybrid/ObstacleAvoidance", "is defuzzified by Centroid"},
    {"original/tsukamoto/tsukamoto", "(Tsukamoto)"},
    {"tsukamoto/tsukamoto", "(Tsukamoto)"},
};

std::string relative_name(const std::filesystem::path& path) {
  return std::filesystem::relative(path, fuzzylite_examples()).replace_extension().string();
}

// Reads rows of inputs (strtod: numbers, nan, inf), evaluates, prints the outputs with %.17g; the outputs
// carry from row to row, as the test's Controller::evaluate loop carries them. `real`: double or float.
std::string driver(std::size_t inputs, std::size_t outputs, const std::string& real) {
  std::ostringstream c;
  c << "#include <math.h>\n#include <stdio.h>\n#include <stdlib.h>\n"
    << "void t_evaluate(const " << real << "* inputs, " << real << "* outputs);\n"
    << "int main(void) {\n  " << real << " in[" << std::max<std::size_t>(inputs, 1) << "], out["
    << std::max<std::size_t>(outputs, 1) << "];\n  char word[64];\n  size_t i;\n"
    << "  for (i = 0; i < " << outputs << "; ++i) out[i] = NAN;\n"
    << "  for (;;) {\n    for (i = 0; i < " << inputs << "; ++i) {\n"
    << "      if (scanf(\"%63s\", word) != 1) return 0;\n      in[i] = (" << real
    << ")strtod(word, NULL);\n    }\n"
    << "    t_evaluate(in, out);\n"
    << "    for (i = 0; i < " << outputs << "; ++i) printf(i + 1 < " << outputs
    << " ? \"%.17g \" : \"%.17g\\n\", (double)out[i]);\n"
    << "  }\n}\n";
  return c.str();
}

std::string text_of(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// kRows rows: each input uniform over its range (or [-10, 10] where infinite), with the range's ends, values
// just outside and far outside it, and NaN among them.
std::vector<std::vector<double>> input_rows(const fuzzy::Engine& engine, unsigned seed) {
  std::mt19937_64 random(seed);
  std::vector<std::vector<double>> rows(kRows, std::vector<double>(engine.inputs.size()));
  for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
    const double lo = std::isfinite(engine.inputs[i].minimum) ? engine.inputs[i].minimum : -10.0;
    const double hi = std::isfinite(engine.inputs[i].maximum) ? engine.inputs[i].maximum : 10.0;
    const double span = hi - lo;
    const std::vector<double> special = {lo,
                                         hi,
                                         lo - 0.01 * span,
                                         hi + 0.01 * span,
                                         lo - 10 * span - 1,
                                         hi + 10 * span + 1,
                                         std::nan(""),
                                         0.5 * (lo + hi)};
    std::uniform_real_distribution<double> uniform(lo, hi);
    for (int r = 0; r < kRows; ++r) {
      const bool odd = r % 97 == 0 || (r + static_cast<int>(i)) % 53 == 0;
      rows[r][i] = odd ? special[(r / 53 + i) % special.size()] : uniform(random);
    }
  }
  return rows;
}

struct Outcome {
  bool compiled = false;
  std::string refusal;
  int nan_outputs = 0;  // outputs Controller::evaluate gave as NaN (the C agreeing)
};

// float (single_precision): C's output is Controller::evaluate's on the same float inputs, rounded to float
// (the arithmetic is double in both); a result within 1e-12 of a float rounding boundary may round to the
// float beside it.
bool same_float(double expected, double c) {
  const float e = static_cast<float>(expected);
  if (std::isnan(e)) return std::isnan(c);
  const auto f = static_cast<float>(c);
  return f == c && (f == e || f == std::nextafter(e, INFINITY) || f == std::nextafter(e, -INFINITY));
}

// Writes and compiles the C for `path`, runs it on input_rows and compares with Controller::evaluate.
Outcome check_file(const std::filesystem::path& path, const std::string& tag, bool single_precision = false) {
  auto engine = fuzzy::read_controller_file(path);
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  if (!engine.ok()) return {};
  fuzzy::CCodeOptions options;
  options.prefix = "t";
  options.single_precision = single_precision;
  auto code = fuzzy::write_c(*engine, options, path.string());
  if (!code) {
    EXPECT_EQ(code.errors().size(), 1u);
    return {false, to_string(code.errors())};
  }
  const auto dir = scratch_dir() / ("c_" + tag);
  std::filesystem::create_directories(dir);
  EXPECT_EQ(io::write_file_atomically(dir / "controller.c", code->source), "");
  EXPECT_EQ(io::write_file_atomically(dir / "main.c", driver(engine->inputs.size(), engine->outputs.size(),
                                                             single_precision ? "float" : "double")),
            "");
  const auto built = run_command(std::string(kCompiler) + " " + (dir / "controller.c").string() + " " +
                                 (dir / "main.c").string() + " -lm -o " + (dir / "run").string());
  EXPECT_EQ(built.exit_code, 0) << tag << ":\n" << built.err << built.out;
  if (built.exit_code != 0) return {true, {}};

  auto rows = input_rows(*engine, 20261225u + static_cast<unsigned>(tag.size()));
  if (single_precision)
    for (auto& row : rows)
      for (double& x : row) x = static_cast<float>(x);
  std::string in;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) in += (i ? " " : "") + text_of(row[i]);
    in += "\n";
  }
  EXPECT_EQ(io::write_file_atomically(dir / "in.txt", in), "");
  const auto ran = run_command((dir / "run").string() + " < " + (dir / "in.txt").string());
  EXPECT_EQ(ran.exit_code, 0) << ran.err;

  auto controller = fuzzy::Controller::build(*engine);
  EXPECT_TRUE(controller.ok());
  if (!controller.ok()) return {true, {}};
  auto ws = controller->make_workspace();
  std::vector<double> outputs(engine->outputs.size(), fuzzy::kNaN);
  std::istringstream printed(ran.out);
  int reported = 0, rows_read = 0, nan_outputs = 0;
  for (const auto& row : rows) {
    controller->evaluate(row, outputs, ws);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
      std::string word;
      if (!(printed >> word)) {
        ADD_FAILURE() << tag << ": the C program printed " << rows_read << " rows";
        return {true, {}};
      }
      const double c = std::strtod(word.c_str(), nullptr), e = outputs[o];
      nan_outputs += std::isnan(e);
      const bool same = single_precision ? same_float(e, c)
                                         : (std::isnan(e) && std::isnan(c)) || e == c ||
                                               std::abs(e - c) <= 1e-12 * std::max(1.0, std::abs(e));
      if (!same && reported++ < 5) {
        std::string inputs;
        for (const double x : row) inputs += text_of(x) + " ";
        ADD_FAILURE() << tag << ": row " << rows_read + 1 << " (" << inputs << "), output "
                      << engine->outputs[o].name << ": Controller::evaluate " << text_of(e) << ", C " << word;
      }
    }
    if (single_precision)  // the C program carries float outputs from row to row
      for (double& y : outputs) y = static_cast<float>(y);
    ++rows_read;
  }
  EXPECT_EQ(rows_read, kRows) << tag;
  std::string rest;
  EXPECT_FALSE(printed >> rest) << tag << ": more output than rows";
  return {true, {}, nan_outputs};
}

TEST(CCode, ShippedExamplesCompileToCThatAgreesOrAreRefusedWithTheirReason) {
  const auto files = example_files(".fll");
  ASSERT_EQ(files.size(), 31u) << "fuzzylite's examples at " << fuzzylite_examples();
  std::set<std::string> refused, compiled;
  int nan_outputs = 0;
  for (const auto& file : files) {
    const std::string name = relative_name(file);
    SCOPED_TRACE(name);
    const Outcome outcome = check_file(file, example_name(file));
    if (outcome.compiled) {
      compiled.insert(name);
      nan_outputs += outcome.nan_outputs;
      EXPECT_EQ(kRefused.count(name), 0u) << name << " compiles, but is listed as refused";
      continue;
    }
    refused.insert(name);
    EXPECT_NE(outcome.refusal.find(file.string() + ": cannot compile to C: "), std::string::npos)
        << outcome.refusal;
    const auto expected = kRefused.find(name);
    if (expected == kRefused.end()) {
      ADD_FAILURE() << name << " is refused: " << outcome.refusal;
    } else {
      EXPECT_NE(outcome.refusal.find(expected->second), std::string::npos) << outcome.refusal;
    }
  }
  std::set<std::string> listed;
  for (const auto& [name, reason] : kRefused) listed.insert(name);
  EXPECT_EQ(refused, listed);
  EXPECT_EQ(compiled.size(), 13u);
  EXPECT_GT(nan_outputs, 0) << "NaN inputs give NaN outputs somewhere (defaults of NaN)";
  EXPECT_EQ(compiled.size() + refused.size(), files.size());
}

TEST(CCode, DefaultWalkControllersCompileToCThatAgrees) {
  int count = 0;
  for (const auto& file : walk_controller_files()) {
    if (file.parent_path().filename() != "default") continue;
    SCOPED_TRACE(file.string());
    const Outcome outcome = check_file(file, "walk_" + file.stem().string());
    EXPECT_TRUE(outcome.compiled) << outcome.refusal;
    ++count;
  }
  EXPECT_GT(count, 0);
}

// What the shipped engines leave out: additive Mamdani with several outputs and blocks, every T-norm and
// S-norm, hedges, `any`, rule weights, shapes of every kind, an infinite vertex, locked ranges, lock-previous
// and a default; Takagi-Sugeno with the other norms, weighted sums, Linear terms and a disabled output.
const char* const kAdditive = R"(Engine: additive
InputVariable: a
  enabled: true
  range: -1.000 1.000
  lock-range: true
  term: low Ramp 0.5 -1.0
  term: mid Triangle -0.8 0.0 0.8
  term: high Trapezoid 0.0 0.5 0.9 1.0
  term: bump Gaussian 0.3 0.2
  term: bell Bell 0.0 0.5 2.0 0.9
  term: gp GaussianProduct -0.5 0.2 0.1 0.3
  term: up Ramp -0.2 0.6
InputVariable: b
  enabled: true
  range: 0.000 10.000
  lock-range: false
  term: small Sigmoid 3.0 -2.0
  term: big SShape 4.0 9.0
  term: pi PiShape 1.0 3.0 6.0 8.0
  term: flat Rectangle 2.0 5.0 0.8
  term: spike Spike 5.0 2.0
  term: wave Cosine 5.0 4.0
  term: shoulder Triangle -inf 0.0 4.0
  term: zs ZShape 2.0 7.0
  term: dif SigmoidDifference 2.0 3.0 3.0 6.0
  term: prod SigmoidProduct 2.0 3.0 -3.0 6.0
  term: cave Concave 5.0 7.0
  term: bin Binary 6.0 inf
OutputVariable: y
  enabled: true
  range: 0.000 1.000
  lock-range: true
  aggregation: UnboundedSum
  defuzzifier: Centroid 100
  default: 0.25
  lock-previous: true
  term: lo Triangle 0.0 0.2 0.4
  term: hi Trapezoid 0.5 0.7 0.9 1.0
  term: g Gaussian 0.5 0.1
OutputVariable: z
  enabled: true
  range: -5.000 5.000
  lock-range: false
  aggregation: UnboundedSum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: neg Ramp 0.0 -5.0
  term: pos Ramp 0.0 5.0
RuleBlock: first
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: AlgebraicProduct
  activation: General
  rule: if a is mid and b is small then y is lo
  rule: if a is very high or b is not big or b is somewhat pi then y is hi and z is pos
  rule: if a is any then z is neg with 0.3
  rule: if a is seldom bump and b is extremely flat and b is spike then y is g with 0.7
  rule: if a is bell then y is lo and z is neg
  rule: if a is gp or b is zs or b is dif or b is prod then y is g
  rule: if b is cave and a is up then z is pos
  rule: if b is bin then y is hi
RuleBlock: second
  enabled: true
  conjunction: EinsteinProduct
  disjunction: HamacherSum
  implication: AlgebraicProduct
  activation: General
  rule: if a is low and b is wave then y is hi
  rule: if a is high or b is shoulder then z is pos
  rule: if b is wave and b is small and a is mid then z is neg with 0.5
RuleBlock: third
  enabled: true
  conjunction: DrasticProduct
  disjunction: DrasticSum
  implication: AlgebraicProduct
  activation: General
  rule: if a is mid and b is pi then y is lo
  rule: if a is bump or b is spike then z is neg
)";

const char* const kSugeno = R"(Engine: sugeno
InputVariable: p
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: lo Triangle 0.0 0.0 0.6
  term: md Triangle 0.2 0.5 0.8
  term: hi Trapezoid 0.4 0.9 1.0 1.0
InputVariable: q
  enabled: true
  range: -2.000 2.000
  lock-range: true
  term: neg Ramp 0.0 -2.0
  term: pos Ramp 0.0 2.0
  term: zero Gaussian 0.0 0.5
OutputVariable: s
  enabled: true
  range: -10.000 10.000
  lock-range: true
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  lock-previous: false
  term: a Constant 1.5
  term: b Linear 2.0 -1.0 0.5
  term: c Constant -3.0
OutputVariable: t
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.5
  lock-previous: true
  term: a Constant 0.1
  term: b Constant 0.9
OutputVariable: off
  enabled: false
  range: 0.000 1.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.5
  lock-previous: false
  term: a Constant 0.1
RuleBlock: bounded
  enabled: true
  conjunction: BoundedDifference
  disjunction: BoundedSum
  implication: none
  activation: General
  rule: if p is lo and q is neg then s is a and t is a
  rule: if p is hi or q is pos then s is b and off is a
  rule: if p is md and q is zero and q is pos then t is b with 0.6
RuleBlock: nilpotent
  enabled: true
  conjunction: NilpotentMinimum
  disjunction: NilpotentMaximum
  implication: none
  activation: General
  rule: if p is md and q is not zero then s is c
  rule: if p is very hi or q is neg then t is a
RuleBlock: hamacher
  enabled: true
  conjunction: HamacherProduct
  disjunction: NormalizedSum
  implication: none
  activation: General
  rule: if p is lo and q is pos then s is b
  rule: if p is md or q is neg or q is zero then t is b
RuleBlock: sums
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: EinsteinSum
  implication: none
  activation: General
  rule: if p is hi and q is zero then s is very a
  rule: if p is lo or q is zero then t is somewhat b and s is not c
RuleBlock: unbounded
  enabled: true
  conjunction: Minimum
  disjunction: UnboundedSum
  implication: none
  activation: General
  rule: if p is md or q is pos then s is a
  rule: if p is any then t is a with 0.2
  rule: if p is lo or q is pos or q is neg then s is c
RuleBlock: algebraic
  enabled: true
  conjunction: Minimum
  disjunction: AlgebraicSum
  implication: none
  activation: General
  rule: if p is md or q is pos then t is b
)";

// Function consequents with every operator and function of fuzzylite's formulas, x (the conclusion's degree),
// the inputs, and an output computed earlier in the same evaluation (w reads u).
const char* const kFormulas = R"(Engine: formulas
InputVariable: p
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: lo Triangle 0.0 0.0 0.6
  term: md Triangle 0.2 0.5 0.8
  term: hi Trapezoid 0.4 0.9 1.0 1.0
InputVariable: q
  enabled: true
  range: -2.000 2.000
  lock-range: false
  term: neg Ramp 0.0 -2.0
  term: pos Ramp 0.0 2.0
OutputVariable: u
  enabled: true
  range: -100.000 100.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  lock-previous: true
  term: f1 Function sin(p) * cos(q) + p ^ 2 ^ 0.5 - q / (1 + p) % 0.7 - ~q
  term: f2 Function max(x, p) - min(q, 0.3) + atan2(q, p + 0.1) + exp(~p) * log1p(p) + sqrt(p) + abs(q) + fabs(q) + floor(q * 3) + ceil(p * 2) + round(q)
  term: f3 Function gt(p, 0.5) + ge(q, 0) + lt(p, q) + le(p, 0.2) + eq(round(q), 1) + neq(p, q) + (gt(p, 0.3) and lt(q, 1)) + (gt(p, 0.9) or !lt(q, 0)) + ~q + tanh(q) + sinh(p) + cosh(p) + asinh(q) + atan(q) + asin(p) + acos(p) + tan(p) + log10(p + 1) + pow(p, 1.5) + fmod(q, 0.3) + acosh(p + 1) + atanh(p * 0.9) + log(p + 1)
OutputVariable: w
  enabled: true
  range: -100.000 100.000
  lock-range: true
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: 0.0
  lock-previous: false
  term: g1 Function u * 0.5 + x
  term: g2 Constant 1.0
RuleBlock: formulas
  enabled: true
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: none
  activation: General
  rule: if p is lo then u is f1 and w is g1
  rule: if p is md and q is pos then u is f2 and w is g2
  rule: if p is hi or q is neg then u is f3 and w is g1
)";

TEST(CCode, EnginesWithEveryFeatureOfTheSliceCompileToCThatAgrees) {
  for (const auto& [name, text] :
       {std::pair{"additive", kAdditive}, std::pair{"sugeno", kSugeno}, std::pair{"formulas", kFormulas}}) {
    SCOPED_TRACE(name);
    const auto path = scratch_dir() / (std::string(name) + ".fll");
    ASSERT_EQ(io::write_file_atomically(path, text), "");
    auto engine = fuzzy::read_controller_file(path);
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
    auto controller = fuzzy::Controller::build(*engine);
    ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
    EXPECT_TRUE(controller->uses_fast_path());
    EXPECT_EQ(controller->uses_sugeno_path(), std::string(name) != "additive");
    const Outcome outcome = check_file(path, std::string("synthetic_") + name);
    EXPECT_TRUE(outcome.compiled) << outcome.refusal;
  }
}

TEST(CCode, FloatInputsAndOutputsAreTheDoubleResultsRounded) {
  for (const auto& file :
       {fuzzylite_examples() / "takagi-sugeno/octave/heart_disease_risk.fll",
        fuzzylite_examples() / "takagi-sugeno/ObstacleAvoidance.fll",
        std::filesystem::path(FUZZYGAIT_SOURCE_DIR) / "data/controllers/default/knee_lift.fll",
        std::filesystem::path(FUZZYGAIT_SOURCE_DIR) / "data/controllers/default/style.fll"}) {
    SCOPED_TRACE(file.string());
    const Outcome outcome = check_file(file, "float_" + file.stem().string(), true);
    EXPECT_TRUE(outcome.compiled) << outcome.refusal;
  }
}

TEST(CCode, RefusesAPrefixThatIsNotACIdentifier) {
  auto engine =
      fuzzy::read_controller_file(fuzzylite_examples() / "takagi-sugeno/octave/linear_tip_calculator.fll");
  ASSERT_TRUE(engine.ok());
  fuzzy::CCodeOptions options;
  options.prefix = "9lives";
  auto code = fuzzy::write_c(*engine, options, "tip.fll");
  ASSERT_FALSE(code.ok());
  EXPECT_EQ(to_string(code.errors()), "tip.fll: the prefix `9lives` is not a C identifier\n");
}

TEST(CCode, CommandWritesSourceAndHeaderThatBuildWithTheCounts) {
  const auto dir = scratch_dir() / "c_cli";
  std::filesystem::create_directories(dir);
  const auto fll = fuzzylite_examples() / "takagi-sugeno/octave/linear_tip_calculator.fll";
  const auto result = run_cli("fuzzy compile " + fll.string() + " --out " + (dir / "tip.c").string() +
                              " --header " + (dir / "tip.h").string() + " --prefix tip");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string header = read_text(dir / "tip.h");
  EXPECT_NE(header.find("#define tip_INPUT_COUNT 2\n"), std::string::npos) << header;
  EXPECT_NE(header.find("#define tip_OUTPUT_COUNT 1\n"), std::string::npos) << header;
  EXPECT_NE(header.find(" *   0: FoodQuality [1.0, 10.0]\n"), std::string::npos) << header;
  EXPECT_NE(header.find("void tip_evaluate(const double* inputs, double* outputs);"), std::string::npos)
      << header;
  EXPECT_NE(read_text(dir / "tip.c").find("#include \"tip.h\"\n"), std::string::npos);
  ASSERT_EQ(io::write_file_atomically(
                dir / "main.c",
                "#include <stdio.h>\n#include \"tip.h\"\n"
                "int main(void) {\n  double in[tip_INPUT_COUNT] = {5.0, 5.0}, out[tip_OUTPUT_COUNT];\n"
                "  tip_evaluate(in, out);\n  printf(\"%.17g\\n\", out[0]);\n  return 0;\n}\n"),
            "");
  const auto built =
      run_command(std::string(kCompiler) + " -I" + dir.string() + " " + (dir / "tip.c").string() + " " +
                  (dir / "main.c").string() + " -lm -o " + (dir / "tip").string());
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const auto ran = run_command((dir / "tip").string());
  ASSERT_EQ(ran.exit_code, 0);
  auto engine = fuzzy::read_controller_file(fll);
  ASSERT_TRUE(engine.ok());
  auto controller = fuzzy::Controller::build(*engine);
  ASSERT_TRUE(controller.ok());
  auto ws = controller->make_workspace();
  const std::vector<double> in = {5.0, 5.0};
  std::vector<double> out = {fuzzy::kNaN};
  controller->evaluate(in, out, ws);
  EXPECT_EQ(ran.out, text_of(out[0]) + "\n");
}

TEST(CCode, CommandRefusesBadArgumentsAndEnginesOutsideTheSlice) {
  const auto dir = scratch_dir() / "c_cli_bad";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "x.c").string();
  const auto missing = run_cli("fuzzy compile " + (dir / "missing.fll").string() + " --out " + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.fll: no such file"), std::string::npos) << missing.err;
  const auto unknown =
      run_cli("fuzzy compile " + (fuzzylite_examples() / "takagi-sugeno/approximation.fll").string() +
              " --out " + out + " --fast");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--fast"), std::string::npos) << unknown.err;
  const auto no_out =
      run_cli("fuzzy compile " + (fuzzylite_examples() / "takagi-sugeno/approximation.fll").string());
  EXPECT_EQ(no_out.exit_code, 2);
  const auto mamdani = fuzzylite_examples() / "mamdani/SimpleDimmer.fll";
  const auto refused = run_cli("fuzzy compile " + mamdani.string() + " --out " + out);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(
      refused.err.find(mamdani.string() + ": cannot compile to C: output Power is defuzzified by Centroid"),
      std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written for a refused engine";
  const auto prefix =
      run_cli("fuzzy compile " + (fuzzylite_examples() / "takagi-sugeno/approximation.fll").string() +
              " --out " + out + " --prefix 'a-b'");
  EXPECT_EQ(prefix.exit_code, 1);
  EXPECT_NE(prefix.err.find("the prefix `a-b` is not a C identifier"), std::string::npos) << prefix.err;
}

}  // namespace
}  // namespace fuzzygait::testing
