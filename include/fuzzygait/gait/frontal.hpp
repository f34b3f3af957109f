#pragma once
// The frontal and transverse controller of a set (its optional frontal.fll): how the pelvis tilts (obliquity),
// turns (rotation) and sways over the supporting foot through the stride, and where the feet go across the
// walk (step width, foot progression), as rules an animator reads ("if phase is loading then
// pelvis_obliquity is at_loading"). Two inputs: `phase`, where one side is in its stride (0 at its heel
// strike, 1 at the next), and `speed`, the dimensionless walking speed v / sqrt(g L). Outputs, each a closed
// form (Takagi-Sugeno weighted average, or an additive Mamdani with the exact centroid):
//   pelvis_obliquity, pelvis_rotation, pelvis_shift   over phase, -1..1: the shape of each through the stride
//   obliquity_peak_deg, rotation_peak_deg             over speed: how far the pelvis tilts and turns
//   shift_peak_leg_lengths                            over speed: how far it sways to each side
//   step_width_leg_lengths, foot_progression_deg      over speed: heel centre to heel centre; + toes in
// The 3D body (body3d.hpp) reads it; a set without the file walks with the sagittal body's legs at hip width.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::gait {

// The frontal style at one speed: what the speed outputs give.
struct FrontalStyle {
  double obliquity_peak_deg = 0.0;
  double rotation_peak_deg = 0.0;
  double shift_peak_leg_lengths = 0.0;
  double step_width_leg_lengths = 0.0;
  double foot_progression_deg = 0.0;
};

// One side's shape at its phase, each -1..1: + this side up, this side forward, the pelvis over this side.
struct FrontalShape {
  double obliquity = 0.0;
  double rotation = 0.0;
  double shift = 0.0;
};

class FrontalController {
 public:
  // Checks the engine (inputs phase and speed, every output above present once and in closed form, each
  // inside its range over the whole of its input) and compiles it. file names it in messages.
  static Result<FrontalController> build(const fuzzy::Engine& engine, const std::string& file);

  FrontalStyle style_at(double speed) const;
  // The shape at phase (wrapped into [0, 1)): the rules evaluated. No allocation: the caller's workspace.
  FrontalShape shape_at(double phase, fuzzy::Controller::Workspace& workspace) const noexcept;
  // The same shape from its samples, what the 3D body reads every frame: shape_at at kShapeSamples phases
  // evaluated once at build, a periodic cubic (Catmull-Rom) between them. On the shipped sets within 2e-5
  // of shape_at (a ten-thousandth of a degree of pelvis tilt), and in the last sample before the stride's
  // end easing over the rules' own small step back to the start; a few nanoseconds where the rules (a
  // Gaussian term per gait phase) take a hundred and fifty.
  FrontalShape curve_at(double phase) const noexcept;
  static constexpr std::size_t kShapeSamples = 512;
  fuzzy::Controller::Workspace make_workspace() const { return controller_->make_workspace(); }

 private:
  static constexpr std::size_t kOutputCount = 8;
  std::optional<fuzzy::Controller> controller_;  // always set once built
  std::vector<FrontalShape> samples_;  // kShapeSamples, at phase k / kShapeSamples
  std::size_t phase_input_ = 0, speed_input_ = 0;
  std::array<std::size_t, kOutputCount> output_{};  // per output of the list above, its index in the engine
  double speed_min_ = 0.0, speed_max_ = 1.0;
};

}  // namespace fuzzygait::gait
