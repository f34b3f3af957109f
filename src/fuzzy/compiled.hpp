#pragma once
// The compiled form: flat arrays of term parameters, rule instructions and output tables, plus the layout
// of the workspace. Built by controller_build.cpp, read by controller_evaluate.cpp.
#include <cstdint>
#include <string>
#include <vector>

#include "expression.hpp"
#include "fast_path.hpp"
#include "sugeno_path.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::detail {

struct CompiledTerm {
  TermType type = TermType::Triangle;
  std::uint32_t first_parameter = 0;  // into ControllerData::parameters
  std::uint32_t parameter_count = 0;
  std::uint32_t program = 0;  // Function terms: into ControllerData::programs
  double height = 1.0;
};

struct CompiledInput {
  double minimum = 0.0, maximum = 0.0;
  bool lock_range = false;
  std::uint32_t first_term = 0;  // into ControllerData::terms and the workspace's input memberships
  std::uint32_t term_count = 0;
};

// One step of an antecedent program (postfix).
struct Step {
  enum class Kind : std::uint8_t { InputTerm, OutputTerm, One, Zero, Hedge, And, Or } kind = Kind::Zero;
  Hedge hedge = Hedge::Not;  // Kind::Hedge
  std::uint32_t index = 0;   // InputTerm: global input term; OutputTerm: output
  std::uint32_t term = 0;    // OutputTerm: the term within the output
};

struct Conclusion {
  std::uint32_t output = 0;
  std::uint32_t first_activated = 0;  // the output's first slot in the workspace's activated list
  std::uint32_t term = 0;  // within the output
  std::uint32_t first_hedge = 0, hedge_count = 0;  // into ControllerData::conclusion_hedges, in application order
  // Direct evaluation (ControllerData::direct): what a fired degree w adds to the output's two sums,
  // w * moment and w * area (additive: the term's first moment and area; Takagi-Sugeno constant: z and 1).
  double moment = 0.0, area = 0.0;
};

struct CompiledRule {
  // Most rules are a left-to-right chain of plain input propositions joined by one operator; those skip
  // the step machine: degree = mu[0] op mu[1] op ... over `operands` (global input term indices).
  enum class Form : std::uint8_t { Steps, Single, AndChain, OrChain } form = Form::Steps;
  std::uint32_t first_operand = 0, operand_count = 0;
  std::uint32_t first_step = 0, step_count = 0;
  std::uint32_t first_conclusion = 0, conclusion_count = 0;
  double weight = 1.0;
};

struct CompiledBlock {
  TNorm conjunction = TNorm::None;
  SNorm disjunction = SNorm::None;
  TNorm implication = TNorm::None;
  Activation activation;
  std::uint32_t first_rule = 0, rule_count = 0;
};

struct CompiledOutput {
  double minimum = 0.0, maximum = 0.0;
  double default_value = kNaN;
  bool enabled = true, lock_range = false, lock_previous = false;
  SNorm aggregation = SNorm::None;
  DefuzzifierType defuzzifier = DefuzzifierType::None;
  bool tsukamoto = false;  // weighted: invert monotonic terms (Automatic and Tsukamoto)
  OutputMethod method = OutputMethod::Weighted;
  std::uint32_t resolution = 0;
  std::uint32_t first_term = 0, term_count = 0;  // into ControllerData::terms
  std::uint32_t first_activated = 0, activated_capacity = 0;  // into the workspace's activated list
  std::uint32_t table = 0;      // Sampled: resolution x term_count memberships, term major
  std::uint32_t first_sum = 0;  // Sampled/ExactAdditive: per term, area and first moment (2 per term)
  bool has_dynamic_terms = false;  // Function or Linear terms: computed at evaluation, not tabled
  // Sampled: where each term's tabled membership is nonzero (begin, end per term), and the sample x's.
  // Every T-norm gives 0 for a zero membership and a degree in [0, 1], and every S-norm keeps a value
  // <= 1 against 0, so the samples outside a term's support can be skipped when all memberships are
  // within [0, 1] (NilpotentMaximum within 1e-6 of 1 aside, where fuzzylite's tolerance rounds up to 1).
  bool skip_zeros = false;
  std::uint32_t first_support = 0;
  std::uint32_t first_position = 0;
};

struct ControllerData {
  std::vector<std::string> input_names, output_names;
  std::vector<CompiledInput> inputs;
  std::vector<CompiledOutput> outputs;
  std::vector<CompiledTerm> terms;  // input terms first (global input term index = position), then outputs'
  std::vector<double> parameters;
  std::vector<expression::Program> programs;
  std::vector<Step> steps;
  std::vector<std::uint32_t> operands;
  std::vector<Conclusion> conclusions;
  std::vector<Hedge> conclusion_hedges;
  std::vector<CompiledRule> rules;
  std::vector<CompiledBlock> blocks;
  std::vector<double> tables;       // sampled output memberships
  std::vector<double> sums;         // additive outputs: area, first moment per term
  std::vector<std::uint32_t> supports;
  std::vector<double> positions;
  std::uint32_t input_term_count = 0;
  bool reads_outputs = false;  // a Function term reads output variables: keep their values in the slots
  // Every output is additive or a weighted average/sum of constants, every block General, and no rule reads
  // an output: then each fired conclusion adds straight into two sums per output, in firing order (the
  // order fuzzylite sums in), with no list of activated terms.
  bool direct = false;
  // The flat fast path (fast_path.hpp), when the engine qualifies and the build options allow it.
  bool fast = false;
  FastPlan fast_plan;
  // The flat Takagi-Sugeno path (sugeno_path.hpp), tried first; `fast` only when it does not qualify.
  bool sugeno = false;
  SugenoPlan sugeno_plan;
  // The fast path's engines for Controller::evaluate_rows (SugenoPlan::additive), when `fast`.
  SugenoPlan additive_plan;

  // Workspace layout, reals: [slots: x, inputs, outputs][input memberships][stack][rule degrees]
  // [activated degrees][aggregate samples][implied samples][direct sums]; indices: [activated terms][activated implication][counts][order]
  std::uint32_t slot_count = 0, stack_depth = 0, max_block_rules = 0, activated_total = 0, max_resolution = 0;
  std::uint32_t real_count() const {
    return slot_count + input_term_count + stack_depth + max_block_rules + activated_total + 2 * max_resolution +
           2 * static_cast<std::uint32_t>(outputs.size());
  }
  std::uint32_t index_count() const {
    return 2 * activated_total + static_cast<std::uint32_t>(outputs.size()) + max_block_rules;
  }
};

}  // namespace fuzzygait::fuzzy::detail
