// Composite 5-point Gauss-Legendre between breakpoints: exact for polynomials up to degree 9, so exact for
// the piecewise linear and quadratic shapes when each piece is one panel; smooth shapes get many panels.
#include "term_integrals.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy {
namespace {

constexpr std::array<double, 5> kNodes{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                       0.9061798459386640};
constexpr std::array<double, 5> kWeights{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                         0.2369268850561891, 0.2369268850561891};

bool is_piecewise_polynomial(TermType type) {
  switch (type) {
    case TermType::Triangle: case TermType::Trapezoid: case TermType::Rectangle: case TermType::Ramp:
    case TermType::SShape: case TermType::ZShape: case TermType::PiShape: case TermType::Discrete:
    case TermType::Binary: case TermType::Constant:
      return true;
    default:
      return false;
  }
}

// Points where the membership (or a derivative) jumps: quadrature panels must not straddle them.
std::vector<double> breakpoints(const Term& term) {
  const auto& p = term.parameters;
  std::vector<double> points;
  switch (term.type) {
    case TermType::Cosine: points = {p[0] - 0.5 * p[1], p[0], p[0] + 0.5 * p[1]}; break;
    case TermType::Spike: case TermType::Bell: case TermType::Gaussian: points = {p[0]}; break;
    case TermType::SShape: case TermType::ZShape: points = {p[0], 0.5 * (p[0] + p[1]), p[1]}; break;
    case TermType::PiShape:
      points = {p[0], 0.5 * (p[0] + p[1]), p[1], p[2], 0.5 * (p[2] + p[3]), p[3]};
      break;
    case TermType::Discrete:
      for (std::size_t i = 0; i < p.size(); i += 2) points.push_back(p[i]);
      break;
    case TermType::Concave: case TermType::Binary: points = {p[0], p[1]}; break;
    default: points = p; break;  // Triangle, Trapezoid, Rectangle, Ramp, GaussianProduct, sigmoids: vertices
  }
  if (term.type == TermType::Gaussian || term.type == TermType::GaussianProduct) {
    const std::size_t n = term.type == TermType::Gaussian ? 1 : 2;
    for (std::size_t i = 0; i < n; ++i)
      for (double k = -8.0; k <= 8.0; k += 1.0) points.push_back(p[2 * i] + k * p[2 * i + 1]);
  }
  if (term.type == TermType::Bell)
    for (double k = -8.0; k <= 8.0; k += 1.0) points.push_back(p[0] + k * p[1]);
  return points;
}

}  // namespace

Moments term_moments(const Term& term, double a, double b) {
  Moments result;
  if (!(b > a)) return result;
  std::vector<double> cuts{a, b};
  for (const double x : breakpoints(term))
    if (std::isfinite(x) && x > a && x < b) cuts.push_back(x);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const int panels = is_piecewise_polynomial(term.type) ? 1 : 64;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    const double width = (cuts[s + 1] - cuts[s]) / panels;
    for (int k = 0; k < panels; ++k) {
      const double lo = cuts[s] + k * width;
      const double half = 0.5 * width, mid = lo + half;
      for (std::size_t q = 0; q < kNodes.size(); ++q) {
        const double x = mid + half * kNodes[q];
        const double mu = shape_membership(term, x);
        result.area += half * kWeights[q] * mu;
        result.moment += half * kWeights[q] * mu * x;
      }
    }
  }
  return result;
}

}  // namespace fuzzygait::fuzzy
