// Bell memberships kLanes samples at a time (see bell_rows.hpp); AVX-512, AVX2 or plain code chosen at
// run time, each giving the same bits (compiled without FMA contraction, like gram.cpp).
#include "bell_rows.hpp"

#include <algorithm>

#include "lanes.hpp"

namespace fuzzygait::learn {
namespace {

template <std::size_t kBytes, bool kGradient>
[[gnu::always_inline]] inline void bell_all(const BellColumn& term, const double* x, std::size_t rows,
                                            std::size_t stride, double* mu, double* gradient) noexcept {
  using Doubles = typename lanes::Native<kBytes>::Doubles;
  const double centre = term.parameters[0], width = term.parameters[1], slope = term.parameters[2];
  const double height = term.height;
  for (std::size_t r = 0; r < stride; r += lanes::Native<kBytes>::kWidth) {
    Doubles value;
    lanes::load(value, x + r);
    if (term.lock_range) {
      value = value < term.minimum ? term.minimum : value;
      value = value > term.maximum ? term.maximum : value;
    }
    const Doubles u = (value - centre) / width;
    const auto at_centre = u == 0.0;
    Doubles log_u, power;
    lanes::log(log_u, u < 0.0 ? -u : u);
    lanes::exp(power, 2.0 * slope * log_u);  // |u|^(2s), one log shared with d/ds
    const Doubles m = 1.0 / (1.0 + power);
    lanes::store(mu + r, at_centre ? height : height * m);
    if constexpr (kGradient) {
      const Doubles dmu_dpower = -m * m;
      const Doubles dpower_dw = -2.0 * slope * power / width;
      const Doubles d_width = dmu_dpower * dpower_dw;
      const Doubles zero = {};
      // d|u|/dc = -sign(u) / w, so dpower/dc = (dpower/dw) / u
      lanes::store(gradient + r, at_centre ? zero : (d_width / u) * height);
      lanes::store(gradient + stride + r, at_centre ? zero : d_width * height);
      lanes::store(gradient + 2 * stride + r, at_centre ? zero : (dmu_dpower * 2.0 * power * log_u) * height);
    }
  }
  std::fill(mu + rows, mu + stride, 0.0);
  if constexpr (kGradient)
    for (std::size_t p = 0; p < 3; ++p) std::fill(gradient + p * stride + rows, gradient + (p + 1) * stride, 0.0);
}

template <std::size_t kBytes>
[[gnu::always_inline]] inline void bell_any(const BellColumn& term, const double* x, std::size_t rows,
                                            std::size_t stride, double* mu, double* gradient) noexcept {
  if (gradient) bell_all<kBytes, true>(term, x, rows, stride, mu, gradient);
  else bell_all<kBytes, false>(term, x, rows, stride, mu, gradient);
}

[[gnu::target("avx512f")]] void bell_avx512(const BellColumn& term, const double* x, std::size_t rows,
                                            std::size_t stride, double* mu, double* gradient) noexcept {
  bell_any<64>(term, x, rows, stride, mu, gradient);
}

[[gnu::target("avx2")]] void bell_avx2(const BellColumn& term, const double* x, std::size_t rows,
                                       std::size_t stride, double* mu, double* gradient) noexcept {
  bell_any<32>(term, x, rows, stride, mu, gradient);
}

}  // namespace

void bell_rows(const BellColumn& term, const double* x, std::size_t rows, std::size_t stride, double* mu,
               double* gradient) noexcept {
  static const bool has_avx512 = __builtin_cpu_supports("avx512f");
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  if (has_avx512) bell_avx512(term, x, rows, stride, mu, gradient);
  else if (has_avx2) bell_avx2(term, x, rows, stride, mu, gradient);
  else bell_any<16>(term, x, rows, stride, mu, gradient);
}

}  // namespace fuzzygait::learn
