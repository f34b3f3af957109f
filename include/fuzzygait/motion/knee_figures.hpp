#pragma once
// What a trained walk and its capture are compared by: the knee over the cycle,
// the mean of both legs over the steady strides, with the stance share and the swing knee peak (the medians
// per stride, as `analyze` reports them). Events come from the clip's contacts.
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/cycle.hpp"

namespace fuzzygait::motion {

struct KneeFigures {
  CycleCurve knee{};
  double stance_percent = 0.0, swing_peak_deg = 0.0;
};

KneeFigures knee_figures(const Clip& clip);

}  // namespace fuzzygait::motion
