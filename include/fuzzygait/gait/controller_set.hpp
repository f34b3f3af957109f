#pragma once
// The joint controllers of a walk: one FLL file per joint and phase (data/controllers/<set>/), each
// mapping one progress metric to a normalized joint speed (1 = the mean speed that covers the phase's
// angle in the phase's time). Immutable once loaded, so any number of characters can share one set.
//
// The fuzzy output shapes the timing and spacing (ease in and out); the tempo sets the time. For that,
// the set precomputes, per controller, the integral of 1 / speed over its metric, which says how long a
// move takes at unit rate; the character scales its rate so that each move arrives at its key time.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/frontal.hpp"
#include "fuzzygait/gait/speed_curve.hpp"
#include "fuzzygait/gait/style.hpp"
#include "fuzzygait/gait/style_controller.hpp"

namespace fuzzygait::gait {

enum class ControllerId : std::uint8_t {
  kHipSwing,     // swing thigh toward its contact angle              input delta (-1 start, 0 trunk, +1 arrival)
  kKneeLift,     // initial swing: knee flexes to its peak            input alpha (1 start .. 0 arrival)
  kKneeReach,    // terminal swing: knee extends to contact           input alpha
  kAnkleSwing,   // swing ankle: toes up for clearance, then contact  input alpha
  kBallSwing,    // swing toes back in line with the foot             input alpha
  kKneeStance,   // stance knee between the key poses of stance        input alpha
  kAnkleStance,  // stance ankle: the shank rolls over the foot        input alpha
  kFootRoll,     // loading: the foot rolls about the heel until flat  input sole_to_surface (1 .. 0)
  kHeelRise,     // terminal stance and pre-swing: the heel rises      input alpha
};
inline constexpr std::size_t kControllerCount = 9;

struct ControllerInfo {
  const char* file;        // stem of the FLL file in the set's folder
  const char* input;       // the one input variable it must have
  double metric_min;       // the metric's domain
  double metric_max;
};
const ControllerInfo& controller_info(ControllerId id);

class ControllerSet {
 public:
  // Caller-owned scratch for evaluations, one per thread.
  class Workspace {
   public:
    Workspace() = default;
    // Replaces the compiled controllers for every speed() through this workspace: a benchmark peer
    // evaluates fuzzylite engines on the same FLL files (bench_gait). Null (the default): the compiled
    // controllers. The source gets the metric already clamped into its domain and must not throw.
    using SpeedSource = double (*)(void* context, ControllerId id, double metric);
    void set_speed_source(SpeedSource source, void* context) {
      source_ = source;
      source_context_ = context;
    }

   private:
    friend class ControllerSet;
    std::vector<fuzzy::Controller::Workspace> per_controller_;
    SpeedSource source_ = nullptr;
    void* source_context_ = nullptr;
  };

  // Reads every controller's FLL file, the optional style.json, style.fll and frontal.fll from `directory`, compiles them in the
  // exact closed form and checks that each gives a positive, finite speed over its whole metric.
  static Result<ControllerSet> load(const std::filesystem::path& directory);
  // One of the shipped sets by name ("default", "light", "heavy"), compiled into the library.
  static Result<ControllerSet> load_builtin(std::string_view name);
  static bool is_builtin(std::string_view name);
  // The same from descriptions already read (file_label names them in messages); style_json_keys: the keys
  // style.json names, which the style controller leaves to it (but for the step length).
  static Result<ControllerSet> build(const std::array<fuzzy::Engine, kControllerCount>& engines,
                                     const Style& style, std::string_view file_label,
                                     std::optional<StyleController> style_controller = std::nullopt,
                                     std::vector<std::string> style_json_keys = {},
                                     std::optional<FrontalController> frontal = std::nullopt);

  Workspace make_workspace() const;

  // Normalized speed of controller `id` at `metric` (clamped into the metric's domain). No allocation.
  // From the controller's SpeedCurve where it has one (its exact closed form, checked against it at load),
  // else from the compiled controller.
  double speed(ControllerId id, double metric, Workspace& workspace) const noexcept;
  bool has_speed_curve(ControllerId id) const { return curves_[index(id)].has_value(); }
  // Integral of 1 / speed over the metric from a to b (>= 0 for a <= b): the time a move over that part
  // of the metric takes at unit rate per unit metric.
  double travel_time(ControllerId id, double a, double b) const noexcept;

  // style.json's values (the artist defaults; the key poses at the default tempo and step when the set has
  // no style controller).
  const Style& style() const { return style_; }
  // The key poses and timing at a dimensionless speed v / sqrt(g L): style() with the style controller's
  // outputs (style.fll) at that speed, or style() itself when the set has none.
  // A key style.json names stays style.json's (the set's own override), but for the step length: style.json's
  // is the step of a walk asked for no speed, the controller's the step at a speed.
  Style style_at(double speed) const {
    return style_controller_ ? style_controller_->style_at(style_, speed, style_overrides_) : style_;
  }
  // Whether a Style member follows the speed in this set (the style controller sets it, style.json does not).
  bool follows_speed(std::string_view member) const {
    return style_controller_ && style_controller_->sets(member) &&
           std::find(style_overrides_.begin(), style_overrides_.end(), member) == style_overrides_.end();
  }
  const StyleController* style_controller() const { return style_controller_ ? &*style_controller_ : nullptr; }
  // The frontal and transverse controller (frontal.fll), or null when the set has none.
  const FrontalController* frontal() const { return frontal_ ? &*frontal_ : nullptr; }
  const fuzzy::Controller& controller(ControllerId id) const { return controllers_[index(id)]; }

 private:
  static constexpr std::size_t kTableIntervals = 256;
  struct Calibration {
    double metric_min = 0.0, metric_max = 1.0;
    std::array<double, kTableIntervals + 1> cumulative{};  // integral of 1 / speed from metric_min
  };
  static std::size_t index(ControllerId id) { return static_cast<std::size_t>(id); }
  // Reads "<file>" of a set (nullopt when absent); label names the set in messages.
  using FileReader = std::optional<std::string> (*)(const void* context, const std::string& file);
  static Result<ControllerSet> load_with(FileReader read, const void* context, const std::string& label);
  double cumulative(std::size_t k, double metric) const noexcept;

  std::vector<fuzzy::Controller> controllers_;
  std::array<std::size_t, kControllerCount> input_index_{};
  std::array<std::size_t, kControllerCount> output_index_{};
  std::array<Calibration, kControllerCount> calibration_{};
  std::array<std::optional<SpeedCurve>, kControllerCount> curves_{};
  Style style_;
  std::optional<StyleController> style_controller_;
  std::vector<std::string> style_overrides_;  // the keys style.json names, but for step_length_leg_lengths
  std::optional<FrontalController> frontal_;
};

}  // namespace fuzzygait::gait
