// A register-blocked rank update: four rows at a time, each Gram entry loaded and stored once per block,
// the loop over j vectorized (no reduction is reordered, so every path gives the same bits).
#include "gram.hpp"

namespace fuzzygait::learn {
namespace {

[[gnu::always_inline]] inline void gram_block4(const double* a0, const double* a1, const double* a2, const double* a3,
                                               std::size_t columns, double* gram) noexcept {
  for (std::size_t i = 0; i < columns; ++i) {
    const double s0 = a0[i], s1 = a1[i], s2 = a2[i], s3 = a3[i];
    double* g = gram + i * columns;
    for (std::size_t j = 0; j <= i; ++j) g[j] += ((s0 * a0[j] + s1 * a1[j]) + s2 * a2[j]) + s3 * a3[j];
  }
}

[[gnu::always_inline]] inline void gram_block8(const double* a, std::size_t columns, double* gram) noexcept {
  const double *a0 = a, *a1 = a0 + columns, *a2 = a1 + columns, *a3 = a2 + columns;
  const double *a4 = a3 + columns, *a5 = a4 + columns, *a6 = a5 + columns, *a7 = a6 + columns;
  for (std::size_t i = 0; i < columns; ++i) {
    const double s0 = a0[i], s1 = a1[i], s2 = a2[i], s3 = a3[i], s4 = a4[i], s5 = a5[i], s6 = a6[i], s7 = a7[i];
    double* g = gram + i * columns;
    for (std::size_t j = 0; j <= i; ++j)
      g[j] += ((s0 * a0[j] + s1 * a1[j]) + (s2 * a2[j] + s3 * a3[j])) +
              ((s4 * a4[j] + s5 * a5[j]) + (s6 * a6[j] + s7 * a7[j]));
  }
}

[[gnu::always_inline]] inline void gram_row(const double* a, std::size_t columns, double* gram) noexcept {
  for (std::size_t i = 0; i < columns; ++i) {
    const double s = a[i];
    double* g = gram + i * columns;
    for (std::size_t j = 0; j <= i; ++j) g[j] += s * a[j];
  }
}

[[gnu::always_inline]] inline void gram_all(const double* rows, std::size_t count, std::size_t columns,
                                            double* gram) noexcept {
  std::size_t r = 0;
  for (; r + 8 <= count; r += 8) gram_block8(rows + r * columns, columns, gram);
  for (; r + 4 <= count; r += 4) {
    const double* a = rows + r * columns;
    gram_block4(a, a + columns, a + 2 * columns, a + 3 * columns, columns, gram);
  }
  for (; r < count; ++r) gram_row(rows + r * columns, columns, gram);
}

[[gnu::target("avx512f")]] void gram_avx512(const double* rows, std::size_t count, std::size_t columns,
                                            double* gram) noexcept {
  gram_all(rows, count, columns, gram);
}

[[gnu::target("avx2")]] void gram_avx2(const double* rows, std::size_t count, std::size_t columns,
                                       double* gram) noexcept {
  gram_all(rows, count, columns, gram);
}

void gram_generic(const double* rows, std::size_t count, std::size_t columns, double* gram) noexcept {
  gram_all(rows, count, columns, gram);
}

}  // namespace

void add_gram(const double* rows, std::size_t count, std::size_t columns, double* gram) noexcept {
  static const bool has_avx512 = __builtin_cpu_supports("avx512f");
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  if (has_avx512) gram_avx512(rows, count, columns, gram);
  else if (has_avx2) gram_avx2(rows, count, columns, gram);
  else gram_generic(rows, count, columns, gram);
}

}  // namespace fuzzygait::learn
