// The membership functions of one joint controller, with draggable points, and its control curve drawn
// live beneath them (the output velocity over the input, like Fig. 2 of the paper).
#include <algorithm>
#include <cmath>
#include <string>

#include "fuzzygait/fuzzy/membership.hpp"
#include "fuzzygait/render/controller_plots.hpp"
#include "ui.hpp"

namespace fuzzygait::viewer {
namespace {

constexpr ImU32 kTermColours[] = {IM_COL32(31, 97, 191, 255), IM_COL32(217, 84, 26, 255), IM_COL32(51, 153, 64, 255),
                                  IM_COL32(153, 64, 166, 255), IM_COL32(217, 166, 26, 255), IM_COL32(26, 166, 178, 255)};

struct PlotBox {
  ImVec2 origin, size;
  render::Range x, y;
  ImVec2 operator()(double vx, double vy) const {
    return {origin.x + static_cast<float>((vx - x.lo) / (x.hi - x.lo)) * size.x,
            origin.y + size.y - static_cast<float>((vy - y.lo) / (y.hi - y.lo)) * size.y};
  }
  double data_x(float px) const { return x.lo + (px - origin.x) / size.x * (x.hi - x.lo); }
};

void frame_box(ImDrawList* draw, const PlotBox& box, const std::string& x_label, const std::string& y_label) {
  draw->AddRectFilled(box.origin, {box.origin.x + box.size.x, box.origin.y + box.size.y}, IM_COL32(255, 255, 255, 255));
  for (double t : render::nice_ticks(box.x.lo, box.x.hi, 5)) {
    draw->AddLine(box(t, box.y.lo), box(t, box.y.hi), IM_COL32(230, 230, 230, 255));
    char text[16];
    std::snprintf(text, sizeof text, "%g", t);
    draw->AddText(box(t, box.y.lo), IM_COL32(200, 200, 200, 255), text);
  }
  draw->AddRect(box.origin, {box.origin.x + box.size.x, box.origin.y + box.size.y}, IM_COL32(80, 80, 80, 255));
  draw->AddText({box.origin.x + box.size.x - 8.0f * static_cast<float>(x_label.size()), box.origin.y + box.size.y - 16},
                IM_COL32(90, 90, 90, 255), x_label.c_str());
  draw->AddText({box.origin.x + 4, box.origin.y + 2}, IM_COL32(90, 90, 90, 255), y_label.c_str());
}

// Parameters that are positions along the variable, so a handle can stand on them and slide sideways.
bool parameter_is_position(fuzzy::TermType type, std::size_t parameter) {
  using fuzzy::TermType;
  switch (type) {
    case TermType::Triangle: case TermType::Trapezoid: case TermType::Ramp: case TermType::Rectangle:
    case TermType::SShape: case TermType::ZShape: case TermType::PiShape: case TermType::Concave:
      return true;
    case TermType::Gaussian: case TermType::Bell: case TermType::Cosine: case TermType::Spike:
      return parameter == 0;  // the centre; the widths are edited in the list below
    default: return false;
  }
}

bool draw_terms(ViewerModel& model, UiState& ui, const fuzzy::Variable& variable, ImVec2 size) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const PlotBox box{origin, size, render::variable_range(variable), {0.0, 1.1}};
  ImDrawList* draw = ImGui::GetWindowDrawList();
  frame_box(draw, box, variable.name, "membership");
  const auto curves = render::sample_terms(variable, 160);
  for (std::size_t t = 0; t < curves.size(); ++t) {
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < curves[t].x.size(); ++i)
      if (std::isfinite(curves[t].membership[i])) points.push_back(box(curves[t].x[i], curves[t].membership[i]));
    const ImU32 c = kTermColours[t % std::size(kTermColours)];
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), c, ImDrawFlags_None, 2.0f);
    draw->AddText({origin.x + 6, origin.y + 18 + 15.0f * static_cast<float>(t)}, c, curves[t].name.c_str());
  }
  bool changed = false;
  const auto id = static_cast<gait::ControllerId>(ui.controller);
  for (std::size_t t = 0; t < variable.terms.size(); ++t) {
    const auto& term = variable.terms[t];
    for (std::size_t p = 0; p < term.parameters.size(); ++p) {
      if (!parameter_is_position(term.type, p) || !std::isfinite(term.parameters[p])) continue;
      const double x = term.parameters[p];
      const double y = std::clamp(fuzzy::shape_membership(term, x), 0.0, 1.0);
      const ImVec2 at = box(std::clamp(x, box.x.lo, box.x.hi), y);
      ImGui::SetCursorScreenPos({at.x - 6, at.y - 6});
      ImGui::PushID(static_cast<int>(t * 16 + p));
      ImGui::InvisibleButton("handle", {12, 12});
      const bool active = ImGui::IsItemActive();
      if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        changed |= model.set_term_parameter(id, ui.edit_output, t, p, box.data_x(ImGui::GetIO().MousePos.x));
      }
      const ImU32 c = kTermColours[t % std::size(kTermColours)];
      draw->AddCircleFilled(at, active || ImGui::IsItemHovered() ? 7.0f : 5.0f, c);
      draw->AddCircle(at, 6.0f, IM_COL32(20, 20, 20, 255));
      ImGui::PopID();
    }
  }
  ImGui::SetCursorScreenPos({origin.x, origin.y + size.y + 4});
  return changed;
}

void draw_control_curve(const ViewerModel& model, gait::ControllerId id, ImVec2 size) {
  const auto& engine = model.controllers().engines[static_cast<std::size_t>(id)];
  const auto& controller = model.controller_set().controller(id);
  if (engine.inputs.empty() || engine.outputs.empty()) return;
  const auto y = render::sample_control_curve(controller, engine, 0, 0, render::middle_inputs(engine), 160);
  const render::Range x_range = render::variable_range(engine.inputs[0]);
  double top = 0.0;
  for (double v : y)
    if (std::isfinite(v)) top = std::max(top, v);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const PlotBox box{origin, size, x_range, {0.0, std::max(0.1, top * 1.1)}};
  ImDrawList* draw = ImGui::GetWindowDrawList();
  frame_box(draw, box, engine.inputs[0].name, "control curve: " + engine.outputs[0].name);
  std::vector<ImVec2> points;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::isfinite(y[i])) points.push_back(box(x_range.lo + (x_range.hi - x_range.lo) * static_cast<double>(i) / 159.0, y[i]));
  draw->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(20, 20, 20, 255), ImDrawFlags_None, 2.5f);
  ImGui::Dummy(size);
}

bool parameter_list(ViewerModel& model, UiState& ui, const fuzzy::Variable& variable) {
  bool changed = false;
  for (std::size_t t = 0; t < variable.terms.size(); ++t) {
    const auto& term = variable.terms[t];
    for (std::size_t p = 0; p < term.parameters.size(); ++p) {
      double value = term.parameters[p];
      ImGui::PushID(static_cast<int>(1000 + t * 16 + p));
      if (p > 0) ImGui::SameLine();
      ImGui::SetNextItemWidth(64);
      const std::string label = p == 0 ? term.name : "##p";
      if (ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &value, 0.005f, nullptr, nullptr, "%.3f"))
        changed |= model.set_term_parameter(static_cast<gait::ControllerId>(ui.controller), ui.edit_output, t, p, value);
      ImGui::PopID();
    }
  }
  return changed;
}

}  // namespace

void draw_membership_editor(ViewerModel& model, UiState& ui, const Rect& rect) {
  ImGui::SetNextWindowPos(rect.position);
  ImGui::SetNextWindowSize(rect.size);
  ImGui::Begin("Controller editor", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  auto name_of = [](void*, int index, const char** text) {
    *text = gait::controller_info(static_cast<gait::ControllerId>(index)).file;
    return true;
  };
  ImGui::SetNextItemWidth(160);
  ImGui::Combo("joint controller", &ui.controller, name_of, nullptr, static_cast<int>(gait::kControllerCount));
  ImGui::SameLine();
  ImGui::Checkbox("edit output terms", &ui.edit_output);
  const auto id = static_cast<gait::ControllerId>(ui.controller);
  const auto& engine = model.controllers().engines[static_cast<std::size_t>(id)];
  const bool has_variable = ui.edit_output ? !engine.outputs.empty() : !engine.inputs.empty();
  if (has_variable) {
    const fuzzy::Variable& variable = ui.edit_output ? static_cast<const fuzzy::Variable&>(engine.outputs[0])
                                                     : static_cast<const fuzzy::Variable&>(engine.inputs[0]);
    const float width = ImGui::GetContentRegionAvail().x;
    const float height = ImGui::GetContentRegionAvail().y;
    bool changed = draw_terms(model, ui, variable, {width, height * 0.36f});
    draw_control_curve(model, id, {width, height * 0.36f});
    changed |= parameter_list(model, ui, variable);
    if (changed) {
      const auto problems = model.rebuild();
      ui.status = problems.empty() ? "" : to_string(problems);
    }
  }
  ImGui::End();
}

}  // namespace fuzzygait::viewer
