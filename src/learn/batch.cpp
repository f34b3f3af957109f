// The network's layers over all rows at once (see batch.hpp). The arithmetic per row is the one of
// Network::add_gradient_from and regressors_from, in the same order where it matters for rounding
// (strength products, consequent values); sums over the rows go through lane_dot (gram.cpp).
#include "batch.hpp"

#include <algorithm>

#include "bell_rows.hpp"
#include "gram.hpp"

// The loops over the samples: compiled for AVX-512, AVX2 and plain x86-64, chosen at load time.
#define FUZZYGAIT_SAMPLE_LOOPS [[gnu::target_clones("avx512f", "avx2", "default")]]

namespace fuzzygait::learn {

BatchEvaluation::BatchEvaluation(const Network& network, const Dataset& data, bool with_gradient)
    : rows_(data.rows()),
      stride_(padded_rows(data.rows())),
      input_count_(network.input_count()),
      consequent_count_(network.consequent_count()),
      with_gradient_(with_gradient),
      component_((input_count_ + 1) * stride_, 0.0),
      membership_(network.term_count() * stride_, 0.0),
      membership_gradient_(with_gradient ? network.premise_parameter_count() * stride_ : 0, 0.0),
      share_(network.rule_count() * stride_, 0.0),
      total_(stride_, 0.0),
      consequent_share_(consequent_count_ * stride_, 0.0),
      consequent_value_(consequent_count_ * stride_, 0.0),
      output_by_membership_(with_gradient ? network.term_count() * stride_ : 0, 0.0),
      scratch_(stride_, 0.0),
      scratch2_(stride_, 0.0),
      fired_(stride_, 0) {
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t j = 0; j < input_count_; ++j) component_[j * stride_ + r] = data.inputs[r * input_count_ + j];
    component_[input_count_ * stride_ + r] = 1.0;
  }
  for (std::size_t k = 0; k < consequent_count_; ++k) {
    const bool linear = network.consequent_kind_[k] == ConsequentKind::Linear;
    for (std::size_t c = network.consequent_offset_[k]; c < network.consequent_offset_[k + 1]; ++c) {
      column_consequent_.push_back(k);
      column_component_.push_back(linear ? c - network.consequent_offset_[k] : input_count_);
    }
  }
}

void BatchEvaluation::fuzzify_term(const Network& net, std::size_t t) noexcept {
  const std::size_t j = net.term_input_[t];
  const double* x = component(j);
  const double* p = &net.parameters_[net.term_offset_[t]];
  const std::size_t count = net.term_parameter_count_[t];
  const TermType shape = net.term_shape_[t];
  const double height = net.term_height_[t];
  const bool lock = net.input_lock_range_[j] != 0;
  const double low = net.input_minimum_[j], high = net.input_maximum_[j];
  double* mu = &membership_[t * stride_];
  if (!is_learnable(shape)) {  // a fixed term: its gradient columns stay zero
    for (std::size_t r = 0; r < rows_; ++r)
      mu[r] = membership(shape, p, count, height, lock ? std::clamp(x[r], low, high) : x[r], nullptr);
    return;
  }
  double* g = with_gradient_ ? &membership_gradient_[net.term_offset_[t] * stride_] : nullptr;
  if (shape == TermType::Bell) {
    bell_rows({p, height, lock, low, high}, x, rows_, stride_, mu, g);
    return;
  }
  double local[4];
  for (std::size_t r = 0; r < rows_; ++r) {
    const double value = lock ? std::clamp(x[r], low, high) : x[r];
    mu[r] = membership(shape, p, count, height, value, g ? local : nullptr);
    if (g)
      for (std::size_t i = 0; i < count; ++i) g[i * stride_ + r] = local[i];
  }
}

// Layers 2 and 3: W_i A_k, their sum, the normalized shares and their sums per consequent.
FUZZYGAIT_SAMPLE_LOOPS void BatchEvaluation::strengths(const Network& net) noexcept {
  const std::size_t n = input_count_;
  std::fill(total_.begin(), total_.end(), 0.0);
  for (std::size_t i = 0; i < net.rule_count(); ++i) {
    double* w = &share_[i * stride_];
    std::fill(w, w + rows_, net.rule_weight_[i]);
    const int* antecedent = &net.rule_antecedent_[i * n];
    for (std::size_t j = 0; j < n; ++j) {
      if (antecedent[j] == kAnyTerm) continue;
      const double* mu = &membership_[static_cast<std::size_t>(antecedent[j]) * stride_];
      for (std::size_t r = 0; r < rows_; ++r) w[r] *= mu[r];
    }
    // fuzzylite 6 ignores a rule whose activation degree is below its epsilon.
    const double area = net.consequent_area_[net.rule_consequent_[i]];
    const double threshold = net.activation_threshold_;
    for (std::size_t r = 0; r < rows_; ++r) {
      w[r] = w[r] >= threshold ? w[r] * area : 0.0;
      total_[r] += w[r];
    }
  }
  for (std::size_t r = 0; r < rows_; ++r) fired_[r] = total_[r] > 0.0 ? 1 : 0;
  std::fill(consequent_share_.begin(), consequent_share_.end(), 0.0);
  for (std::size_t i = 0; i < net.rule_count(); ++i) {
    double* w = &share_[i * stride_];
    double* v = &consequent_share_[net.rule_consequent_[i] * stride_];
    for (std::size_t r = 0; r < rows_; ++r) {
      w[r] = total_[r] > 0.0 ? w[r] / total_[r] : 0.0;
      v[r] += w[r];
    }
  }
}

void BatchEvaluation::fuzzify(const Network& network) noexcept {
  for (std::size_t t = 0; t < network.term_count(); ++t) fuzzify_term(network, t);
  strengths(network);
}

FUZZYGAIT_SAMPLE_LOOPS void BatchEvaluation::evaluate(const Network& net, std::span<double> outputs) noexcept {
  for (std::size_t k = 0; k < consequent_count_; ++k) {
    const double* c = &net.parameters_[net.premise_count_ + net.consequent_offset_[k]];
    double* f = &consequent_value_[k * stride_];
    if (net.consequent_kind_[k] == ConsequentKind::Constant) {
      std::fill(f, f + rows_, c[0]);
      continue;
    }
    std::fill(f, f + rows_, 0.0);
    for (std::size_t j = 0; j < input_count_; ++j) {
      const double* x = component(j);
      for (std::size_t r = 0; r < rows_; ++r) f[r] += c[j] * x[r];
    }
    for (std::size_t r = 0; r < rows_; ++r) f[r] += c[input_count_];
  }
  double* y = scratch_.data();
  std::fill(y, y + rows_, 0.0);
  for (std::size_t i = 0; i < net.rule_count(); ++i) {
    const double* w = &share_[i * stride_];
    const double* f = &consequent_value_[net.rule_consequent_[i] * stride_];
    for (std::size_t r = 0; r < rows_; ++r) y[r] += w[r] * f[r];
  }
  for (std::size_t r = 0; r < rows_; ++r) outputs[r] = fired_[r] ? y[r] : net.default_output_;
}

FUZZYGAIT_SAMPLE_LOOPS void BatchEvaluation::add_premise_gradient(const Network& net, std::span<const double> targets,
                                           std::span<const double> outputs, std::span<double> gradient) noexcept {
  const std::size_t n = input_count_;
  // The rows where no rule fires add nothing: their output counts as 0 here (it may be NaN) and every
  // share is 0. Padding rows stay 0 throughout.
  double* error_scale = scratch_.data();
  double* fitted = scratch2_.data();
  for (std::size_t r = 0; r < rows_; ++r) {
    fitted[r] = fired_[r] ? outputs[r] : 0.0;
    error_scale[r] = fired_[r] ? -2.0 * (targets[r] - outputs[r]) : 0.0;
  }
  std::fill(output_by_membership_.begin(), output_by_membership_.end(), 0.0);
  for (std::size_t i = 0; i < net.rule_count(); ++i) {
    const double* w = &share_[i * stride_];
    const double* f = &consequent_value_[net.rule_consequent_[i] * stride_];
    const int* antecedent = &net.rule_antecedent_[i * n];
    // dy/dmu_t = (f_k - y) W_i / (total mu_t), summed over the rules that read t, divided by mu_t below.
    for (std::size_t j = 0; j < n; ++j) {
      if (antecedent[j] == kAnyTerm) continue;
      double* d = &output_by_membership_[static_cast<std::size_t>(antecedent[j]) * stride_];
      for (std::size_t r = 0; r < rows_; ++r) d[r] += (f[r] - fitted[r]) * w[r];
    }
  }
  for (std::size_t t = 0; t < net.term_count(); ++t) {
    if (!is_learnable(net.term_shape_[t])) continue;
    double* d = &output_by_membership_[t * stride_];
    const double* mu = &membership_[t * stride_];
    // No fired rule reads t where d is 0 (mu_t may be 0 there); elsewhere mu_t > 0.
    for (std::size_t r = 0; r < rows_; ++r) d[r] = d[r] != 0.0 ? error_scale[r] * d[r] / mu[r] : 0.0;
    const std::size_t offset = net.term_offset_[t];
    for (std::size_t p = 0; p < net.term_parameter_count_[t]; ++p)
      gradient[offset + p] += lane_dot(d, &membership_gradient_[(offset + p) * stride_], stride_);
  }
}

}  // namespace fuzzygait::learn
