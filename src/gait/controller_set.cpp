// Loading, checking and calibrating a walk's controller set.
#include "fuzzygait/gait/controller_set.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/builtin_controllers.hpp"

namespace fuzzygait::gait {
namespace {

constexpr std::array<ControllerInfo, kControllerCount> kControllers{{
    {"hip_swing", "delta", -1.0, 1.0},
    {"knee_lift", "alpha", 0.0, 1.0},
    {"knee_reach", "alpha", 0.0, 1.0},
    {"ankle_swing", "alpha", 0.0, 1.0},
    {"ball_swing", "alpha", 0.0, 1.0},
    {"knee_stance", "alpha", 0.0, 1.0},
    {"ankle_stance", "alpha", 0.0, 1.0},
    {"foot_roll", "sole_to_surface", 0.0, 1.0},
    {"heel_rise", "alpha", 0.0, 1.0},
}};

constexpr const char* kOutputName = "velocity";
// A speed this low would stall a joint for ever; every part of a metric must move at least this fast.
constexpr double kMinSpeed = 0.02;

std::string fmt(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// A set's optional controller file (style.fll, frontal.fll): absent, none; else read and built by T::build,
// or every problem added to `problems`.
template <typename T>
std::optional<T> optional_controller(const std::optional<std::string>& text, const std::string& file,
                                     Diagnostics& problems) {
  if (!text) return std::nullopt;
  auto engine = fuzzy::read_fll(*text, file);
  if (!engine) {
    problems.insert(problems.end(), engine.errors().begin(), engine.errors().end());
    return std::nullopt;
  }
  auto built = T::build(*engine, file);
  if (!built) {
    problems.insert(problems.end(), built.errors().begin(), built.errors().end());
    return std::nullopt;
  }
  return std::move(built).value();
}

}  // namespace

const ControllerInfo& controller_info(ControllerId id) { return kControllers[static_cast<std::size_t>(id)]; }

Result<ControllerSet> ControllerSet::load_with(FileReader read, const void* context, const std::string& label) {
  std::array<fuzzy::Engine, kControllerCount> engines;
  Diagnostics problems;
  for (std::size_t k = 0; k < kControllerCount; ++k) {
    const std::string file = std::string(kControllers[k].file) + ".fll";
    const auto text = read(context, file);
    if (!text) {
      problems.push_back({label + "/" + file, 0, 0, "missing: every controller set needs this file"});
      continue;
    }
    auto engine = fuzzy::read_fll(*text, label + "/" + file);
    if (!engine) {
      problems.insert(problems.end(), engine.errors().begin(), engine.errors().end());
      continue;
    }
    engines[k] = std::move(engine).value();
  }
  Style style;
  std::vector<std::string> style_keys;
  if (const auto text = read(context, "style.json")) {
    auto parsed = read_style_json(*text, label + "/style.json", {}, &style_keys);
    if (!parsed) {
      problems.insert(problems.end(), parsed.errors().begin(), parsed.errors().end());
    } else {
      style = parsed.value();
    }
  }
  auto style_controller = optional_controller<StyleController>(read(context, "style.fll"), label + "/style.fll", problems);
  auto frontal = optional_controller<FrontalController>(read(context, "frontal.fll"), label + "/frontal.fll", problems);
  if (!problems.empty()) return problems;
  return build(engines, style, label, std::move(style_controller), std::move(style_keys), std::move(frontal));
}

Result<ControllerSet> ControllerSet::load(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    return Diagnostics{{directory.string(), 0, 0, "not a folder of controllers (expected hip_swing.fll, ...)"}};
  }
  auto read = [](const void* context, const std::string& file) -> std::optional<std::string> {
    const auto path = *static_cast<const std::filesystem::path*>(context) / file;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  return load_with(read, &directory, directory.string());
}

bool ControllerSet::is_builtin(std::string_view name) {
  for (const auto& f : builtin_controller_files()) {
    if (f.path.substr(0, f.path.find('/')) == name) return true;
  }
  return false;
}

Result<ControllerSet> ControllerSet::load_builtin(std::string_view name) {
  if (!is_builtin(name)) return Diagnostics{{std::string(name), 0, 0, "no such built-in controller set (default, light, heavy)"}};
  auto read = [](const void* context, const std::string& file) -> std::optional<std::string> {
    const std::string wanted = *static_cast<const std::string*>(context) + "/" + file;
    for (const auto& f : builtin_controller_files()) {
      if (f.path == wanted) return std::string(f.text);
    }
    return std::nullopt;
  };
  const std::string set_name(name);
  return load_with(read, &set_name, "data/controllers/" + set_name);
}

Result<ControllerSet> ControllerSet::build(const std::array<fuzzy::Engine, kControllerCount>& engines,
                                           const Style& style, std::string_view file_label,
                                           std::optional<StyleController> style_controller,
                                           std::vector<std::string> style_json_keys,
                                           std::optional<FrontalController> frontal) {
  ControllerSet set;
  set.style_ = style;
  set.style_controller_ = std::move(style_controller);
  set.frontal_ = std::move(frontal);
  std::erase(style_json_keys, "step_length_leg_lengths");
  set.style_overrides_ = std::move(style_json_keys);
  Diagnostics problems;
  for (std::size_t k = 0; k < kControllerCount; ++k) {
    const auto& info = kControllers[k];
    const std::string file = std::string(file_label) + "/" + info.file + ".fll";
    const auto& engine = engines[k];
    const auto input = engine.input_index(info.input);
    const auto output = engine.output_index(kOutputName);
    if (!input || engine.inputs.size() != 1) {
      problems.push_back({file, 0, 0, std::string("expected exactly one input variable, named ") + info.input});
    }
    if (!output || engine.outputs.size() != 1) {
      problems.push_back({file, 0, 0, std::string("expected exactly one output variable, named ") + kOutputName});
    }
    if (!input || !output || engine.inputs.size() != 1 || engine.outputs.size() != 1) continue;
    auto built = fuzzy::Controller::build(engine, {.exact = true});
    if (!built) {
      for (auto d : built.errors()) {
        if (d.file.empty()) d.file = file;
        problems.push_back(std::move(d));
      }
      continue;
    }
    set.controllers_.push_back(std::move(built).value());
    set.input_index_[k] = *input;
    set.output_index_[k] = *output;
  }
  if (!problems.empty()) return problems;

  // Calibration: sample each speed profile and integrate 1 / speed (midpoint rule per interval).
  auto workspace = set.make_workspace();
  for (std::size_t k = 0; k < kControllerCount; ++k) {
    const auto& info = kControllers[k];
    auto& cal = set.calibration_[k];
    cal.metric_min = info.metric_min;
    cal.metric_max = info.metric_max;
    const double width = (cal.metric_max - cal.metric_min) / static_cast<double>(kTableIntervals);
    cal.cumulative[0] = 0.0;
    for (std::size_t i = 0; i <= kTableIntervals; ++i) {
      // Check the profile at the samples and integrate between them.
      const double at = cal.metric_min + width * static_cast<double>(i);
      const double mid = at + 0.5 * width;
      for (double m : {at, i < kTableIntervals ? mid : at}) {
        const double v = set.speed(static_cast<ControllerId>(k), m, workspace);
        if (!std::isfinite(v) || v < kMinSpeed) {
          problems.push_back({std::string(file_label) + "/" + info.file + ".fll", 0, 0,
                              std::string(kOutputName) + " must be at least " + fmt(kMinSpeed) + " for every " +
                                  info.input + " in [" + fmt(info.metric_min) + ", " + fmt(info.metric_max) +
                                  "]; at " + info.input + " = " + fmt(m) + " it is " + fmt(v) +
                                  " (no rule fires there, or its term is at zero speed)"});
          break;
        }
      }
      if (!problems.empty()) break;
      if (i < kTableIntervals) {
        const double v = set.speed(static_cast<ControllerId>(k), mid, workspace);
        cal.cumulative[i + 1] = cal.cumulative[i] + width / v;
      }
    }
  }
  if (!problems.empty()) return problems;
  // After the calibration, which checks the controllers themselves.
  for (std::size_t k = 0; k < kControllerCount; ++k) {
    set.curves_[k] = SpeedCurve::fit(engines[k], set.controllers_[k], kControllers[k].metric_min, kControllers[k].metric_max);
  }
  return set;
}

ControllerSet::Workspace ControllerSet::make_workspace() const {
  Workspace ws;
  ws.per_controller_.reserve(controllers_.size());
  for (const auto& c : controllers_) ws.per_controller_.push_back(c.make_workspace());
  return ws;
}

double ControllerSet::speed(ControllerId id, double metric, Workspace& workspace) const noexcept {
  const std::size_t k = index(id);
  const auto& cal = calibration_[k];
  const double m = metric < cal.metric_min ? cal.metric_min : (metric > cal.metric_max ? cal.metric_max : metric);
  if (workspace.source_) return workspace.source_(workspace.source_context_, id, m);
  if (const auto& curve = curves_[k]) return (*curve)(m);
  std::array<double, 1> in{m};
  std::array<double, 1> out{0.0};
  // The sets are checked to have one input and one output, so both indices are 0.
  controllers_[k].evaluate(in, out, workspace.per_controller_[k]);
  return out[0];
}

double ControllerSet::cumulative(std::size_t k, double metric) const noexcept {
  const auto& cal = calibration_[k];
  const double u = (metric - cal.metric_min) / (cal.metric_max - cal.metric_min) * static_cast<double>(kTableIntervals);
  if (!(u > 0.0)) return 0.0;
  if (u >= static_cast<double>(kTableIntervals)) return cal.cumulative[kTableIntervals];
  const auto i = static_cast<std::size_t>(u);
  const double f = u - static_cast<double>(i);
  return cal.cumulative[i] + f * (cal.cumulative[i + 1] - cal.cumulative[i]);
}

double ControllerSet::travel_time(ControllerId id, double a, double b) const noexcept {
  const std::size_t k = index(id);
  return cumulative(k, b) - cumulative(k, a);
}

}  // namespace fuzzygait::gait
