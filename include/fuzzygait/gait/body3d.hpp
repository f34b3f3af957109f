#pragma once
// The walk's 3D body (DESIGN.md, "Beyond the sagittal plane"): the sagittal walk with the set's frontal and
// transverse motion (frontal.hpp) added around it. The pelvis tilts, turns and sways over the supporting foot;
// each foot keeps its sagittal path and roll but is set down on its own line, half the step width to its
// side, turned by the foot progression angle about a point that stays fixed while the foot stands (where its
// heel struck); each leg is then solved in 3D from its hip to its foot (the knee from the hip-to-ankle
// distance, the knee's hinge across the foot), so the hips adduct and rotate and the ankles invert as the
// geometry needs. The pelvis is lowered (or raised) just enough that no leg must reach farther than it does
// in the sagittal walk: a supporting foot stays where the sagittal walk planted it, and the stance knee
// keeps its curve. The trunk turns against the pelvis and stays level. Without a frontal controller the
// body is the sagittal one (motion::build_animated_skeleton): the legs at hip width, every new degree at 0.
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/frontal.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::gait {

struct Body3dSettings {
  // The dimensionless walking speed v / sqrt(g L) the frontal style is read at.
  double speed = 0.43;
  // The trunk's turn in the world, as a share of the pelvis's and against it (thorax counter-rotation).
  double trunk_counter_rotation = 0.5;
  // The ground's tilt across the walk (world::Terrain::cross_slope_deg): each foot stands on its line's
  // height and rolls with the surface; the pelvis stays level and the legs take up the difference.
  double cross_slope_deg = 0.0;
  // The ground along the walk, for its slopes: each foot turns out about the surface's normal where its heel
  // struck (so it rolls over heel and ball within the surface); null: about the vertical. Not owned.
  const world::Terrain* terrain = nullptr;
};

// The settings of a walk made by `gait`: its speed, and its terrain with the terrain's cross slope.
Body3dSettings body3d_settings_for(const Gait& gait);

motion::AnimatedSkeleton build_body3d(const motion::Clip& clip, const FrontalController* frontal,
                                      const Body3dSettings& settings = {});

}  // namespace fuzzygait::gait
