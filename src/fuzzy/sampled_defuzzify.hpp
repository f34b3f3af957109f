#pragma once
// Sampled Mamdani kernels over flat arrays: implication (clip or scale a term's samples by the degree),
// aggregation into the output's fuzzy set, and the integral defuzzifiers. The norm is chosen once per
// call, outside the loop, so each loop is a plain pass the compiler can vectorize.
#include <cstdint>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::sampled {

// out[i] = implication(row[i], degree)
void implicate(TNorm implication, const double* row, double degree, double* out, std::uint32_t n) noexcept;
// aggregate[i] = aggregation(aggregate[i], implied[i])
void aggregate(SNorm aggregation, const double* implied, double* aggregate, std::uint32_t n) noexcept;
// aggregate[i] = aggregation(aggregate[i], implication(row[i], degree)) for i in [begin, end); `scratch`
// holds the implied values when the pair has no fused loop. `numbers`: no row value is NaN (fast loops).
void implicate_aggregate(TNorm implication, SNorm aggregation, const double* row, double degree, double* aggregate,
                         double* scratch, std::uint32_t begin, std::uint32_t end, bool numbers) noexcept;
// The centroid of the samples in [begin, end) at positions x.
double centroid(const double* samples, const double* x, std::uint32_t begin, std::uint32_t end) noexcept;
// The defuzzified value of n samples at the midpoints of [minimum, maximum].
double defuzzify(DefuzzifierType type, const double* samples, std::uint32_t n, double minimum,
                 double maximum) noexcept;

}  // namespace fuzzygait::fuzzy::sampled
