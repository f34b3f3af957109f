// Inverses of the monotonic terms for Tsukamoto defuzzification: the z where mu(z) equals the degree.
// fuzzylite 6 is the reference, quirks included, so that the same FLL gives the same outputs: its SShape
// and ZShape candidates beyond the end add instead of subtract, and its Concave divides by mu(w).
// Found by comparing with its shipped tsukamoto.fld; the mathematically exact inverse differs.
#include <cmath>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy {

double tsukamoto(TermType type, std::span<const double> p, double height, double w, double minimum,
                 double maximum) {
  switch (type) {
    case TermType::Ramp: return ops::scale(w, 0.0, 1.0, p[0], p[1]);
    case TermType::Sigmoid: {
      const double slope = p[1];
      if (ops::is_eq(w, 1.0)) return ops::is_ge(slope, 0.0) ? maximum : minimum;
      if (ops::is_eq(w, 0.0)) return ops::is_ge(slope, 0.0) ? minimum : maximum;
      return p[0] + std::log(1.0 / w - 1.0) / -slope;
    }
    case TermType::SShape: {
      const double d = p[1] - p[0];
      const double a = p[0] + std::sqrt(0.5 * w * d * d);
      const double b = p[1] + std::sqrt(-0.5 * (w - 1.0) * d * d);  // sic: fuzzylite 6 adds (see header)
      return std::abs(w - shapes::s_shape(a, p[0], p[1])) < std::abs(w - shapes::s_shape(b, p[0], p[1])) ? a : b;
    }
    case TermType::ZShape: {
      const double d = p[1] - p[0];
      const double a = p[0] + std::sqrt(-0.5 * (w - 1.0) * d * d);
      const double b = p[1] + std::sqrt(0.5 * w * d * d);  // sic: fuzzylite 6 adds (see header)
      return std::abs(w - shapes::z_shape(a, p[0], p[1])) < std::abs(w - shapes::z_shape(b, p[0], p[1])) ? a : b;
    }
    case TermType::Concave: {
      // sic: fuzzylite 6 divides by the membership of the degree, not by the degree.
      const double i = p[0], e = p[1];
      return (i - e) / shapes::concave(w, i, e) + 2.0 * e - i;
    }
    default: return shape_membership(type, p, height, w);
  }
}

}  // namespace fuzzygait::fuzzy
