#pragma once
// The Gram matrix of the least-squares design, the largest cost of an epoch (Mackey-Glass: 500 x 80).
#include <cstddef>

namespace fuzzygait::learn {

// gram (columns x columns, row-major; only j <= i is written) += sum over the rows of row^T row.
// rows: count x columns, row-major. Uses AVX-512 or AVX2 where the processor has them; the sums are formed in the
// same order either way, so the result is the same bits on every machine.
void add_gram(const double* rows, std::size_t count, std::size_t columns, double* gram) noexcept;

}  // namespace fuzzygait::learn
