#pragma once
// Winter, D. A. (2009). Biomechanics and Motor Control of Human Movement, 4th ed., Wiley, Appendix A:
// one adult stride in the sagittal plane, right leg, 69.9 frames/s, every third frame; 0 % = right heel
// contact, toe off at 61 %. Stride 0.987 s, stride length 1.414 m, about 1.43 m/s. Degrees: hip = thigh
// relative to the trunk (flexion +), knee flexion +, ankle dorsiflexion + (0 = neutral). Private data.
#include <array>

namespace fuzzygait::motion::detail {

constexpr std::array<double, 24> kWinterPercent = {0,  4,  9,  13, 17, 22, 26, 30, 35, 39, 43, 48,
                                                   52, 57, 61, 65, 70, 74, 78, 83, 87, 91, 96, 100};
constexpr std::array<double, 24> kWinterHipDeg = {12.8, 11.4, 11.5, 10.8, 7.2,  3.5,  1.5,  0.4,
                                                  -1.2, -3.1, -4.6, -5.6, -6.2, -5.7, -2.5, 4.5,
                                                  12.9, 18.9, 21.6, 22.6, 21.6, 18.3, 14.9, 12.3};
constexpr std::array<double, 24> kWinterKneeDeg = {-0.6, 5.1,  12.1, 16.2, 15.2, 12.3, 10.1, 8.2,
                                                   6.4,  5.2,  6.2,  10.9, 19.6, 32.4, 47.6, 60.4,
                                                   66.5, 63.9, 54.2, 40.0, 22.6, 5.8,  -2.6, -0.8};
constexpr std::array<double, 24> kWinterAnkleDeg = {-0.4,  -6.5, -7.2, -3.1, 0.4,  2.8,   4.2,   5.3,
                                                    6.7,   6.9,  6.8,  4.8,  -1.4, -11.8, -20.1, -18.2,
                                                    -11.8, -6.5, -3.2, -1.6, -0.8, 0.7,   1.7,   -1.8};

}  // namespace fuzzygait::motion::detail
