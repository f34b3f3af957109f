#pragma once
// The sums over the samples that the least-squares solve needs, the largest cost of an epoch. The design
// matrix of the consequents is v (x) z row by row (v: the rules' normalized strengths summed per consequent,
// z = [x, 1]), so its Gram matrix needs only sum_r v_k v_l z_a z_b for every pair k <= l and a <= b:
// 136 x 15 sums for Mackey-Glass instead of the 80 x 81 / 2 entries of the full Gram matrix.
#include <cstddef>

#include "lanes.hpp"

namespace fuzzygait::learn {

// Columns are stored sample-contiguous with a stride that is a multiple of kLanes, zero past the last row.

// out[p * weight_count + s] = sum_r first[p][r] * second[p][r] * weight[s][r] for every pair p (first and
// second: arrays of pair_count column pointers) and every weight column s (weight: weight_count columns of
// `stride` values). Each sum is formed in kLanes partial sums in a fixed order, on AVX-512, AVX2 or plain
// code alike, so the result is the same bits on every x86-64.
void pair_sums(const double* const* first, const double* const* second, std::size_t pair_count,
               const double* weight, std::size_t weight_count, std::size_t stride, double* out) noexcept;

// sum_r a[r] * b[r] over `stride` values, in the same fixed order.
double lane_dot(const double* a, const double* b, std::size_t stride) noexcept;

}  // namespace fuzzygait::learn
