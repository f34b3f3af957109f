// The normal equations of the consequents from pair sums (see least_squares.hpp).
#include "least_squares.hpp"

#include "gram.hpp"

namespace fuzzygait::learn {
namespace {

// The index of the pair (i, j), i <= j < n, in the order (0,0), (0,1), ..., (0,n-1), (1,1), ...
std::size_t pair_index(std::size_t i, std::size_t j, std::size_t n) {
  return i * n - i * (i - 1) / 2 + (j - i);
}

std::size_t pair_count(std::size_t n) { return n * (n + 1) / 2; }

}  // namespace

LeastSquares::LeastSquares(const BatchEvaluation& batch, std::span<const double> targets)
    : targets_(targets),
      component_slot_(batch.component_count(), 0),
      component_targets_(batch.component_count() * batch.stride(), 0.0),
      gram_(static_cast<Eigen::Index>(batch.column_count()), static_cast<Eigen::Index>(batch.column_count())),
      rhs_(gram_.cols()),
      solution_(gram_.cols()),
      ldlt_(gram_.cols()),
      design_(static_cast<Eigen::Index>(batch.rows()), gram_.cols()) {
  const std::size_t stride = batch.stride();
  std::vector<char> used(batch.component_count(), 0);
  for (std::size_t c = 0; c < batch.column_count(); ++c) used[batch.column_component(c)] = 1;
  for (std::size_t a = 0; a < used.size(); ++a) {
    if (!used[a]) continue;
    component_slot_[a] = components_.size();
    components_.push_back(a);
  }
  const std::size_t m = components_.size();
  component_products_.assign(pair_count(m) * stride, 0.0);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a; b < m; ++b) {
      const double* za = batch.component(components_[a]);
      const double* zb = batch.component(components_[b]);
      double* product = &component_products_[pair_index(a, b, m) * stride];
      for (std::size_t r = 0; r < batch.rows(); ++r) product[r] = za[r] * zb[r];
    }
  for (std::size_t a = 0; a < batch.component_count(); ++a)
    for (std::size_t r = 0; r < batch.rows(); ++r)
      component_targets_[a * stride + r] = batch.component(a)[r] * targets[r];
  pair_sums_.assign(pair_count(batch.consequent_count()) * pair_count(m), 0.0);
}

// gram(c, d) = sum_r v_k v_l z_a z_b for the columns c = (k, a) and d = (l, b); rhs(c) = sum_r v_k z_a t.
void LeastSquares::assemble(const BatchEvaluation& batch) {
  const std::size_t consequents = batch.consequent_count();
  const std::size_t m = components_.size();
  const std::size_t products = pair_count(m);
  // The consequents' share columns are contiguous (batch.hpp).
  pair_sums(batch.consequent_share(0), consequents, component_products_.data(), products, batch.stride(),
            pair_sums_.data());
  const auto columns = static_cast<std::size_t>(gram_.cols());
  for (std::size_t c = 0; c < columns; ++c) {
    const std::size_t k = batch.column_consequent(c);
    const std::size_t a = component_slot_[batch.column_component(c)];
    for (std::size_t d = c; d < columns; ++d) {
      const std::size_t l = batch.column_consequent(d);
      const std::size_t b = component_slot_[batch.column_component(d)];
      const std::size_t pair = k <= l ? pair_index(k, l, consequents) : pair_index(l, k, consequents);
      const std::size_t product = a <= b ? pair_index(a, b, m) : pair_index(b, a, m);
      gram_(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(d)) = pair_sums_[pair * products + product];
    }
    rhs_(static_cast<Eigen::Index>(c)) = lane_dot(batch.consequent_share(k),
                                                  &component_targets_[batch.column_component(c) * batch.stride()],
                                                  batch.stride());
  }
}

void LeastSquares::solve_by_qr(const BatchEvaluation& batch) {
  for (std::size_t r = 0; r < batch.rows(); ++r)
    for (std::size_t c = 0; c < static_cast<std::size_t>(design_.cols()); ++c)
      design_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          batch.consequent_share(batch.column_consequent(c))[r] * batch.component(batch.column_component(c))[r];
  const Eigen::Map<const Eigen::VectorXd> t(targets_.data(), static_cast<Eigen::Index>(targets_.size()));
  solution_ = design_.colPivHouseholderQr().solve(t);
}

std::span<const double> LeastSquares::solve(const BatchEvaluation& batch) {
  assemble(batch);
  ldlt_.compute(gram_);
  bool good = ldlt_.info() == Eigen::Success && ldlt_.isPositive();
  if (good) {
    solution_ = ldlt_.solve(rhs_);
    good = solution_.allFinite() && ldlt_.rcond() > 1e-15;
  }
  if (!good) solve_by_qr(batch);
  return {solution_.data(), static_cast<std::size_t>(solution_.size())};
}

}  // namespace fuzzygait::learn
