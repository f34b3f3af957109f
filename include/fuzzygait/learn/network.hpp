#pragma once
// The fuzzy neural network view of a Takagi-Sugeno or additive-Mamdani controller (Jang 1993, ANFIS):
//   layer 1  memberships mu of each input term (shapes in membership.hpp),
//   layer 2  rule firing strengths W_i = weight_i * product of the memberships the rule names,
//   layer 3  W_i A_k(i) / sum_j W_j A_k(j), A the area of the rule's output term (1 for Takagi-Sugeno),
//   layer 4  the rule's consequent f_k(x): a constant or p . x + r (first-order Takagi-Sugeno), for
//            additive Mamdani the centroid of the output term,
//   layer 5  the sum, y = sum_i W_i A_k f_k(x) / sum_i W_i A_k.
// Its parameter vector holds first the input-term shapes (the premise), then the consequents, in which
// y is linear. Description -> build -> immutable structure; only the parameter values change.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/learn/membership.hpp"

namespace fuzzygait::learn {

struct TermDescription {
  TermType type = TermType::Bell;  // learned when is_learnable(), else a fixed term (is_fixed_shape())
  std::vector<double> parameters;  // fuzzylite order
  double height = 1.0;             // fixed: training changes the shape, not the height
};

struct InputDescription {
  double minimum = 0.0;  // the variable's range: learned terms keep their position inside it
  double maximum = 1.0;
  std::vector<TermDescription> terms;
  bool lock_range = false;  // clamp the input into the range first, as fuzzylite's lock-range does
};

enum class ConsequentKind { Constant, Linear };

struct ConsequentDescription {
  ConsequentKind kind = ConsequentKind::Linear;
  std::vector<double> coefficients;  // Constant: {value}; Linear: one per input, then the constant
  double area = 1.0;  // additive Mamdani: the output term's area; Takagi-Sugeno: 1
  // A Constant consequent stays within these (an additive-Mamdani centroid: where its term still fits
  // inside the output range, so that its area stays what it was).
  double lowest = -std::numeric_limits<double>::infinity();
  double highest = std::numeric_limits<double>::infinity();
};

constexpr int kAnyTerm = -1;  // a rule that does not name an input

struct RuleDescription {
  std::vector<int> antecedent;  // per input, the index of its term, or kAnyTerm
  std::size_t consequent = 0;   // index into NetworkDescription::consequents
  double weight = 1.0;
};

struct NetworkDescription {
  std::vector<InputDescription> inputs;
  std::vector<ConsequentDescription> consequents;
  std::vector<RuleDescription> rules;
  // fuzzylite 6 triggers a rule only when its activation degree is at least 1e-6 (its machine epsilon);
  // the network does the same, so the trained controller evaluates to the same outputs there.
  double activation_threshold = 1e-6;
  double default_output = std::numeric_limits<double>::quiet_NaN();  // when no rule fires
};

// Where training may move an input term's position (see Network::set_term_bounds()).
enum class TermBounds { Range, Free };

class Network {
 public:
  // Scratch for one evaluation, made once by make_workspace() and reused.
  struct Workspace {
    std::vector<double> membership;           // per term
    std::vector<double> membership_gradient;  // per premise parameter
    std::vector<double> strength;             // per rule, W_i A_k(i)
    std::vector<double> consequent_value;     // per consequent, f_k(x)
    std::vector<double> output_by_membership; // per term, dy/dmu
  };

  static Result<Network> build(const NetworkDescription& description);
  // The description with the current parameter values (structure unchanged).
  NetworkDescription describe() const;

  std::size_t input_count() const { return input_count_; }
  std::size_t term_count() const { return term_shape_.size(); }
  std::size_t rule_count() const { return rule_consequent_.size(); }
  std::size_t consequent_count() const { return consequent_offset_.size() - 1; }
  std::size_t premise_parameter_count() const { return premise_count_; }
  std::size_t consequent_parameter_count() const { return parameters_.size() - premise_count_; }
  std::span<const double> parameters() const { return parameters_; }
  std::span<const double> premise_parameters() const { return {parameters_.data(), premise_count_}; }
  std::span<const double> consequent_parameters() const {
    return std::span<const double>(parameters_).subspan(premise_count_);
  }
  // Sets every parameter, then moves the premise onto the readable set (see constrain_premise()).
  void set_parameters(std::span<const double> values);
  // Sets the consequents, Constant ones clamped to their bounds.
  void set_consequent_parameters(std::span<const double> values);

  Workspace make_workspace() const;

  // The output for one input vector (input_count() values).
  double evaluate(std::span<const double> x, Workspace& ws) const noexcept;
  // The regressors of the consequent parameters at x: y = row . consequent_parameters(). Returns false
  // when no rule fires (the row is then all zero and y is default_output).
  bool regressors(std::span<const double> x, std::span<double> row, Workspace& ws) const noexcept;
  // Adds scale * dy/dparameter at x to gradient (parameters().size() values) and returns y.
  double add_gradient(std::span<const double> x, double scale, std::span<double> gradient,
                      Workspace& ws) const noexcept;

  // The same in stages: fuzzify() writes the memberships (term_count()) and, unless membership_gradient is
  // empty, their gradients (premise_parameter_count()); the *_from() calls take them instead of computing
  // them. This per-sample form is the reference that training's all-rows form (src/learn/batch.hpp) is
  // tested against.
  void fuzzify(std::span<const double> x, std::span<double> membership,
               std::span<double> membership_gradient) const noexcept;
  bool regressors_from(std::span<const double> x, std::span<const double> membership, std::span<double> row,
                       Workspace& ws) const noexcept;
  double add_gradient_from(std::span<const double> x, std::span<const double> membership,
                           std::span<const double> membership_gradient, double scale, std::span<double> gradient,
                           Workspace& ws) const noexcept;

  // Keeps the controller readable after a gradient step: per input the learned terms keep the order of
  // their positions (centre, mean, peak) that they had when built (fixed terms do not move), positions stay inside the range, widths,
  // standard deviations and slopes stay positive, vertices stay ordered.
  void constrain_premise() noexcept;
  // Whether the positions are held inside the range (the default, DESIGN.md's readable set) or may move
  // past it, as MATLAB's anfis lets them: a shoulder term pushed beyond the edge still says what its name
  // says there, and Jang's published results need that freedom. Order, widths and slopes are kept either way.
  void set_term_bounds(TermBounds bounds) noexcept { term_bounds_ = bounds; }
  TermBounds term_bounds() const noexcept { return term_bounds_; }

  double default_output() const { return default_output_; }

 private:
  friend class BatchEvaluation;  // training's all-rows-at-once form of the same layers (src/learn/batch.cpp)

  double strengths(std::span<const double> membership, Workspace& ws) const noexcept;
  void consequent_values(std::span<const double> x, Workspace& ws) const noexcept;
  void constrain_term(std::size_t term) noexcept;

  std::size_t input_count_ = 0;
  std::size_t premise_count_ = 0;
  double activation_threshold_ = 1e-6;
  TermBounds term_bounds_ = TermBounds::Range;
  double default_output_ = 0.0;
  std::vector<double> parameters_;
  // per input
  std::vector<double> input_minimum_, input_maximum_;
  std::vector<char> input_lock_range_;
  std::vector<std::size_t> input_term_begin_;  // input_count_ + 1 entries; terms of input j are contiguous
  std::vector<std::size_t> input_term_order_;  // per input, its terms sorted by their initial position
  // per term
  std::vector<TermType> term_shape_;
  std::vector<double> term_height_;
  std::vector<std::size_t> term_parameter_count_;
  std::vector<std::size_t> term_offset_;  // into parameters_
  std::vector<std::size_t> term_input_;
  // per rule (antecedent: rule_count x input_count, a term index or kAnyTerm)
  std::vector<int> rule_antecedent_;
  std::vector<double> rule_weight_;
  std::vector<std::size_t> rule_consequent_;
  // per consequent (consequent_offset_ is relative to premise_count_, with one entry past the end)
  std::vector<ConsequentKind> consequent_kind_;
  std::vector<double> consequent_area_;
  std::vector<double> consequent_lowest_, consequent_highest_;
  std::vector<std::size_t> consequent_offset_;
};

// The position of a term on its input's axis, by which learned terms keep their order.
double term_position(TermType type, const double* parameters);

}  // namespace fuzzygait::learn
