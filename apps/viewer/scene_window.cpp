// The character walking on its terrain, side view: grid, ground, footstep target, contacts, stick figure.
#include <algorithm>
#include <cmath>

#include "fuzzygait/render/plot.hpp"
#include "fuzzygait/render/stick_figure.hpp"
#include "ui.hpp"

namespace fuzzygait::viewer {
namespace {

ImU32 colour(render::Rgb c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(static_cast<float>(c.r), static_cast<float>(c.g),
                                               static_cast<float>(c.b), alpha));
}

// World metres to screen pixels, the camera on the hip.
struct Camera {
  ImVec2 origin, size;
  Vec2 centre;
  double pixels_per_metre;
  ImVec2 operator()(Vec2 p) const {
    return {origin.x + size.x * 0.5f + static_cast<float>((p.x - centre.x) * pixels_per_metre),
            origin.y + size.y * 0.5f - static_cast<float>((p.y - centre.y) * pixels_per_metre)};
  }
};

void draw_grid(ImDrawList* draw, const Camera& camera) {
  const double half_w = camera.size.x * 0.5 / camera.pixels_per_metre;
  const double half_h = camera.size.y * 0.5 / camera.pixels_per_metre;
  const ImU32 line = IM_COL32(215, 213, 205, 255);
  for (double x = std::floor((camera.centre.x - half_w) * 4) / 4; x < camera.centre.x + half_w; x += 0.25)
    draw->AddLine(camera({x, camera.centre.y - half_h}), camera({x, camera.centre.y + half_h}), line);
  for (double y = std::floor((camera.centre.y - half_h) * 4) / 4; y < camera.centre.y + half_h; y += 0.25)
    draw->AddLine(camera({camera.centre.x - half_w, y}), camera({camera.centre.x + half_w, y}), line);
}

void draw_terrain(ImDrawList* draw, const Camera& camera, const std::vector<Vec2>& vertices) {
  const float bottom = camera.origin.y + camera.size.y;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const ImVec2 a = camera(vertices[i - 1]), b = camera(vertices[i]);
    if (a.x == b.x) continue;  // a riser: the quads on either side meet it
    draw->AddQuadFilled(a, b, {b.x, bottom}, {a.x, bottom}, IM_COL32(204, 184, 148, 255));
  }
  for (std::size_t i = 1; i < vertices.size(); ++i)
    draw->AddLine(camera(vertices[i - 1]), camera(vertices[i]), IM_COL32(90, 72, 46, 255), 2.0f);
}

void draw_leg(ImDrawList* draw, const Camera& camera, const render::StickLeg& leg, ImU32 c, float width) {
  const ImVec2 chain[] = {camera(leg.hip), camera(leg.knee), camera(leg.ankle)};
  draw->AddPolyline(chain, 3, c, ImDrawFlags_None, width);
  const ImVec2 foot[] = {camera(leg.ankle), camera(leg.heel), camera(leg.ball), camera(leg.toe)};
  draw->AddPolyline(foot, 4, c, ImDrawFlags_Closed, width * 0.7f);
  if (leg.contact) {
    // Contact: the sole highlighted and its bearing points marked.
    draw->AddLine(camera(leg.heel), camera(leg.ball), IM_COL32(20, 160, 60, 255), width * 1.2f);
    for (Vec2 p : {leg.heel, leg.ball}) draw->AddCircleFilled(camera(p), width * 0.9f, IM_COL32(20, 160, 60, 255));
  }
  for (const ImVec2& joint : chain) draw->AddCircleFilled(joint, width * 0.7f, c);
}

void draw_figure(ImDrawList* draw, const Camera& camera, const render::StickFigure& figure) {
  const float width = std::clamp(static_cast<float>(camera.pixels_per_metre * 0.025), 2.0f, 8.0f);
  const auto& far_arm = figure.arms[motion::kLeft];
  const ImVec2 far[] = {camera(far_arm.shoulder), camera(far_arm.elbow), camera(far_arm.hand)};
  draw->AddPolyline(far, 3, IM_COL32(140, 140, 150, 255), ImDrawFlags_None, width * 0.8f);
  draw_leg(draw, camera, figure.legs[motion::kLeft], colour(render::palette::kLeft), width);
  draw->AddLine(camera(figure.pelvis), camera(figure.neck), IM_COL32(56, 56, 64, 255), width * 1.3f);
  draw->AddCircleFilled(camera(figure.head_centre), static_cast<float>(figure.head_radius_m * camera.pixels_per_metre),
                        IM_COL32(56, 56, 64, 255));
  const auto& near_arm = figure.arms[motion::kRight];
  const ImVec2 near[] = {camera(near_arm.shoulder), camera(near_arm.elbow), camera(near_arm.hand)};
  draw->AddPolyline(near, 3, IM_COL32(56, 56, 64, 255), ImDrawFlags_None, width * 0.8f);
  draw_leg(draw, camera, figure.legs[motion::kRight], colour(render::palette::kRight), width);
}

void draw_target(ImDrawList* draw, const Camera& camera, Vec2 target) {
  const ImVec2 p = camera(target);
  const ImU32 c = IM_COL32(200, 30, 160, 255);
  draw->AddTriangleFilled({p.x, p.y - 2}, {p.x - 9, p.y - 16}, {p.x + 9, p.y - 16}, c);
  draw->AddLine({p.x - 12, p.y}, {p.x + 12, p.y}, c, 2.5f);
}

}  // namespace

void draw_scene_window(const ViewerModel& model, const Rect& rect) {
  ImGui::SetNextWindowPos(rect.position);
  ImGui::SetNextWindowSize(rect.size);
  ImGui::Begin("Walk", nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  const auto& clip = model.clip();
  const std::size_t frame = model.current_frame();
  ImGui::Text("t = %.2f s   frame %zu / %zu", model.time_s(), frame, clip.frames.empty() ? 0 : clip.frames.size() - 1);
  ImGui::TextDisabled("magenta: footstep target, green: foot in contact");
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(origin, {origin.x + size.x, origin.y + size.y}, true);
  draw->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32(248, 245, 237, 255));
  if (!clip.frames.empty()) {
    const double leg = clip.body.leg_length_m();
    const Vec2 root = clip.frames[frame].root;
    const Camera camera{origin, size, {root.x + 0.3 * leg, root.y - 0.1 * leg}, size.y * 0.38 / leg};
    draw_grid(draw, camera);
    draw_terrain(draw, camera, model.terrain_vertices());
    if (frame < model.footstep_targets().size()) draw_target(draw, camera, model.footstep_targets()[frame]);
    draw_figure(draw, camera, render::stick_figure(clip.frames[frame], clip.body));
  }
  draw->PopClipRect();
  ImGui::Dummy(size);
  ImGui::End();
}

Layout layout_for(ImVec2 display) {
  const float top_h = std::floor(display.y * 0.54f);
  const float scene_w = std::floor(display.x * 0.64f);
  const float side_w = std::floor(scene_w * 0.5f);
  const float half_w = std::floor(display.x * 0.5f);
  return {{{0, 0}, {side_w, top_h}},
          {{side_w, 0}, {scene_w - side_w, top_h}},
          {{scene_w, 0}, {display.x - scene_w, top_h}},
          {{0, top_h}, {half_w, display.y - top_h}},
          {{half_w, top_h}, {display.x - half_w, display.y - top_h}}};
}

}  // namespace fuzzygait::viewer
