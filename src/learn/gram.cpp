// Register-blocked sums: for one consequent k, up to P partners l against up to W weight columns per
// pass over the samples. Each sum is kept as kLanes partial sums (sample r adds to partial sum r mod
// kLanes), a native vector's worth of them at a time, then added in a fixed order (lanes.hpp): no
// reduction is reordered, so AVX-512, AVX2 and SSE2 give the same bits.
#include "gram.hpp"

namespace fuzzygait::learn {
namespace {

template <std::size_t kBytes, std::size_t P, std::size_t W>
[[gnu::always_inline]] inline void pair_block(const double* first, const double* const* second,
                                              const double* const* weight, std::size_t stride, double* out,
                                              std::size_t out_stride) noexcept {
  using Native = lanes::Native<kBytes>;
  using Doubles = typename Native::Doubles;
  double partial[P][W][kLanes];
  for (std::size_t part = 0; part < Native::kParts; ++part) {
    Doubles sum[P][W] = {};
    for (std::size_t r = part * Native::kWidth; r < stride; r += kLanes) {
      Doubles a, product[P];
      lanes::load(a, first + r);
      for (std::size_t p = 0; p < P; ++p) {
        Doubles b;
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
      for (std::size_t s = 0; s < W; ++s) lanes::store(&partial[p][s][part * Native::kWidth], sum[p][s]);
  }
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t s = 0; s < W; ++s) out[p * out_stride + s] = lanes::total(partial[p][s]);
}

// The sums of the pairs (k, l) .. (k, l + P - 1) against every weight column, W columns at a time.
template <std::size_t kBytes, std::size_t P, std::size_t W>
[[gnu::always_inline]] inline void pair_group(const double* v, std::size_t k, std::size_t l, const double* weight,
                                              std::size_t weight_count, std::size_t stride, double* out) noexcept {
  const double* second[P];
  for (std::size_t p = 0; p < P; ++p) second[p] = v + (l + p) * stride;
  const double* columns[W];
  std::size_t s = 0;
  for (; s + W <= weight_count; s += W) {
    for (std::size_t i = 0; i < W; ++i) columns[i] = weight + (s + i) * stride;
    pair_block<kBytes, P, W>(v + k * stride, second, columns, stride, out + s, weight_count);
  }
  for (; s < weight_count; ++s) {
    columns[0] = weight + s * stride;
    pair_block<kBytes, P, 1>(v + k * stride, second, columns, stride, out + s, weight_count);
  }
}

template <std::size_t kBytes, std::size_t P, std::size_t W>
[[gnu::always_inline]] inline void pair_sums_all(const double* v, std::size_t count, const double* weight,
                                                 std::size_t weight_count, std::size_t stride, double* out) noexcept {
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t l = k;
    for (; l + P <= count; l += P, out += P * weight_count)
      pair_group<kBytes, P, W>(v, k, l, weight, weight_count, stride, out);
    for (; l < count; ++l, out += weight_count) pair_group<kBytes, 1, W>(v, k, l, weight, weight_count, stride, out);
  }
}

template <std::size_t kBytes>
[[gnu::always_inline]] inline double lane_dot_all(const double* a, const double* b, std::size_t stride) noexcept {
  using Native = lanes::Native<kBytes>;
  using Doubles = typename Native::Doubles;
  double partial[kLanes];
  for (std::size_t part = 0; part < Native::kParts; ++part) {
    Doubles sum = {};
    for (std::size_t r = part * Native::kWidth; r < stride; r += kLanes) {
      Doubles x, y;
      lanes::load(x, a + r);
      lanes::load(y, b + r);
      sum += x * y;
    }
    lanes::store(&partial[part * Native::kWidth], sum);
  }
  return lanes::total(partial);
}

// Tiles that keep the sums in registers: 32 vector registers on AVX-512, 16 on AVX2 and SSE2.
[[gnu::target("avx512f")]] void pair_sums_avx512(const double* v, std::size_t count, const double* weight,
                                                 std::size_t weight_count, std::size_t stride, double* out) noexcept {
  pair_sums_all<64, 4, 5>(v, count, weight, weight_count, stride, out);
}

[[gnu::target("avx2")]] void pair_sums_avx2(const double* v, std::size_t count, const double* weight,
                                            std::size_t weight_count, std::size_t stride, double* out) noexcept {
  pair_sums_all<32, 2, 5>(v, count, weight, weight_count, stride, out);
}

void pair_sums_sse2(const double* v, std::size_t count, const double* weight, std::size_t weight_count,
                    std::size_t stride, double* out) noexcept {
  pair_sums_all<16, 2, 5>(v, count, weight, weight_count, stride, out);
}

[[gnu::target("avx512f")]] double lane_dot_avx512(const double* a, const double* b, std::size_t stride) noexcept {
  return lane_dot_all<64>(a, b, stride);
}

[[gnu::target("avx2")]] double lane_dot_avx2(const double* a, const double* b, std::size_t stride) noexcept {
  return lane_dot_all<32>(a, b, stride);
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

void pair_sums(const double* v, std::size_t count, const double* weight, std::size_t weight_count,
               std::size_t stride, double* out) noexcept {
  if (has_avx512()) pair_sums_avx512(v, count, weight, weight_count, stride, out);
  else if (has_avx2()) pair_sums_avx2(v, count, weight, weight_count, stride, out);
  else pair_sums_sse2(v, count, weight, weight_count, stride, out);
}

double lane_dot(const double* a, const double* b, std::size_t stride) noexcept {
  if (has_avx512()) return lane_dot_avx512(a, b, stride);
  if (has_avx2()) return lane_dot_avx2(a, b, stride);
  return lane_dot_all<16>(a, b, stride);
}

}  // namespace fuzzygait::learn
