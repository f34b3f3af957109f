#pragma once
// The angle of a direction, inline: the stance leg's shank, the swing leg's IK and the foot's roll each
// turn a direction back into an angle every step, and the library's atan2 (its special-case dispatch and
// the call itself) was a tenth of a crowd's frame. Within 2 ulp of std::atan2 (tests/math), so the walk
// is the same to its last few bits.
//
// The classic method (fdlibm's s_atan.c, whose published minimax coefficients these are): the ratio's
// magnitude is reduced to one of five intervals about 0, 1/2, 1, 3/2 and infinity, where atan is a known
// constant (in two parts, for the last bits) plus an odd polynomial of the reduced argument; the quadrant
// then comes from the signs. Zeros, infinities, NaN and magnitudes whose ratio could overflow take the
// library's path, so those edge cases are the library's own.
#include <cmath>

namespace fuzzygait {
namespace detail {

// atan(|y| / |x|) for |y|, |x| in [1e-150, 1e150]. Each interval's reduced argument is written in |y| and
// |x| (for the one about 1, (q - 1) / (q + 1) = (|y| - |x|) / (|y| + |x|)), so a call divides once, not
// twice as the ratio's form does; the differences are exact there (Sterbenz), so it loses nothing.
inline double atan_of_ratio(double ay, double ax) noexcept {
  constexpr double kHi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                            9.82793723247329054082e-01, 1.57079632679489655800e+00};
  constexpr double kLo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                            1.39033110312309984516e-17, 6.12323399573676603587e-17};
  constexpr double T0 = 3.33333333333329318027e-01, T1 = -1.99999999998764832476e-01,
                   T2 = 1.42857142725034663711e-01, T3 = -1.11111104054623557880e-01,
                   T4 = 9.09088713343650656196e-02, T5 = -7.69187620504482999495e-02,
                   T6 = 6.66107313738753120669e-02, T7 = -5.83357013379057348645e-02,
                   T8 = 4.97687799461593236017e-02, T9 = -3.65315727442169155270e-02,
                   T10 = 1.62858201153657823623e-02;
  int id = -1;
  double x = 0.0;
  if (ay < 0.4375 * ax) {
    x = ay / ax;
  } else if (ay < 0.6875 * ax) {
    id = 0, x = (2.0 * ay - ax) / (2.0 * ax + ay);
  } else if (ay < 1.1875 * ax) {
    id = 1, x = (ay - ax) / (ay + ax);
  } else if (ay < 2.4375 * ax) {
    id = 2, x = (ay - 1.5 * ax) / (ax + 1.5 * ay);
  } else {
    id = 3, x = -ax / ay;
  }
  const double z = x * x, w = z * z;
  // Odd and even coefficients in two chains, as the original: shorter dependency, same rounding.
  const double s1 = z * (T0 + w * (T2 + w * (T4 + w * (T6 + w * (T8 + w * T10)))));
  const double s2 = w * (T1 + w * (T3 + w * (T5 + w * (T7 + w * T9))));
  if (id < 0) return x - x * (s1 + s2);
  return kHi[id] - ((x * (s1 + s2) - kLo[id]) - x);
}

}  // namespace detail

inline double atan2(double y, double x) noexcept {
  constexpr double kPiHi = 3.1415926535897931160e+00, kPiLo = 1.2246467991473531772e-16;
  const double ay = std::abs(y), ax = std::abs(x);
  // Zeros, infinities, NaN, and magnitudes whose ratio could overflow or underflow.
  constexpr double kLow = 1e-150, kHigh = 1e150;
  if (!(ay > kLow && ay < kHigh && ax > kLow && ax < kHigh)) [[unlikely]]
    return std::atan2(y, x);
  const double z = detail::atan_of_ratio(ay, ax);
  if (x > 0.0) return y < 0.0 ? -z : z;
  const double turned = kPiHi - (z - kPiLo);
  return y < 0.0 ? -turned : turned;
}

}  // namespace fuzzygait
