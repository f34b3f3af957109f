#pragma once
// The walk's joint curves against the published references, like Figs. 5 and 6 of Samyn et al. (2012):
// one panel per joint (hip, knee, ankle), 0..100 % of the stride, each leg's cycle-normalized mean curve,
// Winter's adult stride as a line and Schwartz's free-speed mean +- one standard deviation as a band.
#include <optional>
#include <string>

#include "fuzzygait/motion/cycle.hpp"
#include "fuzzygait/render/plot.hpp"

namespace fuzzygait::render {

struct GaitCurvesInput {
  std::optional<motion::JointCurves> left, right;  // a leg without a complete stride is left out
  std::string title = "Joint angles over the stride";
};

Figure gait_curves_figure(const GaitCurvesInput& input);

}  // namespace fuzzygait::render
