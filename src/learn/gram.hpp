#pragma once
// The sums over the samples that the least-squares solve needs, the largest cost of an epoch. The design
// matrix of the consequents is v (x) z row by row (v: the rules' normalized strengths summed per consequent,
// z = [x, 1]), so its Gram matrix needs only sum_r v_k v_l z_a z_b for every pair k <= l and a <= b:
// 136 x 15 sums for Mackey-Glass instead of the 80 x 81 / 2 entries of the full Gram matrix.
#include <cstddef>

#include "lanes.hpp"

namespace fuzzygait::learn {

// Columns hold one value per sample, `stride` of them (a multiple of kLanes, zero past the last row).
// For every pair k <= l of the `count` columns v (in the order (0,0), (0,1), ..., (0,count-1), (1,1), ...)
// and every weight column s: out[pair * weight_count + s] = sum_r v_k[r] v_l[r] weight_s[r]. Each sum is
// formed in kLanes partial sums in a fixed order, on AVX-512, AVX2 or SSE2 alike, so the result is the
// same bits on every x86-64.
void pair_sums(const double* v, std::size_t count, const double* weight, std::size_t weight_count,
               std::size_t stride, double* out) noexcept;

// sum_r a[r] * b[r] over `stride` values, in the same fixed order.
double lane_dot(const double* a, const double* b, std::size_t stride) noexcept;

}  // namespace fuzzygait::learn
