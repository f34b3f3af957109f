#pragma once
// The flat fast path: engines whose every rule is a chain of `input is [hedges] term` or `any` (one
// operator, left to right), whose conclusions carry no hedges, whose blocks activate generally and whose
// outputs are all additive Mamdani or weighted averages/sums of constants. Then one evaluation is: each
// input's term memberships into a small stack array, one flat loop over rules adding w * moment and
// w * area into two sums per output, one division per output. The general path's sums in its order;
// edge widths as reciprocals, so memberships agree within ulps.
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::detail {

struct ControllerData;

struct FastPlan {
  static constexpr std::uint32_t kMaxTerms = 64;    // input terms: memberships live on the stack
  static constexpr std::uint32_t kMaxOutputs = 4;  // outputs: sums and counts live on the stack

  // The shapes written out in fast_shapes.hpp (Triangle and Trapezoid with finite outer vertices, Ramp
  // with its direction known); Other goes through shape_membership.
  enum class Shape : std::uint8_t { Triangle, RampUp, RampDown, Trapezoid, Other };
  struct Term {
    TermType type = TermType::Triangle;
    Shape shape = Shape::Other;  // Ramp: its direction known at build time (start == end: Other)
    double p[4] = {0.0, 0.0, 0.0, 0.0};  // the shape parameters inline: no indirection
    std::uint32_t parameter_count = 0;
    double height = 1.0;
    // Triangle, Ramp, Trapezoid: the reciprocals of their edges' widths, so that evaluation multiplies
    // instead of divides (results within an ulp or two of the general path's quotients).
    double rise = 0.0, fall = 0.0;
  };
  struct Input {
    double minimum = 0.0, maximum = 0.0;
    bool lock_range = false;
    std::uint32_t first_term = 0, term_count = 0;
    std::uint32_t first_group = 0, group_count = 0;  // into groups
    bool columnar = false;  // by groups (some has several terms), else term by term
    // Every term a written-out shape with finite parameters, height and edge reciprocals: then its
    // membership of a number is a number (the selects only pick finite values).
    bool nan_free = false;
  };
  // Consecutive terms of one input with the same shape: evaluated by one loop over the columns below,
  // which the compiler vectorizes (the shapes are selects, not branches).
  struct Group {
    Shape shape = Shape::Other;
    bool unit_height = true;  // every height 1: no multiplication (which would change nothing)
    std::uint32_t first_term = 0, term_count = 0;
  };
  // The terms' parameters by column (structure of arrays), indexed by input term.
  struct Columns {
    std::vector<double> a, b, c, d, rise, fall, height;
  };
  enum class Op : std::uint8_t { Single, And, Or };
  struct Rule {
    Op op = Op::Single;
    TNorm conjunction = TNorm::None;
    SNorm disjunction = SNorm::None;
    double weight = 1.0;
    std::uint32_t first_operand = 0, operand_count = 0;
    std::uint32_t first_conclusion = 0, conclusion_count = 0;
    double moment = 0.0, area = 0.0;  // single_output: the rule's one conclusion, inline
  };
  // A hedged proposition (`very end`, `not ahead`) or `any`: a membership slot after the input terms,
  // the base term's membership (1 for `any`) with the hedges applied in fuzzylite's order.
  static constexpr std::uint32_t kNoBase = ~0u;
  struct Derived {
    std::uint32_t base = kNoBase;
    std::uint32_t first_hedge = 0, hedge_count = 0;
  };
  struct Conclusion {
    std::uint32_t output = 0;
    double moment = 0.0, area = 0.0;  // what a fired degree w adds: w * moment, w * area
  };
  struct Output {
    double minimum = 0.0, maximum = 0.0, default_value = 0.0;
    bool enabled = true, lock_range = false, lock_previous = false, weighted_sum = false;
  };

  std::vector<Term> terms;
  std::vector<Input> inputs;
  std::vector<Group> groups;
  Columns columns;
  std::vector<Rule> rules;
  std::vector<std::uint32_t> operands;  // membership slots: input terms, then derived ones
  std::vector<Derived> derived;
  std::vector<Hedge> hedges;
  std::vector<Conclusion> conclusions;
  std::vector<Output> outputs;
  // One output and one conclusion per rule (every walk controller): the two sums stay in registers
  // instead of going through memory on every rule.
  bool single_output = false;
};

// Fills `plan` and returns true when the compiled engine qualifies (see above); false leaves the general path.
bool make_fast_plan(const ControllerData& data, FastPlan& plan);

// The input stage and rule antecedents alone (terms, inputs, derived propositions, rules' operands, norms
// and weights; no conclusions, so any outputs): what the Takagi-Sugeno path (sugeno_path.hpp) builds on.
bool make_antecedent_plan(const ControllerData& data, FastPlan& plan);

// One evaluation; sizes already checked by Controller::evaluate.
void evaluate_fast(const FastPlan& plan, std::span<const double> inputs, std::span<double> outputs) noexcept;

}  // namespace fuzzygait::fuzzy::detail
