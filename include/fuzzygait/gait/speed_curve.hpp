#pragma once
// A walk controller's speed as a function of its one metric, in closed form. A one-input additive
// controller (product implication, unbounded sum, exact centroid: sum g_i M_i / sum g_i A_i) whose input
// terms are piecewise linear (triangle, trapezoid, ramp, rectangle) is, between the terms' vertices (and
// the points where fuzzylite's 1e-6 tolerances and firing threshold switch), a ratio of two linear
// functions of the metric: (a + b u) / (1 + c u), u measured from the piece's start. The curve holds those
// pieces, fitted from the controller's own values and checked against it at build on a dense grid; a
// controller of any other form, or one the check rejects, has no curve and is evaluated as it is.
// Evaluating a curve is a table lookup, two multiply-adds and a division: no allocation, no branch per term.
#include <cstdint>
#include <optional>
#include <vector>

#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::gait {

class SpeedCurve {
 public:
  // Relative agreement with the controller the build check demands at every checked metric.
  static constexpr double kTolerance = 1e-11;

  // The curve of `controller` (compiled from `engine`, one input, one output) over [metric_min, metric_max];
  // nullopt when the engine is not of the form above or the check fails.
  static std::optional<SpeedCurve> fit(const fuzzy::Engine& engine, const fuzzy::Controller& controller,
                                       double metric_min, double metric_max);

  // The speed at `metric`, which must lie in [metric_min, metric_max].
  double operator()(double metric) const noexcept {
    const double cell = (metric - start_) * cell_scale_;
    constexpr double kLastCell = static_cast<double>(kCells);
    const std::size_t k = cell > 0.0 ? (cell < kLastCell ? static_cast<std::size_t>(cell) : kCells) : 0;
    std::uint32_t i = cell_first_[k];
    while (metric >= pieces_[i + 1].start) ++i;
    const Piece& p = pieces_[i];
    const double u = metric - p.origin;
    return (p.a + p.b * u) / (1.0 + p.c * u);
  }

  std::size_t piece_count() const { return pieces_.size() - 1; }

 private:
  struct Piece {
    double start = 0.0;   // where the piece begins: the first metric whose speed it gives
    double origin = 0.0;  // u = metric - origin (the fit's start, start to a few ulps)
    double a = 0.0, b = 0.0, c = 0.0;
  };
  static constexpr std::size_t kCells = 64;
  SpeedCurve() = default;
  template <class Speed>
  void snap_starts(Speed& speed);

  // Ascending starts; the last entry is a sentinel starting at +infinity.
  std::vector<Piece> pieces_;
  // cell_first_[k]: the piece holding the start of the k-th of kCells equal cells of the domain (and one
  // more for the domain's end), where the search for a metric in that cell begins.
  std::vector<std::uint32_t> cell_first_;
  double start_ = 0.0;
  double cell_scale_ = 0.0;
};

}  // namespace fuzzygait::gait
