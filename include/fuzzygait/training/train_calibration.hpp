#pragma once
// Training's calibration by walking (train_from_clip): the style parameters whose effect on the knee curve
// goes through the whole walk (the pelvis at contact, the knee the plan lands with, the lift's timing and
// clearance) are chosen by walking the trained set and comparing its knee curve with the capture's, within
// the limits on trained walks (stance share, swing knee peak) and the walk's physical checks. Nothing is fitted by hand to a
// clip: every capture picks its own values from the same candidates.
#include <array>
#include <iosfwd>

#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/style.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/knee_figures.hpp"

namespace fuzzygait::training {

// How a candidate style walks, judged against the capture: the RMSE (mean over the bodies walked), and
// how many of the limits it breaks (0: a walk within them, with a margin).
struct WalkScore {
  double rmse_deg = 0.0;
  int broken_limits = 0;
  bool better_than(const WalkScore& other) const {
    return broken_limits != other.broken_limits ? broken_limits < other.broken_limits
                                                : rmse_deg < other.rmse_deg;
  }
};

// Walks the engines with `style` on level ground with the capture's body and with a 1.75 m body (what
// `fuzzygait walk` uses unless told), and scores the walks against the capture's figures: the mean RMSE of
// the two walks (events from the walk's contacts) plus the 1.75 m walk's as `analyze` sees its
// motion.bvh (events found from the feet, as in the capture).
WalkScore score_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                      const gait::Style& style, const motion::Clip& capture,
                      const motion::KneeFigures& target);

// Coordinate search from the measured style over the calibrated parameters; writes what it chose to
// `report`.
struct Calibrated {
  gait::Style style;
  WalkScore score;
};
Calibrated calibrate_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                           const gait::Style& measured, const motion::Clip& capture, std::ostream& report);

}  // namespace fuzzygait::training
