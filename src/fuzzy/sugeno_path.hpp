#pragma once
// The flat Takagi-Sugeno path: engines whose every output is a weighted average or weighted sum of
// Constant, Linear or Function consequents, whose rules chain one operator over `input is [hedges] term`
// or `any` (fast_path.hpp's antecedents), with General activation. One
// evaluation is: each input's memberships once, every rule's gated degree in tight loops grouped by
// operator, norm and arity (the norm chosen once per group, not once per rule), then per output a flat
// sum over its conclusions.
#include <cstdint>
#include <span>
#include <vector>

#include "expression.hpp"
#include "fast_path.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::detail {

struct ControllerData;

struct SugenoPlan {
  static constexpr std::uint32_t kMaxDegrees = 512;  // rules' and hedged conclusions' degrees: on the stack
  static constexpr std::uint32_t kMaxSlots = 64;    // formula slots: x, inputs, outputs
  static constexpr std::uint32_t kMaxLinear = 64;   // distinct Linear consequents

  // How a run of consecutive rules combines its operands; the common norms written out.
  enum class Kernel : std::uint8_t { Single, AndMinimum, AndProduct, AndOther, OrMaximum, OrAlgebraicSum, OrOther };
  struct Run {
    Kernel kernel = Kernel::Single;
    TNorm conjunction = TNorm::None;
    SNorm disjunction = SNorm::None;
    std::uint32_t arity = 1;
    std::uint32_t first_rule = 0, rule_count = 0;
    std::uint32_t first_operand = 0;  // into antecedents.operands: `arity` per rule, rule after rule
    bool unit_weights = true;         // every weight 1: no product (which would change nothing)
  };
  enum class Consequent : std::uint8_t { Constant, Linear, Function };
  struct Output {
    double minimum = 0.0, maximum = 0.0, default_value = 0.0;
    bool enabled = true, lock_range = false, lock_previous = false, weighted_sum = false;
    // Only finite constants without hedges: every conclusion adds gate * z and gate without a branch
    // (an unfired rule's gate is 0 and adds exactly 0). Otherwise a fired test per conclusion.
    bool constants_only = true;
    std::uint32_t first_conclusion = 0, conclusion_count = 0;
    // The conclusions are those of rules first_rule, first_rule + 1, ... in turn (most engines): their
    // degrees are read in a row, without the rule indices.
    bool consecutive = false;
    std::uint32_t first_rule = 0;
    bool has_functions = false;  // some conclusion is a Function term
    bool hedged = false;         // some conclusion has consequent hedges (its own degree slot)
  };
  struct Linear {
    std::uint32_t first_coefficient = 0, coefficient_count = 0;  // per input, then the constant
  };

  FastPlan antecedents;  // terms, inputs, derived propositions, rules (operands, weights); no conclusions
  std::vector<Run> runs;
  std::vector<double> weights;  // per rule
  std::vector<Output> outputs;
  // Conclusions grouped by output, in rule order within each (the order fuzzylite sums in).
  std::vector<std::uint32_t> conclusion_rules;    // the rule's gated degree: fired or not
  std::vector<std::uint32_t> conclusion_degrees;  // the degree it adds with: the rule's, or a hedged one
  std::vector<Consequent> conclusion_kinds;
  std::vector<double> conclusion_values;        // Constant: z
  std::vector<std::uint32_t> conclusion_index;  // Linear: into linears; Function: into the programs
  // Rules with consequent hedges: fuzzylite modifies the rule's degree in place, conclusion after
  // conclusion, so each of their conclusions gets its own degree slot after the rules'.
  struct HedgedConclusion {
    std::uint32_t first_hedge = 0, hedge_count = 0;  // into hedges, in application order
    std::uint32_t slot = 0;
  };
  struct HedgedRule {
    std::uint32_t rule = 0;
    std::uint32_t first = 0, count = 0;  // into hedged_conclusions
  };
  std::vector<HedgedRule> hedged_rules;
  std::vector<HedgedConclusion> hedged_conclusions;
  std::vector<Hedge> hedges;
  std::vector<Linear> linears;
  std::vector<double> coefficients;
  std::uint32_t slot_count = 0;
  bool has_functions = false;  // keep the formula slots (x, inputs, outputs) up to date
  // For the evaluation over many rows (sugeno_rows.hpp): degree slots (rules', then hedged conclusions'),
  // the deepest stack of a Function consequent's program, and whether a row's results depend on its
  // previous outputs (lock-previous, a formula that reads an output variable).
  std::uint32_t degree_count = 0, program_depth = 0;
  bool reads_previous = false;
  // The additive fast path's engines in this form, for the evaluation over many rows: every conclusion a
  // finite moment (in conclusion_values) and area (conclusion_areas), summed one after another in rule
  // order as evaluate_fast sums them; an output's result is the moments' sum over the areas' (or the
  // moments' sum alone for a weighted sum).
  bool additive = false;
  std::vector<double> conclusion_areas;
  // Per conclusion, what the evaluation over rows reads, in one record: the rule's and the degree's slots, a
  // Linear consequent's coefficients (count 0: a constant z).
  struct RowTerm {
    std::uint32_t rule = 0, degree = 0;
    std::uint32_t first_coefficient = 0, coefficient_count = 0;
    double z = 0.0;
  };
  std::vector<RowTerm> row_terms;
};

// Fills `plan` and returns true when the compiled engine qualifies (see above).
bool make_sugeno_plan(const ControllerData& data, SugenoPlan& plan);

// The same plan for an engine on the additive fast path (SugenoPlan::additive), from its FastPlan.
void make_additive_plan(const FastPlan& fast, SugenoPlan& plan);

// One evaluation; sizes already checked by Controller::evaluate. `programs`: the Function terms'.
void evaluate_sugeno(const SugenoPlan& plan, std::span<const expression::Program> programs,
                     std::span<const double> inputs, std::span<double> outputs) noexcept;

}  // namespace fuzzygait::fuzzy::detail
