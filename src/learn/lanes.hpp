#pragma once
// Loops over columns of samples in GCC's vector types, every lane computing the same thing, so that they
// give the same bits on every x86-64 (the sources that use them compile without FMA contraction). Only
// for functions that are inlined into an ISA-specific caller (gram.cpp, bell_rows.cpp).
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace fuzzygait::learn {

// Columns of samples are padded to a multiple of kLanes with zeros.
constexpr std::size_t kLanes = 8;

constexpr std::size_t padded_rows(std::size_t rows) { return (rows + kLanes - 1) / kLanes * kLanes; }

namespace lanes {

// A native vector of doubles, kBytes wide: 64 for AVX-512, 32 for AVX2, 16 for SSE2. The kernels take
// the width as a template parameter, so that each ISA works in its own registers (GCC spills vectors wider
// than the ISA's), and keep kLanes partial sums whatever the width, so every width gives the same bits.
template <std::size_t kBytes>
struct Native {
  typedef double Doubles __attribute__((vector_size(kBytes)));
  typedef std::int64_t Integers __attribute__((vector_size(kBytes)));
  static constexpr std::size_t kWidth = kBytes / sizeof(double);
  static constexpr std::size_t kParts = kLanes / kWidth;  // native vectors per kLanes doubles
};

template <class V>
[[gnu::always_inline]] inline void load(V& v, const double* p) noexcept {
  std::memcpy(&v, p, sizeof v);
}
template <class V>
[[gnu::always_inline]] inline void store(double* p, const V& v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

// Doubles near 1.5 2^52 hold a small integer n in their low bits: bits(kShift + n) = kShiftBits + n.
constexpr double kShift = 0x1.8p52;
constexpr std::int64_t kShiftBits = 0x4338000000000000;

// The sum of kLanes partial sums in a fixed order.
[[gnu::always_inline]] inline double total(const double* s) noexcept {
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// exp(y) in every lane, within 2 ulp of std::exp for y in [-708, 709] (y is clamped to it: past it a Bell
// membership lies within 1e-300 of 1 or 0 anyway). 2^n from the bits of y log2(e) + 1.5 2^52, then the
// Taylor series of exp(r) to r^13 on |r| <= ln(2) / 2.
template <class Doubles>
[[gnu::always_inline]] inline void exp(Doubles& out, const Doubles& argument) noexcept {
  using Integers = decltype(argument < argument);
  Doubles y = argument;
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2High = 6.93147180369123816490e-01;  // 32 significant bits: n * kLn2High is exact
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  y = y < -708.0 ? -708.0 : y;
  y = y > 709.0 ? 709.0 : y;
  const Doubles shifted = y * kLog2e + kShift;
  const Doubles n = shifted - kShift;
  const Doubles r = (y - n * kLn2High) - n * kLn2Low;
  Doubles p = Doubles{} + 1.0 / 6227020800.0;  // 1/13!
  constexpr double kInverseFactorial[] = {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0,
                                          1.0 / 40320.0,     1.0 / 5040.0,     1.0 / 720.0,     1.0 / 120.0,
                                          1.0 / 24.0,        1.0 / 6.0,        0.5,             1.0,
                                          1.0};
  for (const double c : kInverseFactorial) p = p * r + c;
  Integers bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const Integers scale_bits = (bits - kShiftBits + 1023) << 52;  // 2^n
  Doubles scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  out = p * scale;
}

// log(a) in every lane for a > 0, within 2 ulp of std::log (a below the smallest normal double is
// taken as it). a = m 2^e with m in [sqrt(1/2), sqrt(2)), log m = 2 atanh((m - 1) / (m + 1)) by its
// series to f^23.
template <class Doubles>
[[gnu::always_inline]] inline void log(Doubles& out, const Doubles& argument) noexcept {
  using Integers = decltype(argument < argument);
  Doubles a = argument;
  constexpr double kLn2High = 6.93147180369123816490e-01;
  constexpr double kLn2Low = 1.90821492927058770002e-10;
  constexpr double kSmallest = 0x1p-1022;
  a = a < kSmallest ? kSmallest : a;
  Integers bits;
  std::memcpy(&bits, &a, sizeof bits);
  const Integers exponent_bits = (bits >> 52) - 1023;
  const Integers mantissa_bits = (bits & 0x000FFFFFFFFFFFFF) | 0x3FF0000000000000;
  Doubles m;
  std::memcpy(&m, &mantissa_bits, sizeof m);
  const auto above = m > 1.4142135623730951;
  m = above ? m * 0.5 : m;
  // Small integers to doubles through the same shift as in exp().
  const Integers e_bits = exponent_bits - above + kShiftBits;  // above is -1 where true
  Doubles e;
  std::memcpy(&e, &e_bits, sizeof e);
  e = e - kShift;
  const Doubles f = (m - 1.0) / (m + 1.0);
  const Doubles f2 = f * f;
  constexpr double kOddInverse[] = {1.0 / 21.0, 1.0 / 19.0, 1.0 / 17.0, 1.0 / 15.0, 1.0 / 13.0,
                                    1.0 / 11.0, 1.0 / 9.0,  1.0 / 7.0,  1.0 / 5.0,  1.0 / 3.0};
  Doubles s = Doubles{} + 1.0 / 23.0;
  for (const double c : kOddInverse) s = s * f2 + c;
  const Doubles two_f = f + f;
  out = e * kLn2High + (e * kLn2Low + (two_f + two_f * f2 * s));
}

}  // namespace lanes
}  // namespace fuzzygait::learn
