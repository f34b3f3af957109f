#pragma once
// Physical checks of a walk, judged from the clip (as read back from motion.csv) and the terrain profile
// alone. Figures, not verdicts: tests assert thresholds on them, reports print them.
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"

namespace fuzzygait::motion {

struct PhysicalCheckSettings {
  double grounded_tolerance_m = 0.002;  // a contact point within 2 mm of the surface bears weight
  double swing_margin_fraction = 0.15;  // toe clearance ignores the first and last 15 % of a swing
};

struct PhysicalChecks {
  // Rigid segments: largest change of |hip-knee|, |knee-ankle|, |ankle-heel|, |ankle-ball|, |ball-toe|
  // from its first-frame value, over both legs and all frames.
  double max_segment_deviation_m = 0.0;
  // Deepest heel, ball, toe or ankle point below the surface (0 when none is below).
  double max_penetration_m = 0.0;
  // Per frame with contact: the lowest of the foot's heel, ball and toe above the surface; the largest.
  double max_support_float_m = 0.0;
  // A heel, ball or toe point of a contact foot within the grounded tolerance: its displacement from
  // where it was grounded, for as long as it stays grounded and the foot in contact; the largest.
  double max_contact_slide_m = 0.0;             // along the surface (2D distance)
  double max_contact_slide_horizontal_m = 0.0;  // along x only
  // Per swing (a contact gap between a toe off and a heel strike inside the clip): the lowest foot point
  // (heel, ball, toe) above the surface over the swing less its first and last 15 %; the smallest over
  // swings. +infinity when the clip has no complete swing.
  double min_swing_toe_clearance_m = 0.0;
  int swings_judged = 0;
};

PhysicalChecks check_physics(const Clip& clip, const TerrainPolyline& terrain,
                             const PhysicalCheckSettings& settings = {});

}  // namespace fuzzygait::motion
