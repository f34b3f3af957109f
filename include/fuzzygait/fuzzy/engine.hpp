#pragma once
// The editable description of a fuzzy engine: what an FLL file holds (fuzzylite 6 semantics, see
// ../shared/reference/fuzzylite_notes.md). Plain data, freely edited; Controller::build compiles it.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzygait::fuzzy {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class TermType {
  Bell, Binary, Concave, Constant, Cosine, Discrete, Function, Gaussian, GaussianProduct, Linear, PiShape,
  Ramp, Rectangle, SShape, Sigmoid, SigmoidDifference, SigmoidProduct, Spike, Trapezoid, Triangle, ZShape,
};

// A membership function. `parameters` holds the shape in FLL order without the height (Discrete: x0 y0 x1 y1
// ...; Linear: one coefficient per input variable, then the constant; Constant: the value; Function: none).
struct Term {
  std::string name;
  TermType type = TermType::Triangle;
  std::vector<double> parameters;
  double height = 1.0;   // scales the membership; Constant, Linear and Function terms have none
  std::string formula;   // Function terms only
  std::size_t line = 0;  // where it was read, for messages; 0 when made in code
};

enum class TNorm { None, Minimum, AlgebraicProduct, BoundedDifference, DrasticProduct, EinsteinProduct,
                   HamacherProduct, NilpotentMinimum };
enum class SNorm { None, Maximum, AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum, HamacherSum,
                   NilpotentMaximum, NormalizedSum, UnboundedSum };

enum class DefuzzifierType { None, Centroid, Bisector, MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum,
                             WeightedAverage, WeightedSum };
// How weighted defuzzifiers read a term: its value at the degree (Takagi-Sugeno) or its inverse (Tsukamoto).
enum class WeightedType { Automatic, TakagiSugeno, Tsukamoto };

struct Defuzzifier {
  DefuzzifierType type = DefuzzifierType::None;
  int resolution = 100;  // integral defuzzifiers: samples over the output range (fuzzylite 6 default)
  WeightedType weighted_type = WeightedType::Automatic;
  bool is_integral() const { return type >= DefuzzifierType::Centroid && type <= DefuzzifierType::LargestOfMaximum; }
  bool is_weighted() const { return type == DefuzzifierType::WeightedAverage || type == DefuzzifierType::WeightedSum; }
};

struct Variable {
  std::string name;
  std::string description;
  bool enabled = true;
  double minimum = -kInf;
  double maximum = kInf;
  bool lock_range = false;  // inputs: clamp the value into the range; outputs: clamp the result
  std::vector<Term> terms;
  std::size_t line = 0;

  std::optional<std::size_t> term_index(std::string_view term_name) const;
};

struct InputVariable : Variable {};

struct OutputVariable : Variable {
  SNorm aggregation = SNorm::None;
  Defuzzifier defuzzifier;
  double default_value = kNaN;  // the value when no rule fires
  bool lock_previous = false;   // when no rule fires, keep the previous (finite) value instead of the default
};

enum class Hedge { Any, Not, Seldom, Somewhat, Very, Extremely };

// `variable is [hedges] term`; the term is empty when the last hedge is `any`.
struct Proposition {
  std::string variable;
  std::vector<Hedge> hedges;  // in the order written; applied last to first
  std::string term;
  std::size_t column = 0;     // 1-based column of the variable in the rule line, for messages
};

// The antecedent in postfix order: propositions and the operators that combine the two values before them.
struct AntecedentToken {
  enum class Kind { Proposition, And, Or } kind = Kind::Proposition;
  Proposition proposition;  // when kind == Proposition
};

struct Rule {
  std::string text;  // as written after `rule:`
  std::vector<AntecedentToken> antecedent;
  std::vector<Proposition> consequent;  // `output is [hedges] term`, joined by `and`
  double weight = 1.0;
  std::size_t line = 0;
};

enum class ActivationType { None, General, First, Last, Highest, Lowest, Proportional, Threshold };
enum class Comparison { LessThan, LessThanOrEqualTo, EqualTo, NotEqualTo, GreaterThanOrEqualTo, GreaterThan };

struct Activation {
  ActivationType type = ActivationType::None;  // None behaves as General
  int number_of_rules = 1;                     // First, Last, Highest, Lowest
  double threshold = 0.0;                      // First, Last, Threshold
  Comparison comparison = Comparison::GreaterThanOrEqualTo;  // Threshold
};

struct RuleBlock {
  std::string name;
  std::string description;
  bool enabled = true;
  TNorm conjunction = TNorm::None;
  SNorm disjunction = SNorm::None;
  TNorm implication = TNorm::None;
  Activation activation;
  std::vector<Rule> rules;
  std::size_t line = 0;
};

struct Engine {
  std::string name;
  std::string description;
  std::vector<InputVariable> inputs;
  std::vector<OutputVariable> outputs;
  std::vector<RuleBlock> rule_blocks;

  std::optional<std::size_t> input_index(std::string_view variable_name) const;
  std::optional<std::size_t> output_index(std::string_view variable_name) const;
};

// FLL spellings of the enumerations, and their inverses (nullopt for an unknown name).
std::string_view to_string(TermType type);
std::string_view to_string(TNorm norm);
std::string_view to_string(SNorm norm);
std::string_view to_string(DefuzzifierType type);
std::string_view to_string(WeightedType type);
std::string_view to_string(Hedge hedge);
std::string_view to_string(ActivationType type);
std::string_view to_string(Comparison comparison);  // "<", "<=", "==", "!=", ">=", ">"
std::optional<TermType> term_type_from_string(std::string_view name);
std::optional<TNorm> t_norm_from_string(std::string_view name);  // "none" -> TNorm::None
std::optional<SNorm> s_norm_from_string(std::string_view name);
std::optional<DefuzzifierType> defuzzifier_from_string(std::string_view name);
std::optional<WeightedType> weighted_type_from_string(std::string_view name);
std::optional<Hedge> hedge_from_string(std::string_view name);
std::optional<ActivationType> activation_from_string(std::string_view name);
std::optional<Comparison> comparison_from_string(std::string_view name);

// How many shape parameters a term type takes (Discrete: an even count of at least 2; Linear, Constant,
// Function: see Term). Returns nullopt for types whose count is variable.
std::optional<std::size_t> parameter_count(TermType type);

}  // namespace fuzzygait::fuzzy
