// Keeping a trained controller readable (DESIGN.md, learn): after every gradient step the input terms
// are moved back onto the set an animator can read: ordered, inside the range, with positive widths.
#include <algorithm>

#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {
namespace {

// A width below a millionth of the range draws as a spike and divides by nearly zero in the gradient.
constexpr double kMinimumWidthFraction = 1e-6;
// A Bell slope near zero is a flat line at 1/2: the term would no longer say anything.
constexpr double kMinimumSlope = 1e-3;

void shift(double* p, std::size_t count, double delta) {
  for (std::size_t i = 0; i < count; ++i) p[i] += delta;
}

// Bell and Gaussian move their centre; Triangle and Trapezoid move as a whole, keeping their shape.
void set_position(TermType shape, double* p, double position) {
  const bool centred = shape == TermType::Bell || shape == TermType::Gaussian;
  shift(p, centred ? 1 : learnable_parameter_count(shape), position - term_position(shape, p));
}

// Vertices sorted, with the base at least min_width wide (widened about its middle).
void order_vertices(double* p, std::size_t count, double min_width) {
  std::sort(p, p + count);
  const double base = p[count - 1] - p[0];
  if (base >= min_width) return;
  const double grow = 0.5 * (min_width - base);
  p[0] -= grow;
  p[count - 1] += grow;
}

}  // namespace

void Network::constrain_term(std::size_t t) noexcept {
  if (!is_learnable(term_shape_[t])) return;
  const std::size_t j = term_input_[t];
  const double low = input_minimum_[j];
  const double high = input_maximum_[j];
  const double min_width = kMinimumWidthFraction * (high - low);
  double* p = &parameters_[term_offset_[t]];
  const TermType shape = term_shape_[t];
  switch (shape) {
    case TermType::Bell:
      p[1] = std::max(p[1], min_width);
      p[2] = std::max(p[2], kMinimumSlope);
      break;
    case TermType::Gaussian:
      p[1] = std::max(p[1], min_width);
      break;
    case TermType::Triangle:
    case TermType::Trapezoid:
      order_vertices(p, learnable_parameter_count(shape), min_width);
      break;
    default: break;
  }
  if (term_bounds_ == TermBounds::Range) set_position(shape, p, std::clamp(term_position(shape, p), low, high));
}

void Network::constrain_premise() noexcept {
  for (std::size_t t = 0; t < term_count(); ++t) constrain_term(t);
  // Terms keep the order they were built in: a term that overtook its left neighbour stops at it.
  for (std::size_t j = 0; j < input_count_; ++j) {
    const std::size_t* order = &input_term_order_[input_term_begin_[j]];
    const std::size_t count = input_term_begin_[j + 1] - input_term_begin_[j];
    const std::size_t* left = nullptr;
    for (std::size_t r = 0; r < count; ++r) {
      const std::size_t t = order[r];
      if (!is_learnable(term_shape_[t])) continue;
      double* p = &parameters_[term_offset_[t]];
      if (left) {
        const double floor = term_position(term_shape_[*left], &parameters_[term_offset_[*left]]);
        if (term_position(term_shape_[t], p) < floor) set_position(term_shape_[t], p, floor);
      }
      left = &order[r];
    }
  }
}

}  // namespace fuzzygait::learn
