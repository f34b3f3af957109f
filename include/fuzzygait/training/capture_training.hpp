#pragma once
// From a capture to a controller set, as a library (what `fuzzygait train` runs). The style (tempo, step length
// relative to leg length, stance share, the knee's key poses and its swing peak's timing) is measured on the
// capture's steady strides; the swing controllers are fitted by hybrid learning to the normalized speed profile
// of what they drive in the walk, read with the walk's own metric (gait::move_metric): knee_lift and
// knee_reach to the swing foot's lift above the straight path from lift-off to touchdown (the ankle's),
// hip_swing to the ankle's progress along it. Then the walk calibration (train_calibration.hpp) walks the set
// and picks the parameters that act through the whole walk, and whether the fitted hip_swing or the starting
// set's makes the walk follow the capture closer. A reference stride table (Winter's) is a capture too.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/style.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/training/set_files.hpp"

namespace fuzzygait::training {

// A reference stride table carries no timing of its own: Winter's (winter2009_stride.csv's header).
struct StrideTiming {
  double toe_off_percent = 61.0, stride_s = 0.987, stride_length_m = 1.414, leg_length_m = 0.80;
};
// A table (`percent_stride` and `knee_flexion_deg` columns, `#` comments) as a clip of identical strides:
// the right leg as tabulated, the left half a stride later, contact until toe off, the root moving at the
// stride's speed. No positions: the style is measured, the swing fit needs a capture.
Result<motion::Clip> clip_from_stride_table(const std::filesystem::path& path, const StrideTiming& timing = {});

struct CaptureTrainingOptions {
  std::size_t epochs = 50;  // hybrid learning per swing controller
  double step_size = 0.01;
  bool calibrate = true;    // walk the set to calibrate (a capture; a stride table has no foot path to follow)
};

struct TrainedSet {
  std::array<std::string, gait::kControllerCount> fll;  // per ControllerId
  gait::Style style;                                     // style.json: every key
  std::optional<std::string> style_fll;                  // the starting set's style controller, kept
  std::optional<std::string> frontal_fll;                // the starting set's frontal controller, kept
  std::string report;                                    // report.txt
  std::size_t strides = 0;                               // steady strides measured
  int broken_limits = 0;  // of the calibrated walks (0: within every limit, with margins)
  // Several captures: style_fll is the trained style controller (every key by speed) and style.json should
  // carry only the tempo and step of a walk asked for no speed (style's), or it would override it.
  bool follows_speed = false;
};

Result<TrainedSet> train_from_clip(const motion::Clip& capture, const SetFiles& from,
                                   const CaptureTrainingOptions& options = {});

// Several captures of one walker at different speeds: the swing controllers learn from all their swings,
// each capture calibrates its own style with them, and the style controller interpolates those styles by
// speed (terms at the captures' v / sqrt(g L)). One capture: train_from_clip.
struct NamedCapture {
  std::string name;  // in messages and the report
  const motion::Clip* clip = nullptr;
};
Result<TrainedSet> train_from_clips(const std::vector<NamedCapture>& captures, const SetFiles& from,
                                    const CaptureTrainingOptions& options = {});

// Writes the set into `folder` (created if missing) as `walk --controllers` reads it: the FLL files, style.json
// (every key for one capture; only the tempo and step of a walk asked for no speed when the style follows the
// speed), style.fll when it has one, and `report` as report.txt. Each file is written whole or not at all;
// the problem in words, or "".
std::string write_trained_set(const TrainedSet& trained, const std::filesystem::path& folder,
                              const std::string& report);

}  // namespace fuzzygait::training
