#pragma once
// The walk's 3D body (DESIGN.md, "Beyond the sagittal plane"): the sagittal walk with the set's frontal and
// transverse motion (frontal.hpp) added around it, frame by frame. The pelvis tilts, turns and sways over
// the supporting foot; each foot keeps its sagittal path and roll but is set down on its own line, half the
// step width to its side, turned by the foot progression angle about the ground's normal through a point
// that stays fixed while the foot stands (where its heel struck; so on a slope it rolls within the
// surface) and, in the air, eases over to the heel and its next footstep's normal for the landing; each
// leg is then solved in 3D from its hip to its foot (the knee from the hip-to-ankle distance, the knee's
// hinge across the foot), so the hips adduct and rotate and the ankles invert as the geometry needs. The
// pelvis is lowered (or raised) just enough that no leg must reach farther than it does in the sagittal
// walk: a supporting foot stays where the sagittal walk planted it, and the stance knee keeps its curve.
// The trunk turns against the pelvis and stays level. Without a frontal controller the body is the
// sagittal one (motion::build_animated_skeleton): the legs at hip width, every new degree at 0.
//
// The motion is causal: each frame's pose needs only that frame and the small Body3dState the frames
// before it left, so a crowd poses every character in 3D as it steps it (Crowd), bit for bit as a single
// walk's motion.bvh, motion.glb and motion3d.csv (build_body3d runs the same Body3d over the clip).
// Where the stride's timing is not yet known it is predicted from the last step (or the gait's step
// period before the first): the stride phase runs on from the last heel strike at the last stride's pace.
#include <array>
#include <cstdint>
#include <limits>

#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/frontal.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"

namespace fuzzygait::gait {

struct Body3dSettings {
  // The dimensionless walking speed v / sqrt(g L) the frontal style is read at.
  double speed = 0.43;
  // The trunk's turn in the world, as a share of the pelvis's and against it (thorax counter-rotation).
  double trunk_counter_rotation = 0.5;
  // The ground's tilt across the walk (world::Terrain::cross_slope_deg): each foot stands on its line's
  // height and rolls with the surface; the pelvis stays level and the legs take up the difference.
  double cross_slope_deg = 0.0;
  // The walk's step period (Gait::step_period_s): the pace the stride is predicted at until it is measured.
  double step_period_s = 0.55;
  // The path the walk is bent onto (world::Terrain::path; not owned), or null: straight ahead along +x.
  // The sagittal walk's x is the arc length along it: the pelvis turns with the path's heading under it,
  // each foot with the heading at its own pivot (so a standing foot stays put), the trunk leads a little.
  const world::Path* path = nullptr;
};

// The settings of a walk made by `gait`: its speed, step period, its terrain's cross slope and path.
Body3dSettings body3d_settings_for(const Gait& gait);

// What one side carries from frame to frame.
struct Body3dSide {
  motion::Vec3 pivot;       // standing: the point the foot turns about, fixed in the world
  motion::Vec3 up{0.0, 1.0, 0.0};  // standing: the ground's normal it turns about; in the air: as it left
  motion::Vec3 lift_off;    // in the air: pivot - heel as the foot left the ground, eased away over the swing
  double strike_s = std::numeric_limits<double>::quiet_NaN();  // its last heel strike (NaN: none yet)
  double stride_s = 0.0;    // from the heel strike before it (0: not measured yet)
  double off_s = 0.0;       // when it last left the ground
  std::uint8_t standing = 0;
  std::uint8_t padding_[7]{};  // named and zeroed, as CharacterState's
};

// One character's 3D body between frames: a small plain struct.
struct Body3dState {
  std::array<Body3dSide, 2> sides;
  double start_s = std::numeric_limits<double>::quiet_NaN();  // the first frame's time (NaN: none yet)
  double last_strike_s = std::numeric_limits<double>::quiet_NaN();  // either side's
  double step_s = 0.0;      // the last step, heel strike to heel strike (0: not measured yet)
};

// The immutable 3D body of one gait: its skeleton, frontal controller (not owned; may be null) and style.
class Body3d {
 public:
  Body3d(const body::SegmentLengths& body, const FrontalController* frontal, const Body3dSettings& settings);

  // The pose of `frame`, the next frame of the walk (frames in order, from its first). No allocation.
  void pose(Body3dState& state, const motion::Frame& frame, motion::SkeletonPose& out) const noexcept;
  // The skeleton the poses are of (joints, indices, heel point; no frames).
  const motion::AnimatedSkeleton& skeleton() const { return skeleton_; }
  // False: the sagittal body (no frontal controller, level across).
  bool three_d() const { return three_d_; }

 private:
  struct Legs;
  void place_feet(Body3dState& state, const motion::Frame& frame, Legs& legs) const noexcept;

  motion::AnimatedSkeleton skeleton_;
  body::SegmentLengths body_;
  const FrontalController* frontal_ = nullptr;
  FrontalStyle style_;
  Body3dSettings settings_;
  double half_hip_ = 0.0;
  motion::Mat3 roll_;  // the cross slope's
  double tan_cross_ = 0.0, cos_toe_out_ = 1.0, sin_toe_out_ = 0.0;
  bool three_d_ = false;
};

// The clip's 3D body: Body3d over every frame of the clip, as BVH, glTF and motion3d.csv write it.
motion::AnimatedSkeleton build_body3d(const motion::Clip& clip, const FrontalController* frontal,
                                      const Body3dSettings& settings = {});

}  // namespace fuzzygait::gait
