#include "fuzzygait/render/gait_plots.hpp"

#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/render/reference_curves.hpp"

namespace fuzzygait::render {
namespace {

enum class Joint { kHip, kKnee, kAnkle };

const motion::CycleCurve& curve_of(const motion::JointCurves& curves, Joint joint) {
  switch (joint) {
    case Joint::kHip: return curves.hip;
    case Joint::kKnee: return curves.knee;
    case Joint::kAnkle: break;
  }
  return curves.ankle;
}

std::vector<double> cycle_percent() {
  std::vector<double> percent(motion::kCycleSamples);
  for (std::size_t i = 0; i < percent.size(); ++i) percent[i] = static_cast<double>(i);
  return percent;
}

Band schwartz_band(Joint joint) {
  Band band{"Schwartz 2008 mean \xc2\xb1 1 sd", {}, {}, {}, palette::kReferenceBand, 0.22};
  for (const auto& s : kSchwartz2008FreeSpeed) {
    const double mean = joint == Joint::kHip ? s.hip_mean_deg : joint == Joint::kKnee ? s.knee_mean_deg : s.ankle_mean_deg;
    const double sd = joint == Joint::kHip ? s.hip_sd_deg : joint == Joint::kKnee ? s.knee_sd_deg : s.ankle_sd_deg;
    band.x.push_back(s.percent);
    band.lower.push_back(mean - sd);
    band.upper.push_back(mean + sd);
  }
  return band;
}

Series curve_series(std::string label, const motion::CycleCurve& curve, Rgb color, double width, bool dashed) {
  Series series{std::move(label), cycle_percent(), std::vector<double>(curve.begin(), curve.end()), color, width,
                dashed};
  return series;
}

Panel joint_panel(const GaitCurvesInput& input, Joint joint) {
  static constexpr const char* kTitles[] = {"Hip flexion (+) / extension", "Knee flexion",
                                           "Ankle dorsiflexion (+) / plantarflexion"};
  Panel panel;
  panel.title = kTitles[static_cast<int>(joint)];
  panel.x_label = "% of stride (heel strike to heel strike)";
  panel.y_label = "angle (deg)";
  panel.x_range = Range{0.0, 100.0};
  panel.bands.push_back(schwartz_band(joint));
  panel.series.push_back(curve_series("Winter 2009 adult stride", curve_of(motion::winter2009_stride(), joint),
                                      palette::kReferenceLine, 1.6, true));
  if (input.left) panel.series.push_back(curve_series("left leg", curve_of(*input.left, joint), palette::kLeft, 2.4, false));
  if (input.right)
    panel.series.push_back(curve_series("right leg", curve_of(*input.right, joint), palette::kRight, 2.4, false));
  // One legend is enough for three panels that share their entries.
  panel.legend = joint == Joint::kKnee;
  return panel;
}

}  // namespace

Figure gait_curves_figure(const GaitCurvesInput& input) {
  Figure figure;
  figure.title = input.title;
  figure.columns = 3;
  figure.panel_width_px = 520;
  figure.panel_height_px = 400;
  for (Joint joint : {Joint::kHip, Joint::kKnee, Joint::kAnkle}) figure.panels.push_back(joint_panel(input, joint));
  return figure;
}

}  // namespace fuzzygait::render
