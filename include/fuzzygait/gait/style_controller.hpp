#pragma once
// The style controller: how a set's key poses and timing follow the situation, as fuzzy rules an animator
// reads and edits ("if speed is slow then knee_loading_deg is slow", the term `slow` a constant of 14).
// A controller set's optional style.fll: one input `speed`, the dimensionless walking speed v / sqrt(g L)
// (L the leg length; Schwartz et al. 2008 give people's walk by it, 0.17 very slow to 0.69 very fast), and
// outputs named after Style's members (style.hpp), each a Takagi-Sugeno weighted average, so the engine
// evaluates it exactly and `learn` can fit it. A key style.json names keeps style.json's value (a set's own
// override), and so does one the file does not name; step_length_leg_lengths is the step at an asked speed.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/style.hpp"

namespace fuzzygait::gait {

inline constexpr double kGravityM_S2 = 9.81;
// The dimensionless speed of a walk: v / sqrt(g L).
double dimensionless_speed(double speed_m_per_s, double leg_length_m) noexcept;

class StyleController {
 public:
  // Checks the engine (one input named speed; every output a Style member, in closed form, giving a value
  // inside that member's range over the whole input range) and compiles it. file names it in messages.
  static Result<StyleController> build(const fuzzy::Engine& engine, const std::string& file);

  // `base` with every output of the controller at this dimensionless speed (clamped into the input's range),
  // but for the members named in `keep` (style.json's own keys), which stay base's.
  Style style_at(const Style& base, double speed, std::span<const std::string> keep = {}) const;
  bool sets(std::string_view member) const;  // whether an output names this Style member
  double speed_min() const { return speed_min_; }
  double speed_max() const { return speed_max_; }

 private:
  std::optional<fuzzy::Controller> controller_;  // always set once built
  std::size_t speed_input_ = 0;
  std::vector<double Style::*> members_;  // per output, the member it sets
  std::vector<std::string> names_;
  std::vector<std::pair<double, double>> ranges_;  // per output, the member's range
  double speed_min_ = 0.0, speed_max_ = 0.0;
};

}  // namespace fuzzygait::gait
