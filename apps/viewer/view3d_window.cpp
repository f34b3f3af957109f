// The walk in 3D beside the side view: the body and the ground it stands on, through a camera that
// follows the character and orbits it (drag to turn, wheel to come closer). It draws render::view3d_shapes,
// the same shapes `fuzzygait render --camera` draws.
#include <algorithm>
#include <cmath>

#include "ui.hpp"

namespace fuzzygait::viewer {
namespace {

ImU32 colour(render::Rgb c) {
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1.0f));
}

ImVec2 at(Vec2 p) { return {static_cast<float>(p.x), static_cast<float>(p.y)}; }

void draw_shapes(ImDrawList* draw, const std::vector<render::Shape>& shapes) {
  for (const render::Shape& shape : shapes) {
    const ImU32 c = colour(shape.colour);
    const float size = static_cast<float>(shape.size_px);
    switch (shape.kind) {
      case render::Shape::Kind::kPolygon: {
        ImVec2 points[4];
        for (std::size_t k = 0; k < shape.count; ++k) points[k] = at(shape.points[k]);
        draw->AddConvexPolyFilled(points, shape.count, c);
        break;
      }
      case render::Shape::Kind::kLine:
        draw->AddLine(at(shape.points[0]), at(shape.points[1]), c, size);
        // Round caps, as cairo draws them, so the limbs join at the joints.
        if (size > 2.5f) {
          draw->AddCircleFilled(at(shape.points[0]), 0.5f * size, c);
          draw->AddCircleFilled(at(shape.points[1]), 0.5f * size, c);
        }
        break;
      case render::Shape::Kind::kDisc:
        draw->AddCircleFilled(at(shape.points[0]), size, c, 24);
        break;
    }
  }
}

// Dragging turns the camera about the character; the wheel moves it closer or away.
void orbit(render::CameraSpec& camera, const motion::Motion3d& motion) {
  if (!ImGui::IsItemHovered() && !ImGui::IsItemActive()) return;
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    camera.azimuth_deg = std::remainder(camera.azimuth_deg - 0.4 * io.MouseDelta.x, 360.0);
    camera.elevation_deg =
        std::clamp(camera.elevation_deg + 0.3 * io.MouseDelta.y, render::kMinElevationDeg, render::kMaxElevationDeg);
  }
  if (io.MouseWheel != 0.0f) {
    const double distance = render::framing_distance(camera, motion);
    camera.distance_m = std::clamp(distance * std::pow(0.9, io.MouseWheel), render::kMinDistanceM, render::kMaxDistanceM);
  }
}

}  // namespace

void draw_view3d_window(const ViewerModel& model, UiState& ui, const Rect& rect) {
  ImGui::SetNextWindowPos(rect.position);
  ImGui::SetNextWindowSize(rect.size);
  ImGui::Begin("3D", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("azimuth %.0f deg   elevation %.0f deg", ui.camera3d.azimuth_deg, ui.camera3d.elevation_deg);
  ImGui::SameLine();
  if (ImGui::SmallButton("reset")) ui.camera3d = {};
  ImGui::TextDisabled("drag to orbit, wheel to zoom");
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  const auto& motion = model.motion3d();
  // The view is one button-sized item, so that dragging in it orbits instead of moving the window.
  ImGui::InvisibleButton("view3d", {std::max(size.x, 1.0f), std::max(size.y, 1.0f)});
  if (!motion.points.empty()) orbit(ui.camera3d, motion);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(origin, {origin.x + size.x, origin.y + size.y}, true);
  draw->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32(248, 245, 237, 255));
  const std::size_t frame = std::min(model.current_frame(), motion.points.empty() ? 0 : motion.points.size() - 1);
  if (!motion.points.empty()) {
    render::CameraSpec spec = ui.camera3d;
    spec.distance_m = render::framing_distance(spec, motion);
    const render::Follow followed = render::follow(motion, frame);
    const render::Camera3d camera(spec, followed.target, origin.x, origin.y, size.x, size.y, followed.heading_rad);
    render::View3dSettings settings;
    settings.path_line = model.path_line();
    draw_shapes(draw, render::view3d_shapes(motion, frame, model.ground(), camera, settings));
  }
  draw->PopClipRect();
  ImGui::End();
}

}  // namespace fuzzygait::viewer
