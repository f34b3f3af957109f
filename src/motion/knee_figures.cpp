#include "fuzzygait/motion/knee_figures.hpp"

#include "fuzzygait/motion/curves_csv.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/gait_metrics.hpp"

namespace fuzzygait::motion {

KneeFigures knee_figures(const Clip& clip) {
  const auto events = events_from_contacts(clip);
  const auto legs = leg_curves(clip, events);
  const auto metrics = measure_gait(clip, events);
  KneeFigures f;
  for (std::size_t k = 0; k < f.knee.size(); ++k) f.knee[k] = 0.5 * (legs[0].knee[k] + legs[1].knee[k]);
  f.stance_percent = 50.0 * (metrics.stance_fraction[0] + metrics.stance_fraction[1]);
  f.swing_peak_deg = 0.5 * (metrics.swing_knee_peak_deg[0] + metrics.swing_knee_peak_deg[1]);
  return f;
}

}  // namespace fuzzygait::motion
