#pragma once
// What the viewer shows and edits, without any window: the controller descriptions (editable), the walk
// settings, the walk they give (re-simulated on every change), and playback. The ImGui panels only read
// and call this, so tests can drive it headless: tune a term, see the walk change, save, read back.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/style.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/world/scene.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::viewer {

enum class TerrainKind { kFlat, kSlope, kStairs, kScene };

struct TerrainChoice {
  TerrainKind kind = TerrainKind::kFlat;
  // kScene: a scene file's (`--scene`), its path included; the walk then goes to the path's end.
  std::optional<world::SceneDescription> scene;
  std::string scene_name;
  double slope_deg = 8.0;
  double rise_m = 0.16;
  double run_m = 0.30;
  int count = 6;
};

struct WalkChoice {
  TerrainChoice terrain;
  double height_m = 1.75;
  double step_length_m = 0.0;   // 0: the style's default
  double tempo_steps_per_min = 0.0;
  double speed_m_per_s = 0.0;   // 0: from step and tempo; else the set's style chooses the step for it
  double knee_lift = 0.0;
  double toe_clearance_m = 0.0;
  int steps = 10;
  double fps = 60.0;
};

// One controller set as editable text-level descriptions.
struct ControllerDescriptions {
  std::array<fuzzy::Engine, gait::kControllerCount> engines;
  gait::Style style;
  std::optional<std::string> style_json;  // the set's style.json as read, saved back with the controllers
  std::vector<std::string> style_json_keys;  // the keys it names
  std::optional<std::string> style_fll;   // the set's style controller as read, saved back with them
  std::optional<std::string> frontal_fll;  // its frontal and transverse controller (the 3D body), likewise
  std::string label;  // where they came from, for messages
};

// A shipped set by name ("default", "light", "heavy") or a folder of FLL files (and style.json).
Result<ControllerDescriptions> read_controller_descriptions(const std::string& builtin_name_or_folder);

class ViewerModel {
 public:
  static Result<ViewerModel> create(ControllerDescriptions controllers, const WalkChoice& walk);

  // Editing: change the descriptions or the walk choice, then rebuild(). On failure the previous walk is
  // kept and the problems are returned (and kept in problems()).
  ControllerDescriptions& controllers() { return controllers_; }
  const ControllerDescriptions& controllers() const { return controllers_; }
  WalkChoice& walk_choice() { return choice_; }
  Diagnostics rebuild();
  const Diagnostics& problems() const { return problems_; }

  // One term parameter of controller `id` (input variable when !output), clamped into the variable's
  // range; returns false when the indices do not exist.
  bool set_term_parameter(gait::ControllerId id, bool output, std::size_t term, std::size_t parameter, double value);

  // Every controller as canonical FLL (the files' comments are not kept), plus style.json, style.fll and
  // frontal.fll as read; empty on success, else the reason.
  std::string save_controllers(const std::filesystem::path& folder) const;

  // The current walk.
  const motion::Clip& clip() const { return clip_; }
  const std::vector<Vec2>& footstep_targets() const { return targets_; }  // per frame: the swing foot's target
  const std::vector<Vec2>& terrain_vertices() const { return terrain_vertices_; }
  // The same walk in 3D, frame for frame with clip(): motion3d.csv's points and ground.obj's mesh, as
  // `fuzzygait walk` writes them.
  const motion::Motion3d& motion3d() const { return motion3d_; }
  const motion::GroundMesh& ground() const { return ground_; }
  // A scene's path on the ground, sampled every 5 cm (empty without a path).
  const std::vector<motion::Vec3>& path_line() const { return path_line_; }
  const gait::ControllerSet& controller_set() const { return *set_; }

  // Playback.
  bool playing = true;
  double playback_speed = 1.0;
  void advance(double seconds);       // when playing; loops at the end
  void step_frames(int count);        // pauses
  void seek_frame(std::size_t frame);
  std::size_t current_frame() const;
  double time_s() const { return time_s_; }

 private:
  ViewerModel() = default;
  // Walks with this set on this terrain; keeps the result only when it succeeds. The gait points at both,
  // so it lives only for the length of the call.
  Diagnostics simulate(const gait::ControllerSet& set, const world::Terrain& terrain);

  ControllerDescriptions controllers_;
  WalkChoice choice_;
  std::optional<gait::ControllerSet> set_;
  motion::Clip clip_;
  std::vector<Vec2> targets_;
  std::vector<Vec2> terrain_vertices_;
  motion::Motion3d motion3d_;
  motion::GroundMesh ground_;
  std::vector<motion::Vec3> path_line_;
  Diagnostics problems_;
  double time_s_ = 0.0;
};

}  // namespace fuzzygait::viewer
