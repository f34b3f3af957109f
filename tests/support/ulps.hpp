#pragma once
// How far a fast function's value is from the library's, for the math tests.
#include <cmath>
#include <limits>

namespace fuzzygait::test {

// Distance of `actual` from the library's (correctly rounded in practice) value, in units in the last place.
inline double ulps(double actual, double expected) {
  const double spacing = std::nextafter(std::abs(expected), std::numeric_limits<double>::infinity()) - std::abs(expected);
  return std::abs(actual - expected) / spacing;
}

}  // namespace fuzzygait::test
