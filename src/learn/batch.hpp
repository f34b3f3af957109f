#pragma once
// The network over every row of a dataset at once, for hybrid training. Each quantity is stored as a
// column of samples (kLanes-padded, zero past the last row), so every layer is a loop over the samples that
// vectorizes, and each epoch computes the memberships, their gradients and the rule strengths once, for
// both the least-squares solve and the gradient step.
#include <cstddef>
#include <span>
#include <vector>

#include "fuzzygait/learn/dataset.hpp"
#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {

class BatchEvaluation {
 public:
  // For networks of the same structure as `network` (each call reads the parameters it is given). with_gradient: keep the memberships' gradients for the premise step.
  BatchEvaluation(const Network& network, const Dataset& data, bool with_gradient);

  // Layers 1-3 at the network's current input terms: memberships, normalized strengths, and per consequent
  // the share v_k of every row (the least-squares design row is v (x) z, z = [x, 1]).
  void fuzzify(const Network& network) noexcept;
  // Layers 4-5 at the network's current consequents, after fuzzify(): the output of every row (rows()
  // values; the network's default where no rule fires).
  void evaluate(const Network& network, std::span<double> outputs) noexcept;
  // Adds d/d(premise) of sum_r (target_r - output_r)^2 to gradient (premise_parameter_count() values),
  // with the outputs evaluate() gave at the same parameters. Needs with_gradient.
  void add_premise_gradient(const Network& network, std::span<const double> targets, std::span<const double> outputs,
                            std::span<double> gradient) noexcept;

  std::size_t rows() const { return rows_; }
  std::size_t stride() const { return stride_; }
  std::size_t consequent_count() const { return consequent_count_; }
  std::size_t component_count() const { return input_count_ + 1; }
  // Consequent k's share of every row; the columns of all consequents follow each other.
  const double* consequent_share(std::size_t k) const { return &consequent_share_[k * stride_]; }
  // Component a of z = [x, 1] for every row (a = input_count() is the constant 1).
  const double* component(std::size_t a) const { return &component_[a * stride_]; }
  bool fired(std::size_t row) const { return fired_[row] != 0; }
  // The consequent parameter c (in consequent_parameters() order, column_count() of them) multiplies
  // v_k z_a in the design row: its k and a.
  std::size_t column_count() const { return column_consequent_.size(); }
  std::size_t column_consequent(std::size_t c) const { return column_consequent_[c]; }
  std::size_t column_component(std::size_t c) const { return column_component_[c]; }

 private:
  void fuzzify_term(const Network& network, std::size_t term) noexcept;
  void strengths(const Network& network) noexcept;

  std::size_t rows_, stride_, input_count_, consequent_count_;
  bool with_gradient_;
  std::vector<double> component_;           // (inputs + 1) x stride: x_j, then 1
  std::vector<double> membership_;          // terms x stride
  std::vector<double> membership_gradient_; // premise parameters x stride
  std::vector<double> share_;               // rules x stride: W_i A_k / sum_j W_j A_k
  std::vector<double> total_;               // stride: sum of the rule strengths
  std::vector<double> consequent_share_;    // consequents x stride
  std::vector<double> consequent_value_;    // consequents x stride: f_k(x)
  std::vector<double> output_by_membership_;  // terms x stride: sum over the rules reading t of dy/dlog(W_i)
  std::vector<double> scratch_, scratch2_;  // stride each
  std::vector<char> fired_;
  std::vector<std::size_t> column_consequent_, column_component_;
};

}  // namespace fuzzygait::learn
