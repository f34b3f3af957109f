#include "fuzzygait/math/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fuzzygait/math/vec2.hpp"
#include "support/ulps.hpp"

namespace fuzzygait {
namespace {

using test::ulps;

// Within 2 ulp, or (next to a zero of sine or cosine away from 0, where the two-part pi/2 of the range
// reduction leaves ~1e-26 absolute) within 1e-24.
bool close(double actual, double expected) {
  return ulps(actual, expected) <= 2.0 || std::abs(actual - expected) <= 1e-24;
}

void expect_close_to_library(double x) {
  const SinCos v = sincos(x);
  EXPECT_TRUE(close(v.sin, std::sin(x))) << "sin(" << x << ") = " << v.sin << ", library " << std::sin(x);
  EXPECT_TRUE(close(v.cos, std::cos(x))) << "cos(" << x << ") = " << v.cos << ", library " << std::cos(x);
}

TEST(SinCos, WithinTwoUlpsOfTheLibraryOverEveryAngleABodyTakes) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> wide(-40.0, 40.0), narrow(-0.05, 0.05);
  for (int i = 0; i < 200000; ++i) {
    expect_close_to_library(wide(random));
    expect_close_to_library(narrow(random));
    if (HasFailure()) return;  // one report, not thousands
  }
}

TEST(SinCos, TheToleranceCatchesRealErrors) {
  EXPECT_FALSE(close(0.5 + 1e-15, 0.5));
  EXPECT_FALSE(close(1e-20 + 1e-23, 1e-20));
}

TEST(SinCos, QuadrantEdgesAndExactValues) {
  for (int q = -16; q <= 16; ++q) {
    const double edge = q * (kPi / 4.0);
    for (double x : {edge, std::nextafter(edge, -1e9), std::nextafter(edge, 1e9), edge + 1e-9, edge - 1e-9}) {
      expect_close_to_library(x);
    }
  }
  EXPECT_EQ(sincos(0.0).sin, 0.0);
  EXPECT_EQ(sincos(0.0).cos, 1.0);
  EXPECT_EQ(sincos(1e-300).sin, 1e-300);  // tiny angles: sin x = x exactly
}

TEST(SinCos, HugeAndNonFiniteAnglesFollowTheLibrary) {
  for (double x : {1e7, -3e9, 1e300}) {
    EXPECT_EQ(sincos(x).sin, std::sin(x));
    EXPECT_EQ(sincos(x).cos, std::cos(x));
  }
  for (double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_TRUE(std::isnan(sincos(x).sin));
    EXPECT_TRUE(std::isnan(sincos(x).cos));
  }
  expect_close_to_library(1048575.5);  // the last angle reduced here
}

TEST(Vec2, LengthIsTheEuclideanNorm) {
  EXPECT_EQ((Vec2{3.0, 4.0}).length(), 5.0);
  EXPECT_EQ((Vec2{-0.6, 0.8}).length(), 1.0);
  EXPECT_EQ((Vec2{0.0, 0.0}).length(), 0.0);
  EXPECT_NEAR(distance({1.0, 2.0}, {1.3, 1.6}), 0.5, 1e-15);
}

}  // namespace
}  // namespace fuzzygait
