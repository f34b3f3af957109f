// A move: one joint from its value when a phase begins to its key value, at the speed its controller
// gives for the progress metric, scaled so that it arrives at the key time (the tempo's).
#include <cmath>

#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {
namespace {

// The paper's delta: -1 at the start, 0 where the thigh is aligned with the trunk (split), +1 at arrival;
// linear from -1 to +1 when the split is not between the two.
bool has_split(const Move& m) {
  return std::isfinite(m.split) && (m.split - m.from) * (m.to - m.split) > 0.0;
}

double delta_metric(const Move& m, double angle) {
  if (has_split(m)) {
    if ((angle - m.split) * (m.from - m.split) > 0.0) return -(angle - m.split) / (m.from - m.split);
    return (angle - m.split) / (m.to - m.split);
  }
  const double span = m.to - m.from;
  return std::abs(span) < 1e-12 ? 1.0 : -1.0 + 2.0 * (angle - m.from) / span;
}

// alpha: the share of the move still to go, 1 at the start, 0 at arrival.
double alpha_metric(const Move& m, double angle) {
  const double span = m.to - m.from;
  return std::abs(span) < 1e-12 ? 0.0 : (m.to - angle) / span;
}

}  // namespace

double move_metric(const Move& m, double value) noexcept {
  return m.controller == ControllerId::kHipSwing ? delta_metric(m, value) : alpha_metric(m, value);
}

Move Gait::make_move(ControllerId id, double from, double to, double now, double key_time,
                     double split) const noexcept {
  Move m;
  m.controller = id;
  m.from = from;
  m.to = to;
  m.split = split;
  m.key_time = key_time;
  const double duration = std::max(key_time - now, 2.0 * dt_);
  const auto& cs = *controllers_;
  double time_at_unit_rate;  // seconds the move takes at rate 1 rad/s
  if (id == ControllerId::kHipSwing) {
    if (has_split(m)) {
      time_at_unit_rate = std::abs(split - from) * cs.travel_time(id, -1.0, 0.0) +
                          std::abs(to - split) * cs.travel_time(id, 0.0, 1.0);
    } else {
      time_at_unit_rate = 0.5 * std::abs(to - from) * cs.travel_time(id, -1.0, 1.0);
    }
  } else {
    time_at_unit_rate = std::abs(to - from) * cs.travel_time(id, 0.0, 1.0);
  }
  m.rate = time_at_unit_rate / duration;  // rad/s at unit speed, toward `to`
  return m;
}

double Gait::advance_move(const Move& m, double angle, ControllerSet::Workspace& ws, double dt) const noexcept {
  const double remaining = m.to - angle;
  if (remaining == 0.0) return angle;
  const double metric = move_metric(m, angle);
  const double step = controllers_->speed(m.controller, metric, ws) * m.rate * dt;
  // Toward the key value and never past it: "stay" once there.
  if (step >= std::abs(remaining)) return m.to;
  return angle + (remaining > 0.0 ? step : -step);
}

}  // namespace fuzzygait::gait
