#pragma once
// The viewer's windows, each a function over the model (Dear ImGui, immediate mode). Layout: the side view
// and the 3D view beside it across the top left, the controls top right, the membership editor and the
// joint plots below.
#include <imgui.h>

#include <string>

#include "fuzzygait/render/view3d.hpp"
#include "viewer_model.hpp"

namespace fuzzygait::viewer {

struct UiState {
  int controller = 0;        // gait::ControllerId being edited
  bool edit_output = false;  // its output variable's terms instead of its input's
  int controller_set = 0;    // index into the built-in set names, for the combo
  char save_folder[256] = "controllers_edited";
  std::string status;        // the last save / rebuild message
  render::CameraSpec camera3d;  // the 3D view's orbit: dragged to turn, wheel to come closer
};

struct Rect {
  ImVec2 position, size;
};

struct Layout {
  Rect scene, view3d, controls, editor, plots;
};
Layout layout_for(ImVec2 display);

void draw_scene_window(const ViewerModel& model, const Rect& rect);
void draw_view3d_window(const ViewerModel& model, UiState& ui, const Rect& rect);
void draw_controls_window(ViewerModel& model, UiState& ui, const Rect& rect);
void draw_membership_editor(ViewerModel& model, UiState& ui, const Rect& rect);
void draw_joint_plots(const ViewerModel& model, const Rect& rect);

}  // namespace fuzzygait::viewer
