#include "viewer_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/gait/builtin_controllers.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/world/scene.hpp"

namespace fuzzygait::viewer {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> read_builtin(const std::string& set, const std::string& file) {
  for (const auto& f : gait::builtin_controller_files())
    if (f.path == set + "/" + file) return std::string(f.text);
  return std::nullopt;
}

std::optional<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

world::SceneDescription scene_for(const TerrainChoice& t) {
  if (t.kind == TerrainKind::kScene && t.scene) return *t.scene;
  world::SceneDescription scene;
  scene.segments.push_back(world::flat_segment(2.0));
  if (t.kind == TerrainKind::kSlope) scene.segments.push_back(world::slope_segment(t.slope_deg, 1000.0));
  if (t.kind == TerrainKind::kStairs) {
    scene.segments.push_back(world::stairs_segment(t.rise_m, t.run_m, t.count));
    scene.segments.push_back(world::flat_segment(20.0));
  }
  if (t.kind == TerrainKind::kFlat) scene.segments.push_back(world::flat_segment(1000.0));
  return scene;
}

}  // namespace

Result<ControllerDescriptions> read_controller_descriptions(const std::string& source) {
  const bool builtin = gait::ControllerSet::is_builtin(source);
  if (!builtin && !fs::is_directory(source))
    return Diagnostics{{source, 0, 0, "not a built-in controller set (default, light, heavy) nor a folder"}};
  ControllerDescriptions descriptions;
  descriptions.label = builtin ? "data/controllers/" + source : source;
  auto read = [&](const std::string& file) { return builtin ? read_builtin(source, file) : read_file(fs::path(source) / file); };
  Diagnostics problems;
  for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
    const std::string file = std::string(gait::controller_info(static_cast<gait::ControllerId>(k)).file) + ".fll";
    const auto text = read(file);
    if (!text) {
      problems.push_back({descriptions.label + "/" + file, 0, 0, "missing: every controller set needs this file"});
      continue;
    }
    auto engine = fuzzy::read_fll(*text, descriptions.label + "/" + file);
    if (!engine) {
      problems.insert(problems.end(), engine.errors().begin(), engine.errors().end());
      continue;
    }
    descriptions.engines[k] = std::move(engine).value();
  }
  if (const auto text = read("style.json")) {
    descriptions.style_json = *text;
    auto style = gait::read_style_json(*text, descriptions.label + "/style.json", {}, &descriptions.style_json_keys);
    if (!style) {
      problems.insert(problems.end(), style.errors().begin(), style.errors().end());
    } else {
      descriptions.style = *style;
    }
  }
  for (auto [name, kept] : {std::pair{"style.fll", &descriptions.style_fll}, {"frontal.fll", &descriptions.frontal_fll}}) {
    const auto text = read(name);
    if (!text) continue;
    *kept = *text;
    if (auto engine = fuzzy::read_fll(*text, descriptions.label + "/" + name); !engine)
      problems.insert(problems.end(), engine.errors().begin(), engine.errors().end());
  }
  if (!problems.empty()) return problems;
  return descriptions;
}

Result<ViewerModel> ViewerModel::create(ControllerDescriptions controllers, const WalkChoice& walk) {
  ViewerModel model;
  model.controllers_ = std::move(controllers);
  model.choice_ = walk;
  auto problems = model.rebuild();
  if (!problems.empty()) return problems;
  return model;
}

namespace {

// A set's optional controller (style.fll, frontal.fll) from the text kept: none where there is none.
template <typename Controller>
Diagnostics build_optional(const std::optional<std::string>& text, const std::string& file,
                           std::optional<Controller>& built) {
  if (!text) return {};
  auto engine = fuzzy::read_fll(*text, file);
  if (!engine) return engine.errors();
  auto controller = Controller::build(*engine, file);
  if (!controller) return controller.errors();
  built.emplace(std::move(controller).value());
  return {};
}

}  // namespace

Diagnostics ViewerModel::rebuild() {
  std::optional<gait::StyleController> by_speed;
  if (auto problems = build_optional(controllers_.style_fll, controllers_.label + "/style.fll", by_speed);
      !problems.empty())
    return problems_ = problems;
  std::optional<gait::FrontalController> frontal;
  if (auto problems = build_optional(controllers_.frontal_fll, controllers_.label + "/frontal.fll", frontal);
      !problems.empty())
    return problems_ = problems;
  auto set = gait::ControllerSet::build(controllers_.engines, controllers_.style, controllers_.label,
                                        std::move(by_speed), controllers_.style_json_keys, std::move(frontal));
  if (!set) return problems_ = set.errors();
  auto terrain = world::Terrain::build(scene_for(choice_.terrain));
  if (!terrain) return problems_ = terrain.errors();
  problems_ = simulate(set.value(), terrain.value());
  if (problems_.empty()) set_.emplace(std::move(set).value());
  return problems_;
}

Diagnostics ViewerModel::simulate(const gait::ControllerSet& set, const world::Terrain& terrain) {
  auto body = body::build_segments_from_height(choice_.height_m);
  if (!body) return body.errors();
  gait::WalkSettings settings;
  settings.body = *body;
  settings.step_length_m = choice_.step_length_m;
  settings.tempo_steps_per_min = choice_.tempo_steps_per_min;
  settings.speed_m_per_s = choice_.speed_m_per_s;
  // A speed with both a step and a tempo: the speed wins, as the slider last moved would suggest.
  if (settings.speed_m_per_s > 0.0 && settings.step_length_m > 0.0) settings.tempo_steps_per_min = 0.0;
  settings.knee_lift = choice_.knee_lift;
  settings.toe_clearance_m = choice_.toe_clearance_m;
  auto gait = gait::Gait::build(settings, terrain, set);
  if (!gait) return gait.errors();
  // As gait::simulate_walk samples a walk, keeping each frame's footstep target as well.
  motion::Clip clip;
  clip.fps = choice_.fps;
  clip.body = gait->body();
  std::vector<Vec2> targets;
  auto workspace = set.make_workspace();
  auto state = gait->start({});
  // Along a path the walk goes to its end, as `fuzzygait walk` does.
  const int steps = terrain.path() ? gait::steps_to_path_end(gait.value(), *terrain.path(), 0.0) : choice_.steps;
  const double time_limit = 2.0 * gait->step_period_s() * (steps + 2) + 2.0;
  const double frame_period = 1.0 / choice_.fps;
  auto emit = [&] {
    auto frame = gait->frame(state);
    frame.time_s = static_cast<double>(clip.frames.size()) * frame_period;
    clip.frames.push_back(frame);
    targets.push_back(state.target.point);
  };
  emit();
  while (state.steps < static_cast<std::uint32_t>(steps) && state.time_s < time_limit) {
    gait->step(state, workspace);
    // The same frame times as simulate_walk (to its tolerance): the viewer shows the frames the command
    // line writes, not frames one internal step late where the steps' sum rounds below a frame's time.
    while (state.time_s >= static_cast<double>(clip.frames.size()) * frame_period - gait::kFrameTimeToleranceS) emit();
  }
  double x0 = clip.frames.front().root.x, x1 = x0;
  for (const auto& frame : clip.frames)
    for (const auto& leg : frame.legs)
      for (Vec2 p : {leg.heel, leg.toe}) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
      }
  terrain_vertices_ = terrain.vertices_between(x0 - 5.0, x1 + 5.0);  // beyond what the camera shows
  if (terrain.path()) {
    gait::end_at_path_end(*terrain.path(), clip);
    targets.resize(clip.frames.size());
  }
  const auto body3d = gait::build_body3d(clip, set.frontal(), gait::body3d_settings_for(gait.value()));
  motion3d_ = motion::motion3d_of(clip, body3d);
  path_line_.clear();
  if (const world::Path* path = terrain.path()) {
    for (double s = 0.0;; s = std::min(s + 0.05, path->length_m())) {
      const world::PathPoint p = path->at(s);
      path_line_.push_back({p.x_m, terrain.height_at(0.0), p.z_m});
      if (s >= path->length_m()) break;
    }
  }
  // The ground as `fuzzygait walk` writes ground.obj.
  ground_ = terrain.path() ? motion::level_ground_under(motion3d_, terrain.height_at(0.0))
                           : motion::ground_mesh(terrain_vertices_, std::max(1.0, clip.body.leg_length_m()),
                                                 terrain.cross_slope_deg());
  clip_ = std::move(clip);
  targets_ = std::move(targets);
  time_s_ = std::min(time_s_, clip_.frames.back().time_s);
  return {};
}

bool ViewerModel::set_term_parameter(gait::ControllerId id, bool output, std::size_t term, std::size_t parameter,
                                     double value) {
  auto& engine = controllers_.engines[static_cast<std::size_t>(id)];
  if (output ? engine.outputs.empty() : engine.inputs.empty()) return false;
  fuzzy::Variable& variable = output ? static_cast<fuzzy::Variable&>(engine.outputs[0])
                                     : static_cast<fuzzy::Variable&>(engine.inputs[0]);
  if (term >= variable.terms.size() || parameter >= variable.terms[term].parameters.size()) return false;
  if (std::isfinite(variable.minimum) && std::isfinite(variable.maximum) &&
      variable.terms[term].type != fuzzy::TermType::Gaussian && variable.terms[term].type != fuzzy::TermType::Bell) {
    // A term's points may reach a little past the range (shoulders such as -0.5 0 0.5), never far.
    const double span = variable.maximum - variable.minimum;
    value = std::clamp(value, variable.minimum - span, variable.maximum + span);
  }
  variable.terms[term].parameters[parameter] = value;
  return true;
}

std::string ViewerModel::save_controllers(const fs::path& folder) const {
  for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
    const std::string file = std::string(gait::controller_info(static_cast<gait::ControllerId>(k)).file) + ".fll";
    const std::string error = io::write_file_atomically(folder / file, fuzzy::write_fll(controllers_.engines[k]));
    if (!error.empty()) return error;
  }
  for (auto [name, kept] : {std::pair{"style.fll", &controllers_.style_fll}, {"frontal.fll", &controllers_.frontal_fll}}) {
    if (!*kept) continue;
    const std::string error = io::write_file_atomically(folder / name, **kept);
    if (!error.empty()) return error;
  }
  if (controllers_.style_json) return io::write_file_atomically(folder / "style.json", *controllers_.style_json);
  return {};
}

void ViewerModel::advance(double seconds) {
  if (!playing || clip_.frames.empty()) return;
  const double duration = clip_.frames.back().time_s;
  time_s_ += seconds * playback_speed;
  if (time_s_ > duration) time_s_ = duration > 0 ? std::fmod(time_s_, duration) : 0.0;
}

void ViewerModel::step_frames(int count) {
  playing = false;
  const auto frame = static_cast<long>(current_frame()) + count;
  seek_frame(static_cast<std::size_t>(std::clamp<long>(frame, 0, static_cast<long>(clip_.frames.size()) - 1)));
}

void ViewerModel::seek_frame(std::size_t frame) {
  if (clip_.frames.empty()) return;
  time_s_ = clip_.frames[std::min(frame, clip_.frames.size() - 1)].time_s;
}

std::size_t ViewerModel::current_frame() const {
  if (clip_.frames.empty()) return 0;
  const auto index = static_cast<std::size_t>(std::llround(time_s_ * clip_.fps));
  return std::min(index, clip_.frames.size() - 1);
}

}  // namespace fuzzygait::viewer
