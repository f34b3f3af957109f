#pragma once
// Area and first moment of a term's membership over [a, b], for the closed-form additive centroid.
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

struct Moments {
  double area = 0.0;    // integral of mu(x) dx
  double moment = 0.0;  // integral of x mu(x) dx
};

// Exact (to rounding) for piecewise polynomial terms; smooth terms by high-order Gauss-Legendre quadrature
// between their breakpoints (error far below 1e-12 relative). Only for terms whose value depends on x alone.
Moments term_moments(const Term& term, double a, double b);

}  // namespace fuzzygait::fuzzy
