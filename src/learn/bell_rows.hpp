#pragma once
// The Bell term (fuzzylite: 1 / (1 + |(x - c) / w|^(2 s)), times its height) over a column of samples,
// with the gradient with respect to (c, w, s): the batch form of detail::bell_with_gradient, the power
// as exp(2 s log|u|) in lanes (lanes.hpp), so the cost per sample is a few vector instructions instead
// of a call to std::log and std::exp. Agrees with the scalar form within a few ulp.
#include <cstddef>

namespace fuzzygait::learn {

struct BellColumn {
  const double* parameters;  // centre, width, slope
  double height = 1.0;
  bool lock_range = false;  // clamp x into [minimum, maximum] first, as fuzzylite's lock-range does
  double minimum = 0.0, maximum = 0.0;
};

// mu[r] for r < rows from x[r]; with a gradient (3 columns of stride values: d/dc, d/dw, d/ds) also its
// entries. stride is a multiple of kLanes; the entries from rows to stride are set to zero.
void bell_rows(const BellColumn& term, const double* x, std::size_t rows, std::size_t stride, double* mu,
               double* gradient) noexcept;

}  // namespace fuzzygait::learn
