#pragma once
// The batch least-squares solve of the consequent parameters (the output is linear in them), with its
// buffers sized once. Normal equations with an LDLT factorization: the design row of a sample is v (x) z
// (batch.hpp), so the Gram matrix is assembled from sum_r v_k v_l z_a z_b over the pairs k <= l and
// a <= b (gram.cpp), several times cheaper than a QR of the design matrix (Mackey-Glass: 500 x 80), and
// its error is far below the fit's (Mackey-Glass ends at the same RMSEs as numpy's SVD-based lstsq, to 6
// digits). A degenerate Gram matrix (a consequent no sample reaches, fewer rows than columns) falls back
// to a rank-revealing QR of the design matrix.
#include <Eigen/Dense>
#include <cstddef>
#include <span>
#include <vector>

#include "batch.hpp"

namespace fuzzygait::learn {

class LeastSquares {
 public:
  // For the rows and structure of `batch`, with these targets (one per row; kept by reference).
  LeastSquares(const BatchEvaluation& batch, std::span<const double> targets);

  // The consequents that minimize the squared error, from the shares batch.fuzzify() left.
  std::span<const double> solve(const BatchEvaluation& batch);

 private:
  void assemble(const BatchEvaluation& batch);
  void solve_by_qr(const BatchEvaluation& batch);

  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  std::span<const double> targets_;
  std::vector<std::size_t> components_;        // the components of z that some consequent uses
  std::vector<std::size_t> component_slot_;    // per component of z, its index in components_
  std::vector<double> component_products_;     // per pair a <= b of components_, z_a z_b (stride each)
  std::vector<double> component_targets_;      // per component of z, z_a t (stride each)
  std::vector<double> pair_sums_;              // per pair k <= l of consequents, per component product
  Eigen::MatrixXd gram_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd solution_;
  Eigen::LDLT<Eigen::MatrixXd, Eigen::Upper> ldlt_;
  RowMatrix design_;  // filled only for the QR fallback
};

}  // namespace fuzzygait::learn
