#pragma once
// sincos(a) and sincos(b), bit for bit, computed together (two-wide SIMD where the compiler has vector
// extensions): a leg's joints turn in pairs, and one pair costs little more than one angle. Inline: the
// stance leg's pelvis and its bisections take a pair each time, and the call itself was a few per cent of
// a crowd's frame.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzzygait/math/sincos.hpp"

namespace fuzzygait {
#if defined(__GNUC__)
namespace detail::lanes {

// Two lanes of doubles and of their bits (GCC and clang vector extensions: SSE2 on x86-64, NEON on ARM).
using Lanes = double __attribute__((vector_size(16)));
using LaneBits = std::uint64_t __attribute__((vector_size(16)));

// Constants as whole vectors (a splat at run time would cost an instruction per constant per call): the
// kernel's coefficients are sincos.hpp's (fdlibm's __kernel_sin and __kernel_cos).
inline constexpr Lanes both(double v) noexcept {
  return Lanes{v, v};
}
inline constexpr Lanes kShift = both(6755399441055744.0);
inline constexpr Lanes kTwoOverPi = both(detail::kTwoOverPi);
inline constexpr Lanes kPiOver2Hi = both(detail::kPiOver2Hi);
inline constexpr Lanes kPiOver2Lo = both(detail::kPiOver2Lo);
inline constexpr Lanes kOne = both(1.0);
inline constexpr Lanes kHalf = both(0.5);
inline constexpr Lanes S1 = both(-1.66666666666666324348e-01);
inline constexpr Lanes S2 = both(8.33333333332248946124e-03);
inline constexpr Lanes S3 = both(-1.98412698298579493134e-04);
inline constexpr Lanes S4 = both(2.75573137070700676789e-06);
inline constexpr Lanes S5 = both(-2.50507602534068634195e-08);
inline constexpr Lanes S6 = both(1.58969099521155010221e-10);
inline constexpr Lanes C1 = both(4.16666666666666019037e-02);
inline constexpr Lanes C2 = both(-1.38888888888741095749e-03);
inline constexpr Lanes C3 = both(2.48015872894767294178e-05);
inline constexpr Lanes C4 = both(-2.75573143513906633035e-07);
inline constexpr Lanes C5 = both(2.08757232129817482790e-09);
inline constexpr Lanes C6 = both(-1.13596475577881948265e-11);
inline LaneBits bits_of(Lanes v) noexcept {
  LaneBits b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline Lanes lanes_of(LaneBits b) noexcept {
  Lanes v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// fuzzygait::sincos (math/sincos.hpp) on two angles at once: the same range reduction, the same kernel
// polynomials (its coefficients) and the same quadrant choice, lane by lane the same IEEE operations in
// the same order, so each lane is bit for bit what sincos gives (tests/body/sincos_pair_test.cpp).
inline std::array<SinCos, 2> sincos_lanes(double a, double b) noexcept {
  const Lanes x{a, b};
  const Lanes shifted = x * kTwoOverPi + kShift;
  const Lanes k = shifted - kShift;
  const LaneBits quadrant = bits_of(shifted);
  const Lanes r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const Lanes z = r * r;
  const Lanes sin_r = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const Lanes cos_r = kOne - (kHalf * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
  const LaneBits odd = -(quadrant & 1u);  // all ones in an odd quadrant
  const LaneBits sin_sign = (quadrant & 2u) << 62, cos_sign = ((quadrant + 1u) & 2u) << 62;
  const LaneBits s_bits = bits_of(sin_r), c_bits = bits_of(cos_r);
  const Lanes sin_x = lanes_of(((odd & c_bits) | (~odd & s_bits)) ^ sin_sign);
  const Lanes cos_x = lanes_of(((odd & s_bits) | (~odd & c_bits)) ^ cos_sign);
  return {SinCos{sin_x[0], cos_x[0]}, SinCos{sin_x[1], cos_x[1]}};
}

}  // namespace detail::lanes
#endif

inline std::array<SinCos, 2> sincos_pair(double a, double b) noexcept {
#if defined(__GNUC__)
  // sincos's own limit: huge or non-finite angles take the library's path there.
  if (std::abs(a) < 1048576.0 && std::abs(b) < 1048576.0) [[likely]]
    return detail::lanes::sincos_lanes(a, b);
#endif
  return {sincos(a), sincos(b)};
}

}  // namespace fuzzygait
