// Register-blocked sums: two pairs against up to eight weight columns per pass over the samples, each
// sum kept in kLanes partial sums (the loop over the lanes vectorizes at every width and no reduction is
// reordered, so every path gives the same bits).
#include "gram.hpp"


namespace fuzzygait::learn {
namespace {

using lanes::Doubles;

// P pairs against W weight columns.
template <std::size_t P, std::size_t W>
[[gnu::always_inline]] inline void pair_block(const double* const* first, const double* const* second,
                                              const double* const* weight, std::size_t stride, double* out,
                                              std::size_t out_stride) noexcept {
  Doubles sum[P][W] = {};
  for (std::size_t r = 0; r < stride; r += kLanes) {
    Doubles product[P];
    for (std::size_t p = 0; p < P; ++p) {
      Doubles a, b;
      lanes::load(a, first[p] + r);
      lanes::load(b, second[p] + r);
      product[p] = a * b;
    }
    for (std::size_t s = 0; s < W; ++s) {
      Doubles w;
      lanes::load(w, weight[s] + r);
      for (std::size_t p = 0; p < P; ++p) sum[p][s] += product[p] * w;
    }
  }
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t s = 0; s < W; ++s) out[p * out_stride + s] = lanes::total(sum[p][s]);
}

template <std::size_t P>
[[gnu::always_inline]] inline void pair_row(const double* const* first, const double* const* second,
                                            const double* weight, std::size_t weight_count, std::size_t stride,
                                            double* out) noexcept {
  const double* columns[8];
  std::size_t s = 0;
  auto block = [&]<std::size_t W>() {
    for (std::size_t i = 0; i < W; ++i) columns[i] = weight + (s + i) * stride;
    pair_block<P, W>(first, second, columns, stride, out + s, weight_count);
    s += W;
  };
  while (s + 8 <= weight_count) block.template operator()<8>();
  if (s + 4 <= weight_count) block.template operator()<4>();
  if (s + 2 <= weight_count) block.template operator()<2>();
  if (s < weight_count) block.template operator()<1>();
}

[[gnu::always_inline]] inline void pair_sums_all(const double* const* first, const double* const* second,
                                                 std::size_t pair_count, const double* weight,
                                                 std::size_t weight_count, std::size_t stride, double* out) noexcept {
  std::size_t p = 0;
  for (; p + 2 <= pair_count; p += 2)
    pair_row<2>(first + p, second + p, weight, weight_count, stride, out + p * weight_count);
  if (p < pair_count) pair_row<1>(first + p, second + p, weight, weight_count, stride, out + p * weight_count);
}

[[gnu::always_inline]] inline double lane_dot_all(const double* a, const double* b, std::size_t stride) noexcept {
  Doubles sum = {};
  for (std::size_t r = 0; r < stride; r += kLanes) {
    Doubles x, y;
    lanes::load(x, a + r);
    lanes::load(y, b + r);
    sum += x * y;
  }
  return lanes::total(sum);
}

[[gnu::target("avx512f")]] void pair_sums_avx512(const double* const* first, const double* const* second,
                                                 std::size_t pair_count, const double* weight,
                                                 std::size_t weight_count, std::size_t stride, double* out) noexcept {
  pair_sums_all(first, second, pair_count, weight, weight_count, stride, out);
}

[[gnu::target("avx2")]] void pair_sums_avx2(const double* const* first, const double* const* second,
                                            std::size_t pair_count, const double* weight, std::size_t weight_count,
                                            std::size_t stride, double* out) noexcept {
  pair_sums_all(first, second, pair_count, weight, weight_count, stride, out);
}

[[gnu::target("avx512f")]] double lane_dot_avx512(const double* a, const double* b, std::size_t stride) noexcept {
  return lane_dot_all(a, b, stride);
}

[[gnu::target("avx2")]] double lane_dot_avx2(const double* a, const double* b, std::size_t stride) noexcept {
  return lane_dot_all(a, b, stride);
}

// Function-local: the processor is asked on first use, after the run time has initialized its model.
bool has_avx512() {
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
}

bool has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

}  // namespace

void pair_sums(const double* const* first, const double* const* second, std::size_t pair_count,
               const double* weight, std::size_t weight_count, std::size_t stride, double* out) noexcept {
  if (has_avx512()) pair_sums_avx512(first, second, pair_count, weight, weight_count, stride, out);
  else if (has_avx2()) pair_sums_avx2(first, second, pair_count, weight, weight_count, stride, out);
  else pair_sums_all(first, second, pair_count, weight, weight_count, stride, out);
}

double lane_dot(const double* a, const double* b, std::size_t stride) noexcept {
  if (has_avx512()) return lane_dot_avx512(a, b, stride);
  if (has_avx2()) return lane_dot_avx2(a, b, stride);
  return lane_dot_all(a, b, stride);
}

}  // namespace fuzzygait::learn
