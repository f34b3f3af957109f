#pragma once
// The input-term shapes the fuzzy neural network can learn, and the exact gradient of their membership
// with respect to their parameters (fuzzylite 6 order, without the height). The membership itself is the
// fuzzy layer's (fuzzy::shape_membership), so the network and the compiled controller agree on every edge.
#include <cmath>
#include <cstddef>
#include <span>

#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::learn {

using fuzzy::TermType;

// Input terms of any type whose membership depends on x alone can sit in the network; these four are
// learned: Bell (center, width, slope), Gaussian (mean, sd), Triangle (a, b, c), Trapezoid (a, b, c, d).
// The others (Ramp, Sigmoid, ...) stay as they are: fixed terms, with a zero gradient.
constexpr bool is_fixed_shape(TermType type) {
  return type != TermType::Linear && type != TermType::Function && type != TermType::Constant;
}

constexpr bool is_learnable(TermType type) {
  return type == TermType::Bell || type == TermType::Gaussian || type == TermType::Triangle ||
         type == TermType::Trapezoid;
}

constexpr std::size_t learnable_parameter_count(TermType type) {
  switch (type) {
    case TermType::Bell: return 3;
    case TermType::Gaussian: return 2;
    case TermType::Triangle: return 3;
    case TermType::Trapezoid: return 4;
    default: return 0;
  }
}

namespace detail {

// 1 / (1 + |(x - c) / w|^(2 s)) and its gradient. |u|^(2s) as exp(2s log|u|) shares the logarithm with
// d/ds, and costs less than the std::pow the fuzzy layer calls (they differ in the last bit at most).
inline double bell_with_gradient(const double* p, double x, double* g) {
  const double width = p[1];
  const double slope = p[2];
  const double u = (x - p[0]) / width;
  if (u == 0.0) {
    g[0] = g[1] = g[2] = 0.0;
    return 1.0;
  }
  const double log_u = std::log(std::fabs(u));
  const double power = std::exp(2.0 * slope * log_u);  // |u|^(2s), one log shared with d/ds
  const double mu = 1.0 / (1.0 + power);
  const double dmu_dpower = -mu * mu;
  const double dpower_dw = -2.0 * slope * power / width;
  g[0] = dmu_dpower * dpower_dw / u;  // d|u|/dc = -sign(u) / w, so dpower/dc = (dpower/dw) / u
  g[1] = dmu_dpower * dpower_dw;
  g[2] = dmu_dpower * 2.0 * power * log_u;
  return mu;
}

inline void gaussian_gradient(const double* p, double x, double* g) {
  const double offset = x - p[0];
  const double sd = p[1];
  const double mu = std::exp(-offset * offset / (2.0 * sd * sd));
  g[0] = mu * offset / (sd * sd);
  g[1] = mu * offset * offset / (sd * sd * sd);
}

// The gradient of the edge (x - from) / (to - from) with respect to from and to.
inline void edge_gradient(double from, double to, double x, double* d_from, double* d_to) {
  const double span = to - from;
  *d_from = (x - to) / (span * span);
  *d_to = -(x - from) / (span * span);
}

// Piecewise linear shapes: the gradient of the edge x lies on (zero on the flat parts), decided by the
// value the fuzzy layer computed, so that its tolerances at the vertices hold here too.
inline void triangle_gradient(const double* p, double mu, double x, double* g) {
  g[0] = g[1] = g[2] = 0.0;
  if (mu <= 0.0 || mu >= 1.0) return;
  if (x < p[1]) edge_gradient(p[0], p[1], x, &g[0], &g[1]);
  else edge_gradient(p[2], p[1], x, &g[2], &g[1]);
}

inline void trapezoid_gradient(const double* p, double mu, double x, double* g) {
  g[0] = g[1] = g[2] = g[3] = 0.0;
  if (mu <= 0.0 || mu >= 1.0) return;
  if (x < p[1]) edge_gradient(p[0], p[1], x, &g[0], &g[1]);
  else edge_gradient(p[3], p[2], x, &g[3], &g[2]);
}

}  // namespace detail

// The membership of x scaled by height; when `gradient` is not null it receives d(membership)/d(parameter)
// for each of the term's `count` parameters (zero for fixed terms). No allocation, no exception.
inline double membership(TermType type, const double* parameters, std::size_t count, double height, double x,
                         double* gradient) {
  const std::span<const double> p(parameters, count);
  if (gradient && type == TermType::Bell) {
    const double mu = detail::bell_with_gradient(parameters, x, gradient);
    for (std::size_t i = 0; i < p.size(); ++i) gradient[i] *= height;
    return height * mu;
  }
  const double mu = fuzzy::shape_membership(type, p, 1.0, x);
  if (gradient) {
    switch (type) {
      case TermType::Gaussian: detail::gaussian_gradient(parameters, x, gradient); break;
      case TermType::Triangle: detail::triangle_gradient(parameters, mu, x, gradient); break;
      case TermType::Trapezoid: detail::trapezoid_gradient(parameters, mu, x, gradient); break;
      default:
        for (std::size_t i = 0; i < count; ++i) gradient[i] = 0.0;
        break;
    }
    for (std::size_t i = 0; i < p.size(); ++i) gradient[i] *= height;
  }
  return height * mu;
}

}  // namespace fuzzygait::learn
