// The exact min/max centroid (minmax_centroid.hpp).
#include "minmax_centroid.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::fuzzy::detail {
namespace {

constexpr std::uint32_t kMaxBreaks = 2 + kMaxMinMaxActivated * 6;
constexpr std::uint32_t kMaxLines = kMaxMinMaxActivated + 1;  // the implied terms and the zero baseline

std::uint32_t shape_parameters(TermType type) {
  switch (type) {
    case TermType::Triangle: return 3;
    case TermType::Trapezoid: return 4;
    default: return 2;  // Rectangle, Ramp
  }
}

// fuzzylite's value of an implied term at x: the implication of the term's membership and its degree.
double implied(const ImpliedTerm& t, double x) {
  const double mu = shape_membership(t.type, std::span<const double>(t.p, shape_parameters(t.type)), t.height, x);
  return t_norm(t.implication, mu, t.degree);
}

// Where an implied term's pieces meet: its vertices and, clipped by Minimum, where an edge reaches the degree.
void add_breaks(const ImpliedTerm& t, double* breaks, std::uint32_t& n) {
  const double* p = t.p;
  const std::uint32_t count = shape_parameters(t.type);
  for (std::uint32_t k = 0; k < count; ++k) breaks[n++] = p[k];
  if (t.implication != TNorm::Minimum || !(t.height > 0.0)) return;
  const double share = t.degree / t.height;  // of the edge's height where the clip line crosses it
  if (!(share > 0.0 && share < 1.0)) return;
  const auto edge = [&](double from, double to) { breaks[n++] = from + share * (to - from); };
  switch (t.type) {
    case TermType::Triangle: edge(p[0], p[1]), edge(p[2], p[1]); break;
    case TermType::Trapezoid: edge(p[0], p[1]), edge(p[3], p[2]); break;
    case TermType::Ramp: edge(p[0], p[1]); break;
    default: break;
  }
}

// Where an implied term can be positive; outside, its shape gives 0 (or, within fuzzylite's tolerance of an
// edge, a sliver below 0), which the envelope's zero baseline already covers: such terms are skipped.
bool may_be_positive(const ImpliedTerm& t, double p, double q) {
  const std::uint32_t count = shape_parameters(t.type);
  double lo = t.p[0], hi = t.p[0];
  if (t.type == TermType::Ramp) {
    if (ops::is_eq(t.p[0], t.p[1])) return false;
    lo = shapes::lt(t.p[0], t.p[1]) ? t.p[0] : -kInf;
    hi = shapes::lt(t.p[0], t.p[1]) ? kInf : t.p[0];
  } else {
    for (std::uint32_t k = 1; k < count; ++k) lo = std::min(lo, t.p[k]), hi = std::max(hi, t.p[k]);
  }
  return q > lo && p < hi;
}

struct Line {
  double value = 0.0, slope = 0.0;  // at the middle of the piece
};

// x f and f integrated over [u, v] where f is the envelope's line there (value fm at the middle m).
void integrate(double u, double v, double fm, double slope, double& area, double& moment) {
  const double length = v - u, middle = 0.5 * (u + v);
  area += fm * length;
  moment += middle * fm * length + slope * length * length * length / 12.0;
}

// One piece [p, q] between breaks, where every implied term is one line: the envelope of the lines
// bends only where two of them cross, so the crossings inside cut it into pieces of one line each.
void integrate_piece(const ImpliedTerm* terms, std::uint32_t count, double p, double q, double& area, double& moment) {
  const double m = 0.5 * (p + q), h = 0.25 * (q - p);
  Line lines[kMaxLines];
  std::uint32_t n = 0;
  lines[n++] = {0.0, 0.0};
  for (std::uint32_t i = 0; i < count; ++i) {
    if (!may_be_positive(terms[i], p, q)) continue;
    // Sampled inside the piece, not at its ends, where Rectangle and tolerant edges jump.
    const double a = implied(terms[i], m - h), b = implied(terms[i], m + h);
    lines[n++] = {0.5 * (a + b), (b - a) / (2.0 * h)};
  }
  double cuts[2 + kMaxLines * (kMaxLines - 1) / 2];
  std::uint32_t c = 0;
  cuts[c++] = p;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const double ds = lines[i].slope - lines[j].slope;
      if (ds == 0.0) continue;
      const double t = m - (lines[i].value - lines[j].value) / ds;
      if (t > p && t < q) cuts[c++] = t;
    }
  cuts[c++] = q;
  std::sort(cuts + 1, cuts + c - 1);
  for (std::uint32_t k = 0; k + 1 < c; ++k) {
    const double u = cuts[k], v = cuts[k + 1];
    if (!(v > u)) continue;
    const double mid = 0.5 * (u + v);
    Line best = lines[0];
    double best_value = lines[0].value + lines[0].slope * (mid - m);
    for (std::uint32_t i = 1; i < n; ++i) {
      const double value = lines[i].value + lines[i].slope * (mid - m);
      if (value > best_value) best = lines[i], best_value = value;
    }
    integrate(u, v, best_value, best.slope, area, moment);
  }
}

}  // namespace

bool is_piecewise_linear(const Term& term) {
  const bool shape = term.type == TermType::Triangle || term.type == TermType::Trapezoid ||
                     term.type == TermType::Rectangle || term.type == TermType::Ramp;
  if (!shape || term.parameters.size() != shape_parameters(term.type) || !std::isfinite(term.height)) return false;
  for (const double p : term.parameters)
    if (!std::isfinite(p)) return false;
  return true;
}

double minmax_centroid(const ImpliedTerm* terms, std::uint32_t count, double minimum, double maximum) noexcept {
  double breaks[kMaxBreaks];
  std::uint32_t n = 0;
  breaks[n++] = minimum;
  breaks[n++] = maximum;
  for (std::uint32_t i = 0; i < count; ++i) add_breaks(terms[i], breaks, n);
  for (std::uint32_t k = 0; k < n; ++k) breaks[k] = std::clamp(breaks[k], minimum, maximum);
  std::sort(breaks, breaks + n);
  double area = 0.0, moment = 0.0;
  for (std::uint32_t k = 0; k + 1 < n; ++k)
    if (breaks[k + 1] > breaks[k]) integrate_piece(terms, count, breaks[k], breaks[k + 1], area, moment);
  return moment / area;
}

}  // namespace fuzzygait::fuzzy::detail
