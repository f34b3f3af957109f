// The walk's cycle-normalized joint angles against Winter's stride and Schwartz's band, with the current
// moment of the left stride marked: the curves move as the controllers are tuned.
#include <algorithm>
#include <cmath>

#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/render/plot.hpp"
#include "fuzzygait/render/reference_curves.hpp"
#include "fuzzygait/render/walk_folder.hpp"
#include "ui.hpp"

namespace fuzzygait::viewer {
namespace {

enum class Joint { kHip, kKnee, kAnkle };

const motion::CycleCurve& curve_of(const motion::JointCurves& curves, Joint joint) {
  return joint == Joint::kHip ? curves.hip : joint == Joint::kKnee ? curves.knee : curves.ankle;
}

void band_of(Joint joint, std::size_t i, double* lo, double* hi) {
  const auto& s = render::kSchwartz2008FreeSpeed[i];
  const double mean = joint == Joint::kHip ? s.hip_mean_deg : joint == Joint::kKnee ? s.knee_mean_deg : s.ankle_mean_deg;
  const double sd = joint == Joint::kHip ? s.hip_sd_deg : joint == Joint::kKnee ? s.knee_sd_deg : s.ankle_sd_deg;
  *lo = mean - sd;
  *hi = mean + sd;
}

// Where the current frame is in the left leg's stride, 0..100 %; NaN outside every stride.
double stride_percent(const motion::Clip& clip, std::size_t frame) {
  const auto events = motion::events_from_contacts(clip);
  for (const auto& stride : motion::strides_of(events.legs[motion::kLeft], motion::kLeft))
    if (frame >= stride.begin_frame && frame <= stride.end_frame)
      return 100.0 * static_cast<double>(frame - stride.begin_frame) /
             static_cast<double>(stride.end_frame - stride.begin_frame);
  return NAN;
}

void joint_plot(const char* title, Joint joint, const render::StrideCurves& curves, double cursor, ImVec2 size,
                render::Range y) {
  const ImVec2 o = ImGui::GetCursorScreenPos();
  auto at = [&](double percent, double deg) {
    return ImVec2(o.x + static_cast<float>(percent / 100.0) * size.x,
                  o.y + size.y - static_cast<float>((deg - y.lo) / (y.hi - y.lo)) * size.y);
  };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(o, {o.x + size.x, o.y + size.y}, IM_COL32(255, 255, 255, 255));
  draw->AddLine(at(0, 0), at(100, 0), IM_COL32(225, 225, 225, 255));
  for (std::size_t i = 1; i < render::kSchwartz2008FreeSpeed.size(); ++i) {
    double lo0, hi0, lo1, hi1;
    band_of(joint, i - 1, &lo0, &hi0);
    band_of(joint, i, &lo1, &hi1);
    const double p0 = render::kSchwartz2008FreeSpeed[i - 1].percent, p1 = render::kSchwartz2008FreeSpeed[i].percent;
    draw->AddQuadFilled(at(p0, hi0), at(p1, hi1), at(p1, lo1), at(p0, lo0), IM_COL32(200, 200, 200, 160));
  }
  auto line = [&](const motion::CycleCurve& c, ImU32 colour, float width) {
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (std::isfinite(c[i])) points.push_back(at(static_cast<double>(i), std::clamp(c[i], y.lo, y.hi)));
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, width);
  };
  line(curve_of(motion::winter2009_stride(), joint), IM_COL32(20, 20, 20, 255), 1.5f);
  if (curves.left) line(curve_of(*curves.left, joint), IM_COL32(31, 97, 191, 255), 2.5f);
  if (curves.right) line(curve_of(*curves.right, joint), IM_COL32(217, 84, 26, 255), 2.5f);
  if (std::isfinite(cursor)) draw->AddLine(at(cursor, y.lo), at(cursor, y.hi), IM_COL32(200, 30, 160, 255), 1.5f);
  draw->AddRect(o, {o.x + size.x, o.y + size.y}, IM_COL32(80, 80, 80, 255));
  draw->AddText({o.x + 4, o.y + 2}, IM_COL32(40, 40, 40, 255), title);
  ImGui::Dummy(size);
}

// The reference band's extent widened to the walk's own curves, so nothing is clipped.
render::Range y_range(Joint joint, const render::StrideCurves& curves) {
  render::Range range{0, 0};
  for (std::size_t i = 0; i < render::kSchwartz2008FreeSpeed.size(); ++i) {
    double lo, hi;
    band_of(joint, i, &lo, &hi);
    range.lo = std::min(range.lo, lo);
    range.hi = std::max(range.hi, hi);
  }
  for (const auto& side : {curves.left, curves.right})
    if (side)
      for (double v : curve_of(*side, joint))
        if (std::isfinite(v)) {
          range.lo = std::min(range.lo, v);
          range.hi = std::max(range.hi, v);
        }
  const double pad = 0.05 * (range.hi - range.lo);
  return {range.lo - pad, range.hi + pad};
}

}  // namespace

void draw_joint_plots(const ViewerModel& model, const Rect& rect) {
  ImGui::SetNextWindowPos(rect.position);
  ImGui::SetNextWindowSize(rect.size);
  ImGui::Begin("Joint angles over the stride", nullptr,
               ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  ImGui::TextWrapped("blue left, orange right, black Winter 2009, grey Schwartz 2008 mean +- sd; deg over %% of stride");
  const auto curves = render::stride_curves(model.clip());
  const double cursor = stride_percent(model.clip(), model.current_frame());
  const float width = ImGui::GetContentRegionAvail().x;
  const float height = (ImGui::GetContentRegionAvail().y - 12) / 3.0f;
  joint_plot("hip (deg)", Joint::kHip, curves, cursor, {width, height - 4}, y_range(Joint::kHip, curves));
  joint_plot("knee (deg)", Joint::kKnee, curves, cursor, {width, height - 4}, y_range(Joint::kKnee, curves));
  joint_plot("ankle (deg)", Joint::kAnkle, curves, cursor, {width, height - 4}, y_range(Joint::kAnkle, curves));
  ImGui::End();
}

}  // namespace fuzzygait::viewer
