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
Outcome check_file(const std::filesystem::path& path, const std::string& tag, bool single_precision = false,
                   bool exact = false) {
  auto engine = fuzzy::read_controller_file(path);
  EXPECT_TRUE(engine.ok()) << to_string(engine.errors());
  if (!engine.ok()) return {};
  fuzzy::CCodeOptions options;
  options.prefix = "t";
  options.single_precision = single_precision;
  options.exact = exact;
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

  auto controller = fuzzy::Controller::build(*engine, fuzzy::BuildOptions{exact});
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

// Every engine fuzzylite ships compiles: the flat paths' closed forms, and the general path (sampled min/max
// Mamdani with every integral defuzzifier, Tsukamoto, Discrete terms, rules that read outputs).
TEST(CCode, EveryShippedExampleCompilesToCThatAgrees) {
  const auto files = example_files(".fll");
  ASSERT_EQ(files.size(), 31u) << "fuzzylite's examples at " << fuzzylite_examples();
  int nan_outputs = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(relative_name(file));
    const Outcome outcome = check_file(file, example_name(file));
    EXPECT_TRUE(outcome.compiled) << outcome.refusal;
    nan_outputs += outcome.nan_outputs;
  }
  EXPECT_GT(nan_outputs, 0) << "NaN inputs give NaN outputs somewhere (defaults of NaN)";
}

// --exact: the exact min/max centroid and the exact additive sums, as `fuzzy eval --exact` computes them, on
// every shipped engine and the synthetic general one.
TEST(CCode, ExactControllersCompileToCThatAgrees) {
  int minmax = 0;
  for (const auto& file : example_files(".fll")) {
    SCOPED_TRACE(relative_name(file));
    auto engine = fuzzy::read_controller_file(file);
    ASSERT_TRUE(engine.ok());
    auto controller = fuzzy::Controller::build(*engine, fuzzy::BuildOptions{true});
    ASSERT_TRUE(controller.ok());
    for (std::size_t o = 0; o < engine->outputs.size(); ++o)
      minmax += controller->output_method(o) == fuzzy::OutputMethod::ExactMinMax;
    const Outcome outcome = check_file(file, "exact_" + example_name(file), false, true);
    EXPECT_TRUE(outcome.compiled) << outcome.refusal;
  }
  EXPECT_GE(minmax, 5) << "outputs with the exact min/max centroid among the shipped engines";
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

// The general path: nested antecedents with hedges, consequent hedges, every implication, aggregation and
// integral defuzzifier, Discrete terms, Tsukamoto, shapes under a weighted average, a rule that reads an
// output in a later block, weights, a disabled output, lock-previous.
const char* const kGeneral = R"(Engine: general
InputVariable: p
  range: 0.000 1.000
  lock-range: true
  term: lo Discrete 0.0 1.0 0.3 0.8 0.6 0.0
  term: md Bell 0.5 0.2 2.0
  term: hi SShape 0.4 1.0
InputVariable: q
  range: -2.000 2.000
  term: neg ZShape -2.0 0.5
  term: pos Sigmoid 0.0 3.0
  term: mid PiShape -1.0 -0.2 0.2 1.0
OutputVariable: m
  range: 0.000 1.000
  aggregation: AlgebraicSum
  defuzzifier: Bisector 200
  default: nan
  lock-previous: true
  term: a Triangle 0.0 0.2 0.5
  term: b Discrete 0.3 0.0 0.6 1.0 0.9 0.0
  term: c Gaussian 0.8 0.1
OutputVariable: n
  range: -1.000 1.000
  aggregation: EinsteinSum
  defuzzifier: MeanOfMaximum 150
  default: 0.0
  term: a Trapezoid -1.0 -0.8 -0.3 0.0
  term: b Cosine 0.4 0.8
OutputVariable: k
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: SmallestOfMaximum 90
  default: nan
  term: a Triangle 0.0 0.3 0.7
  term: b Rectangle 0.5 0.9
OutputVariable: j
  range: 0.000 1.000
  aggregation: BoundedSum
  defuzzifier: LargestOfMaximum 80
  default: nan
  term: a Triangle 0.0 0.3 0.7
  term: b SigmoidDifference 0.4 20.0 20.0 0.8
OutputVariable: c
  range: 0.000 1.000
  aggregation: DrasticSum
  defuzzifier: Centroid 120
  default: nan
  term: a Triangle 0.0 0.3 0.7
  term: b GaussianProduct 0.6 0.1 0.7 0.1
OutputVariable: t
  range: 0.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage Tsukamoto
  default: nan
  term: up Ramp 0.0 10.0
  term: sig Sigmoid 5.0 1.5
  term: s SShape 2.0 8.0
  term: z ZShape 2.0 8.0
  term: cc Concave 4.0 6.0
  term: k Constant 3.0
OutputVariable: w
  range: 0.000 1.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.5
  term: tri Triangle 0.0 0.5 1.0
  term: lin Linear 0.3 -0.2 0.1
OutputVariable: off
  enabled: false
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: a Triangle 0.0 0.3 0.7
RuleBlock: first
  conjunction: EinsteinProduct
  disjunction: HamacherSum
  implication: AlgebraicProduct
  activation: General
  rule: if (p is lo or q is very neg) and q is not mid then m is a and n is somewhat b and t is up
  rule: if p is md and (q is pos or q is seldom mid) then m is very b and k is a and t is sig with 0.7
  rule: if p is extremely hi then m is c and j is b and c is b and t is s and off is a
  rule: if q is any then n is a and w is tri with 0.4
RuleBlock: second
  conjunction: HamacherProduct
  disjunction: NilpotentMaximum
  implication: Minimum
  activation: none
  rule: if p is hi or q is neg then k is b and j is a and c is a and t is z and w is lin
  rule: if m is b and q is pos then t is cc and n is b
  rule: if m is not c or off is a then t is k and c is b
RuleBlock: third
  conjunction: NilpotentMinimum
  disjunction: DrasticSum
  implication: BoundedDifference
  activation: General
  rule: if p is md or q is mid then j is b and k is b
RuleBlock: fourth
  conjunction: DrasticProduct
  disjunction: NormalizedSum
  implication: EinsteinProduct
  activation: General
  rule: if p is lo and q is mid then m is b and n is a
RuleBlock: fifth
  conjunction: Minimum
  disjunction: Maximum
  implication: HamacherProduct
  activation: General
  rule: if p is hi then k is a
RuleBlock: sixth
  conjunction: Minimum
  disjunction: Maximum
  implication: NilpotentMinimum
  activation: General
  rule: if q is pos then c is a
)";

TEST(CCode, EnginesWithEveryFeatureOfTheSliceCompileToCThatAgrees) {
  for (const auto& [name, text] : {std::pair{"additive", kAdditive}, std::pair{"sugeno", kSugeno},
                                   std::pair{"formulas", kFormulas}, std::pair{"general", kGeneral}}) {
    SCOPED_TRACE(name);
    const auto path = scratch_dir() / (std::string(name) + ".fll");
    ASSERT_EQ(io::write_file_atomically(path, text), "");
    auto engine = fuzzy::read_controller_file(path);
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
    auto controller = fuzzy::Controller::build(*engine);
    ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
    EXPECT_EQ(controller->uses_fast_path(), std::string(name) != "general");
    EXPECT_EQ(controller->uses_sugeno_path(), std::string(name) == "sugeno" || std::string(name) == "formulas");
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

// A program that reads every row, runs P_evaluate_rows over all of them twice (each row's outputs its own, NaN
// at first: the second pass reads the first's) and prints the second pass.
std::string rows_driver(std::size_t inputs, std::size_t outputs) {
  std::ostringstream c;
  c << "#include <math.h>\n#include <stdio.h>\n#include <stdlib.h>\n#include \"b.h\"\n"
    << "static double in[" << kRows * std::max<std::size_t>(inputs, 1) << "], out["
    << kRows * std::max<std::size_t>(outputs, 1) << "];\n"
    << "int main(void) {\n  char word[64];\n  size_t i, n = 0;\n"
    << "  while (n < " << kRows * inputs << " && scanf(\"%63s\", word) == 1) in[n++] = strtod(word, NULL);\n"
    << "  for (i = 0; i < " << kRows * outputs << "; ++i) out[i] = NAN;\n"
    << "  b_evaluate_rows(in, out, n / " << inputs << ");\n  b_evaluate_rows(in, out, n / " << inputs << ");\n"
    << "  for (i = 0; i < n / " << inputs << " * " << outputs << "; ++i) printf(\"%.17g\\n\", out[i]);\n"
    << "  return 0;\n}\n";
  return c.str();
}

// `fuzzy compile --batch`: P_evaluate_rows gives every row what P_evaluate gives it with its own outputs
// (lock-previous reads each row's own previous value), on each path the compiler writes.
TEST(CCode, BatchEvaluatesEveryRowWithItsOwnOutputs) {
  const auto dir = scratch_dir() / "c_batch";
  std::filesystem::create_directories(dir);
  ASSERT_EQ(io::write_file_atomically(dir / "sugeno.fll", kSugeno), "");
  for (const auto& file : {dir / "sugeno.fll", fuzzylite_examples() / "mamdani/SimpleDimmer.fll",
                           std::filesystem::path(FUZZYGAIT_SOURCE_DIR) / "data/controllers/default/knee_lift.fll"}) {
    SCOPED_TRACE(file.string());
    const auto compiled = run_cli("fuzzy compile " + file.string() + " --batch --out " + (dir / "b.c").string() +
                                  " --header " + (dir / "b.h").string());
    ASSERT_EQ(compiled.exit_code, 0) << compiled.err;
    auto engine = fuzzy::read_controller_file(file);
    ASSERT_TRUE(engine.ok());
    const std::size_t ni = engine->inputs.size(), no = engine->outputs.size();
    ASSERT_EQ(io::write_file_atomically(dir / "main.c", rows_driver(ni, no)), "");
    const auto built = run_command(std::string(kCompiler) + " -I" + dir.string() + " " + (dir / "b.c").string() + " " +
                                   (dir / "main.c").string() + " -lm -o " + (dir / "run").string());
    ASSERT_EQ(built.exit_code, 0) << built.err << built.out;
    const auto rows = input_rows(*engine, 7u);
    std::string in;
    for (const auto& row : rows)
      for (const double x : row) in += text_of(x) + "\n";
    ASSERT_EQ(io::write_file_atomically(dir / "in.txt", in), "");
    const auto ran = run_command((dir / "run").string() + " < " + (dir / "in.txt").string());
    ASSERT_EQ(ran.exit_code, 0) << ran.err;

    auto controller = fuzzy::Controller::build(*engine);
    ASSERT_TRUE(controller.ok());
    auto ws = controller->make_workspace();
    std::vector<std::vector<double>> outputs(rows.size(), std::vector<double>(no, fuzzy::kNaN));
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t r = 0; r < rows.size(); ++r) controller->evaluate(rows[r], outputs[r], ws);
    std::istringstream printed(ran.out);
    int differing = 0, finite = 0;
    for (const auto& row_outputs : outputs)
      for (const double e : row_outputs) {
        double c = fuzzy::kNaN;
        std::string word;
        ASSERT_TRUE(printed >> word) << "fewer outputs than rows";
        c = std::strtod(word.c_str(), nullptr);
        finite += std::isfinite(e);
        differing += !((std::isnan(e) && std::isnan(c)) || std::abs(e - c) <= 1e-12 * std::max(1.0, std::abs(e)));
      }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(finite, kRows / 2);
    const std::string header = read_text(dir / "b.h");
    EXPECT_NE(header.find("void b_evaluate_rows(const double* inputs, double* outputs, size_t rows);"),
              std::string::npos)
        << header;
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

// A min/max Mamdani engine whose rule block activates by `activation` (General compiles).
std::string with_activation(const std::string& activation) {
  return R"(Engine: refused
InputVariable: a
  range: 0 1
  term: lo Triangle 0 0 1
  term: hi Triangle 0 1 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: lo Triangle 0 0 1
  term: hi Triangle 0 1 1
RuleBlock: rules
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: )" + activation + R"(
  rule: if a is lo then y is lo
  rule: if a is hi then y is hi
)";
}

// What the general path does not write out is refused with its reason, nothing written.
TEST(CCode, RefusesWhatItCannotWriteOutWithTheReason) {
  const std::string sampled_function = R"(Engine: sampled
InputVariable: a
  range: 0 1
  term: lo Triangle 0 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  term: f Function x * a
RuleBlock: rules
  conjunction: Minimum
  implication: Minimum
  activation: General
  rule: if a is lo then y is f
)";
  const std::string input_function = R"(Engine: input
InputVariable: a
  range: 0 1
  term: f Function 1 - x
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: c Constant 1
RuleBlock: rules
  activation: General
  rule: if a is f then y is c
)";
  const std::pair<std::string, std::string> cases[] = {
      {with_activation("Proportional"), "rule block rules activates by Proportional"},
      {with_activation("First 1 0.0"), "rule block rules activates by First"},
      {sampled_function, "output y is sampled and has Function or Linear terms"},
      {input_function, "input a has the Function term f: only shapes of the input alone compile to C"},
  };
  for (const auto& [text, reason] : cases) {
    SCOPED_TRACE(reason);
    auto engine = fuzzy::read_fll(text, "refused.fll");
    ASSERT_TRUE(engine.ok()) << to_string(engine.errors());
    auto code = fuzzy::write_c(*engine, fuzzy::CCodeOptions{}, "refused.fll");
    ASSERT_FALSE(code.ok());
    EXPECT_NE(to_string(code.errors()).find("refused.fll: cannot compile to C: " + reason), std::string::npos)
        << to_string(code.errors());
  }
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
  const auto highest = dir / "highest.fll";
  ASSERT_EQ(io::write_file_atomically(highest, with_activation("Highest 1")), "");
  const auto refused = run_cli("fuzzy compile " + highest.string() + " --out " + out);
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find(highest.string() + ": cannot compile to C: rule block rules activates by Highest: only "
                             "General activation compiles to C"),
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
