// Terrain, body, step length, tempo and speed; playback (play, pause, step, scrub); the controller set; saving.
#include <string>

#include "ui.hpp"

namespace fuzzygait::viewer {
namespace {

constexpr const char* kBuiltinSets[] = {"default", "light", "heavy"};

// A heading between groups of controls (ImGui 1.86 has no SeparatorText).
void section(const char* title) {
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", title);
}

bool walk_settings(WalkChoice& walk) {
  bool changed = false;
  section("Terrain");
  int kind = static_cast<int>(walk.terrain.kind);
  // The scene given with --scene is the fourth choice, named after its file.
  const std::string scene_item = "scene: " + walk.terrain.scene_name;
  const char* items[] = {"flat", "slope", "stairs", scene_item.c_str()};
  changed |= ImGui::Combo("terrain", &kind, items, walk.terrain.scene ? 4 : 3);
  walk.terrain.kind = static_cast<TerrainKind>(kind);
  if (walk.terrain.kind == TerrainKind::kSlope) {
    float slope = static_cast<float>(walk.terrain.slope_deg);
    if (ImGui::SliderFloat("slope (deg, + up)", &slope, -15.0f, 15.0f, "%.1f")) {
      walk.terrain.slope_deg = slope;
      changed = true;
    }
  }
  if (walk.terrain.kind == TerrainKind::kStairs) {
    float rise = static_cast<float>(walk.terrain.rise_m), run = static_cast<float>(walk.terrain.run_m);
    if (ImGui::SliderFloat("rise (m, - down)", &rise, -0.2f, 0.2f, "%.3f")) {
      walk.terrain.rise_m = rise;
      changed = true;
    }
    if (ImGui::SliderFloat("run (m)", &run, 0.22f, 0.4f, "%.3f")) {
      walk.terrain.run_m = run;
      changed = true;
    }
    changed |= ImGui::SliderInt("steps of the flight", &walk.terrain.count, 1, 12);
  }
  section("Body and walk");
  float height = static_cast<float>(walk.height_m), step = static_cast<float>(walk.step_length_m);
  float tempo = static_cast<float>(walk.tempo_steps_per_min), lift = static_cast<float>(walk.knee_lift);
  if (ImGui::SliderFloat("body height (m)", &height, 1.0f, 2.2f, "%.2f")) {
    walk.height_m = height;
    changed = true;
  }
  if (ImGui::SliderFloat("step length (m, 0 = style)", &step, 0.0f, 1.0f, "%.2f")) {
    walk.step_length_m = step;
    changed = true;
  }
  if (ImGui::SliderFloat("tempo (steps/min, 0 = style)", &tempo, 0.0f, 150.0f, "%.0f")) {
    walk.tempo_steps_per_min = tempo;
    changed = true;
  }
  float speed = static_cast<float>(walk.speed_m_per_s);
  if (ImGui::SliderFloat("speed (m/s, 0 = step x tempo)", &speed, 0.0f, 2.5f, "%.2f")) {
    // Below 0.1 m/s no walk is asked for a speed: the step and tempo decide.
    walk.speed_m_per_s = speed < 0.1f ? 0.0 : speed;
    changed = true;
  }
  if (ImGui::SliderFloat("knee lift (0 = style)", &lift, 0.0f, 1.5f, "%.2f")) {
    walk.knee_lift = lift;
    changed = true;
  }
  return changed;
}

void playback(ViewerModel& model) {
  section("Playback");
  if (ImGui::Button(model.playing ? "Pause" : "Play")) model.playing = !model.playing;
  ImGui::SameLine();
  if (ImGui::Button("< Step")) model.step_frames(-1);
  ImGui::SameLine();
  if (ImGui::Button("Step >")) model.step_frames(1);
  ImGui::SameLine();
  float speed = static_cast<float>(model.playback_speed);
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 2.0f, "%.1fx")) model.playback_speed = speed;
  int frame = static_cast<int>(model.current_frame());
  const int last = model.clip().frames.empty() ? 0 : static_cast<int>(model.clip().frames.size()) - 1;
  if (ImGui::SliderInt("scrub (frame)", &frame, 0, last)) {
    model.playing = false;
    model.seek_frame(static_cast<std::size_t>(frame));
  }
}

void controller_set(ViewerModel& model, UiState& ui) {
  section("Controllers");
  if (ImGui::Combo("set", &ui.controller_set, kBuiltinSets, 3)) {
    auto descriptions = read_controller_descriptions(kBuiltinSets[ui.controller_set]);
    if (descriptions) {
      model.controllers() = std::move(descriptions).value();
      const auto problems = model.rebuild();
      ui.status = problems.empty() ? std::string("loaded ") + kBuiltinSets[ui.controller_set]
                                   : to_string(problems);
    }
  }
  ImGui::InputText("folder", ui.save_folder, sizeof ui.save_folder);
  ImGui::SameLine();
  if (ImGui::Button("Save FLL")) {
    const std::string error = model.save_controllers(ui.save_folder);
    ui.status = error.empty() ? std::string("saved the controllers to ") + ui.save_folder : error;
  }
}

}  // namespace

void draw_controls_window(ViewerModel& model, UiState& ui, const Rect& rect) {
  ImGui::SetNextWindowPos(rect.position);
  ImGui::SetNextWindowSize(rect.size);
  ImGui::Begin("Settings", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(-190);
  if (walk_settings(model.walk_choice())) {
    const auto problems = model.rebuild();
    ui.status = problems.empty() ? "" : to_string(problems);
  }
  playback(model);
  controller_set(model, ui);
  ImGui::PopItemWidth();
  if (!ui.status.empty()) ImGui::TextWrapped("%s", ui.status.c_str());
  ImGui::End();
}

}  // namespace fuzzygait::viewer
