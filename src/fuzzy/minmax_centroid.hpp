#pragma once
// The exact centroid of a min/max Mamdani output: implication Minimum or
// AlgebraicProduct, aggregation Maximum, every output term piecewise linear (Triangle, Trapezoid,
// Rectangle, Ramp). The aggregated set max(0, T(mu_1, w_1), T(mu_2, w_2), ...) is then piecewise linear:
// between the terms' vertices and clip points each implied term is one line, and the upper envelope of a
// few lines only bends where two of them cross, so x f and f integrate exactly piece by piece.
#include <cstdint>

#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy::detail {

inline constexpr std::uint32_t kMaxMinMaxActivated = 32;  // activated terms per output: stack arrays

// Whether a term has the piecewise linear form this needs.
bool is_piecewise_linear(const Term& term);

struct ImpliedTerm {
  TermType type = TermType::Triangle;
  const double* p = nullptr;  // the shape parameters
  double height = 1.0;
  double degree = 0.0;
  TNorm implication = TNorm::Minimum;
};

// The centroid of max(0, implied terms) over [minimum, maximum]; NaN when its area is zero.
// count <= kMaxMinMaxActivated.
double minmax_centroid(const ImpliedTerm* terms, std::uint32_t count, double minimum, double maximum) noexcept;

}  // namespace fuzzygait::fuzzy::detail
