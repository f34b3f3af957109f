// body::sincos_pair must give, lane by lane, exactly the bits of fuzzygait::sincos: forward kinematics
// takes its angles in pairs, and the walk may not change by one bit for it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "fuzzygait/body/kinematics.hpp"

namespace fuzzygait::body {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void expect_same_bits(double a, double b) {
  const auto pair = sincos_pair(a, b);
  const SinCos one = sincos(a), two = sincos(b);
  EXPECT_EQ(bits(pair[0].sin), bits(one.sin)) << "sin " << a;
  EXPECT_EQ(bits(pair[0].cos), bits(one.cos)) << "cos " << a;
  EXPECT_EQ(bits(pair[1].sin), bits(two.sin)) << "sin " << b;
  EXPECT_EQ(bits(pair[1].cos), bits(two.cos)) << "cos " << b;
}

// Angles where the quadrant, the sign or the reduction changes: multiples of pi/4 and pi/2 and their
// neighbouring doubles, zeros of both signs, the limit of the fast path and what lies beyond it.
std::vector<double> edge_angles() {
  std::vector<double> out{0.0, -0.0, 1e-300, -1e-300, 1048575.0, 1048576.0, -1048576.0, 3.0e7,
                          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min()};
  for (int k = -16; k <= 16; ++k) {
    const double x = k * 0.78539816339744830962;  // k pi/4
    for (double v : {x, std::nextafter(x, 1e9), std::nextafter(x, -1e9)}) out.push_back(v);
  }
  return out;
}

TEST(SincosPair, EdgeAnglesInEitherLaneHaveTheBitsOfSincos) {
  const auto angles = edge_angles();
  for (double a : angles) {
    for (double b : angles) expect_same_bits(a, b);
  }
}

TEST(SincosPair, JointAnglesOverManyTurnsHaveTheBitsOfSincos) {
  // A fixed stream of angles from -20 to 20 rad, denser near the body's range.
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int i = 0; i < 200000; ++i) {
    const double a = (next() - 0.5) * (i % 2 == 0 ? 40.0 : 4.0);
    const double b = (next() - 0.5) * (i % 3 == 0 ? 40.0 : 4.0);
    expect_same_bits(a, b);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace fuzzygait::body
