// Fitting and checking a controller's speed curve.
#include "fuzzygait/gait/speed_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "fuzzygait/fuzzy/membership.hpp"

namespace fuzzygait::gait {
namespace {

bool piecewise_linear(fuzzy::TermType type) {
  using fuzzy::TermType;
  return type == TermType::Triangle || type == TermType::Trapezoid || type == TermType::Ramp ||
         type == TermType::Rectangle;
}

// One input, one output, additive exact centroid, rules "if input is term then output is term" (any
// weight): the form whose speed is piecewise (a + b u) / (1 + c u).
bool has_curve_form(const fuzzy::Engine& engine, const fuzzy::Controller& controller) {
  if (engine.inputs.size() != 1 || engine.outputs.size() != 1) return false;
  if (controller.output_method(0) != fuzzy::OutputMethod::ExactAdditive) return false;
  for (const auto& term : engine.inputs[0].terms) {
    if (!piecewise_linear(term.type)) return false;
  }
  for (const auto& block : engine.rule_blocks) {
    for (const auto& rule : block.rules) {
      if (rule.antecedent.size() != 1 || !rule.antecedent[0].proposition.hedges.empty()) return false;
      for (const auto& conclusion : rule.consequent) {
        if (!conclusion.hedges.empty()) return false;
      }
    }
  }
  return true;
}

// Where a piece may end: every vertex, the edges of fuzzylite's 1e-6 comparison bands about it, and where
// a rising or falling edge crosses the firing threshold for each rule weight.
std::vector<double> breakpoints(const fuzzy::Engine& engine, double lo, double hi) {
  constexpr double kBand = fuzzy::ops::kEpsilon;
  std::vector<double> weights;
  for (const auto& block : engine.rule_blocks) {
    for (const auto& rule : block.rules) weights.push_back(rule.weight);
  }
  std::vector<double> points{lo, hi, engine.inputs[0].minimum, engine.inputs[0].maximum};
  for (const auto& term : engine.inputs[0].terms) {
    const auto& p = term.parameters;
    for (std::size_t k = 0; k < p.size(); ++k) {
      points.insert(points.end(), {p[k], p[k] - kBand, p[k] + kBand});
      if (k + 1 >= p.size()) continue;
      for (double w : weights) {
        const double scale = w * term.height;
        if (!(scale > 0.0)) continue;
        const double delta = (p[k + 1] - p[k]) * kBand / scale;
        points.insert(points.end(), {p[k] + delta, p[k + 1] - delta});
      }
    }
  }
  std::vector<double> inside;
  for (double x : points) {
    if (std::isfinite(x) && x >= lo && x < hi) inside.push_back(x);
  }
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  return inside;
}

struct Fit {
  double a = 0.0, b = 0.0, c = 0.0;
  double at(double u) const { return (a + b * u) / (1.0 + c * u); }
};

bool close(double curve, double reference) {
  return std::abs(curve - reference) <= SpeedCurve::kTolerance * std::max(1.0, std::abs(reference));
}

// Through three samples (u_k, f_k): the straight line through the outer two, and the ratio
// a + b u - c u f = f through all three, solved by elimination (none when the samples are collinear).
Fit line_through(const std::array<double, 3>& u, const std::array<double, 3>& f) {
  Fit line;
  line.b = (f[2] - f[0]) / (u[2] - u[0]);
  line.a = f[0] - line.b * u[0];
  return line;
}

std::optional<Fit> ratio_through(const std::array<double, 3>& u, const std::array<double, 3>& f) {
  // Rows [1, u, -u f | f]; subtract the first row from the others, then solve the 2x2 in b, c.
  const double b1 = u[1] - u[0], c1 = -(u[1] * f[1] - u[0] * f[0]), r1 = f[1] - f[0];
  const double b2 = u[2] - u[0], c2 = -(u[2] * f[2] - u[0] * f[0]), r2 = f[2] - f[0];
  const double det = b1 * c2 - b2 * c1;
  if (!(std::abs(det) > 0.0)) return std::nullopt;
  Fit ratio;
  ratio.b = (r1 * c2 - r2 * c1) / det;
  ratio.c = (b1 * r2 - b2 * r1) / det;
  ratio.a = f[0] - ratio.b * u[0] + ratio.c * u[0] * f[0];
  if (!std::isfinite(ratio.a) || !std::isfinite(ratio.b) || !std::isfinite(ratio.c)) return std::nullopt;
  return ratio;
}

}  // namespace

// Where a piece begins to the ulp: fuzzylite's threshold and tolerance comparisons switch within a few ulps
// of the computed breakpoint, decided by rounding; the start moves to the first metric at which the
// controller follows this piece rather than the one before.
template <class Speed>
void SpeedCurve::snap_starts(Speed& speed) {
  constexpr int kUlps = 8;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto value = [](const Piece& p, double m) { return (p.a + p.b * (m - p.origin)) / (1.0 + p.c * (m - p.origin)); };
  for (std::size_t i = 1; i < pieces_.size(); ++i) {
    const Piece& before = pieces_[i - 1];
    Piece& piece = pieces_[i];
    double m = piece.start;
    for (int k = 0; k < kUlps; ++k) m = std::nextafter(m, -kInf);
    for (int k = 0; k <= 2 * kUlps; ++k, m = std::nextafter(m, kInf)) {
      const double reference = speed(m);
      if (close(value(piece, m), reference) && !close(value(before, m), reference)) {
        piece.start = std::max(m, std::nextafter(before.start, kInf));
        break;
      }
    }
  }
}

std::optional<SpeedCurve> SpeedCurve::fit(const fuzzy::Engine& engine, const fuzzy::Controller& controller,
                                          double metric_min, double metric_max) {
  if (!(metric_min < metric_max) || !has_curve_form(engine, controller)) return std::nullopt;
  auto workspace = controller.make_workspace();
  auto speed = [&](double m) {
    std::array<double, 1> in{m}, out{0.0};
    controller.evaluate(in, out, workspace);
    return out[0];
  };
  const std::vector<double> starts = breakpoints(engine, metric_min, metric_max);
  SpeedCurve curve;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double start = starts[i];
    const double width = (i + 1 < starts.size() ? starts[i + 1] : metric_max) - start;
    // Fitted over t = u / width in [0, 1], where the system is well conditioned however narrow the piece.
    // A constant or linear piece makes the ratio's system singular, or fits rounding noise: of the line and
    // the ratio, the one nearer the controller at two more samples wins (the check below still decides).
    const std::array<double, 3> t{0.25, 0.5, 0.75};
    std::array<double, 3> f{};
    for (std::size_t k = 0; k < 3; ++k) f[k] = speed(start + t[k] * width);
    Fit piece = line_through(t, f);
    if (const auto ratio = ratio_through(t, f)) {
      double line_error = 0.0, ratio_error = 0.0;
      for (double probe : {0.1, 0.9}) {
        const double reference = speed(start + probe * width);
        line_error = std::max(line_error, std::abs(piece.at(probe) - reference));
        ratio_error = std::max(ratio_error, std::abs(ratio->at(probe) - reference));
      }
      // The true denominator (a sum of fired degrees times areas) is positive over the whole piece, so a
      // ratio with a pole in [0, 1] (1 + c t = 0) is a fit of noise.
      const bool line_is_exact = line_error <= 8e-16 * std::max(1.0, std::abs(f[1]));
      if (!line_is_exact && ratio->c > -1.0 && ratio_error < line_error) piece = *ratio;
    }
    curve.pieces_.push_back({start, start, piece.a, piece.b / width, piece.c / width});
  }
  curve.snap_starts(speed);
  curve.pieces_.push_back({std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0, 0.0});
  curve.start_ = metric_min;
  curve.cell_scale_ = static_cast<double>(kCells) / (metric_max - metric_min);
  for (std::size_t k = 0; k <= kCells; ++k) {
    const double cell_start = metric_min + (metric_max - metric_min) * static_cast<double>(k) / kCells;
    std::uint32_t i = 0;
    while (curve.pieces_[i + 1].start <= cell_start) ++i;
    curve.cell_first_.push_back(i);
  }
  // The check: a dense grid, every piece's inside, and each side of every start.
  std::vector<double> checks;
  constexpr int kGrid = 4096;
  for (int k = 0; k <= kGrid; ++k) checks.push_back(metric_min + (metric_max - metric_min) * k / kGrid);
  for (std::size_t i = 0; i + 1 < curve.pieces_.size(); ++i) {
    const double start = curve.pieces_[i].start;
    const double end = std::min(curve.pieces_[i + 1].start, metric_max);
    for (int k = 1; k < 16; ++k) checks.push_back(start + (end - start) * k / 16.0);
  }
  for (double m : checks) {
    if (m < metric_min || m > metric_max) continue;
    if (!close(curve(m), speed(m))) return std::nullopt;
  }
  return curve;
}

}  // namespace fuzzygait::gait
