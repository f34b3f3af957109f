#pragma once
// Sine and cosine of one angle together, inline: the character step turns every joint through them several
// times per step, and the library call (with its rounding-mode guard) cost a third of the step. Within
// 2 ulp of std::sin / std::cos (tests/math; next to the zeros at multiples of pi/2 other than 0, within
// 1e-24 absolute), so the walk is the same to its last few bits.
//
// Range reduction by quadrant (pi/2 in two parts, exact enough for any angle of a body: |x| < 2^20), then
// the classic minimax polynomials on [-pi/4, pi/4] (the coefficients of fdlibm's __kernel_sin and
// __kernel_cos). Huge or non-finite angles take the library's path.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fuzzygait {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};

namespace detail {

inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
inline constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
inline constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // pi/2 - kPiOver2Hi

// sin(r) and cos(r) for |r| <= pi/4 + a little.
inline SinCos sincos_kernel(double r) noexcept {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = r * r;
  const double s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double c = 1.0 - (0.5 * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
  return {s, c};
}

inline double flip_sign_if(double v, std::uint64_t sign_bit) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits ^= sign_bit;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace detail

inline SinCos sincos(double x) noexcept {
  if (!(std::abs(x) < 1048576.0)) return {std::sin(x), std::cos(x)};
  // Nearest quadrant by the 1.5 * 2^52 trick (round to nearest, no library call, no SSE4.1 needed).
  constexpr double kShift = 6755399441055744.0;
  const double shifted = x * detail::kTwoOverPi + kShift;
  const double k = shifted - kShift;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const double r = (x - k * detail::kPiOver2Hi) - k * detail::kPiOver2Lo;
  const SinCos v = detail::sincos_kernel(r);
  // Quadrant q: sin(x) = sin r, cos r, -sin r, -cos r; cos(x) = cos r, -sin r, -cos r, sin r. Chosen
  // without branches (the quadrant of a swinging joint changes from step to step).
  const bool odd = (bits & 1u) != 0;
  const std::uint64_t sin_sign = (bits & 2u) << 62, cos_sign = ((bits + 1u) & 2u) << 62;
  return {detail::flip_sign_if(odd ? v.cos : v.sin, sin_sign), detail::flip_sign_if(odd ? v.sin : v.cos, cos_sign)};
}

}  // namespace fuzzygait
