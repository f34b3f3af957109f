#include "fuzzygait/math/atan2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/ulps.hpp"

namespace fuzzygait {
namespace {

using test::ulps;

void expect_close_to_library(double y, double x) {
  const double mine = fuzzygait::atan2(y, x), library = std::atan2(y, x);
  EXPECT_LE(ulps(mine, library), 2.0)
      << "atan2(" << y << ", " << x << ") = " << mine << ", library " << library;
}

TEST(Atan2, WithinTwoUlpsOfTheLibraryInEveryQuadrant) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), scale(-6.0, 6.0);
  for (int i = 0; i < 400000; ++i) {
    const double t = angle(random), r = std::exp2(scale(random));
    expect_close_to_library(r * std::sin(t), r * std::cos(t));
    if (HasFailure()) return;  // one report, not thousands
  }
}

TEST(Atan2, TheReductionsEdgesAndTheAxes) {
  // Each interval of the reduction begins at one of these ratios; both sides of each, in all four quadrants.
  for (double edge : {0.4375, 0.6875, 1.1875, 2.4375, 1.0, 1e-10, 1e10, 7.0e19}) {
    for (double q : {edge, std::nextafter(edge, 0.0), std::nextafter(edge, 1e30)}) {
      for (double sy : {1.0, -1.0}) {
        for (double sx : {1.0, -1.0}) expect_close_to_library(sy * q, sx * 1.0);
      }
    }
  }
  EXPECT_EQ(fuzzygait::atan2(1.0, 1.0), std::atan2(1.0, 1.0));
  EXPECT_EQ(fuzzygait::atan2(1e-300, 1.0), 1e-300);  // tiny angles: atan q = q exactly
}

TEST(Atan2, ZerosInfinitiesAndNaNAreTheLibrarys) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double values[] = {0.0, -0.0, 1.0, -1.0, kInf, -kInf, 1e-310, 1e300, -1e-300};
  for (double y : values) {
    for (double x : values) {
      const double mine = fuzzygait::atan2(y, x), library = std::atan2(y, x);
      EXPECT_EQ(std::signbit(mine), std::signbit(library)) << y << ", " << x;
      EXPECT_LE(ulps(mine, library), 2.0) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(fuzzygait::atan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fuzzygait::atan2(1.0, std::nan(""))));
}

TEST(Atan2, TheToleranceCatchesRealErrors) {
  EXPECT_GT(ulps(0.5 + 1e-15, 0.5), 2.0);
}

}  // namespace
}  // namespace fuzzygait
