// From a capture to a controller set (capture_training.hpp): measuring, fitting, calibrating by walking.
#include "fuzzygait/training/capture_training.hpp"

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/learn/engine_network.hpp"
#include "fuzzygait/learn/training.hpp"
#include "fuzzygait/math/vec2.hpp"
#include "fuzzygait/motion/gait_events.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "fuzzygait/training/style_fit.hpp"
#include "fuzzygait/training/train_calibration.hpp"

namespace fuzzygait::training {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? std::nan("") : v[v.size() / 2];
}

// One move from frame `begin` to frame `end` of a quantity in the walk's units (metres for the lift), as
// (metric, normalized speed) samples: the metric is the walk's (gait::move_metric), the speed the rate of
// change over the mean rate of the move. Then the integral of 1 / speed over the metric is 1, and the
// walk's rate for the move is its mean rate (ControllerSet calibrates with that integral).
void add_move(learn::Dataset& data, gait::ControllerId id, std::span<const double> value, std::size_t begin,
              std::size_t end, double fps, double smallest_travel) {
  if (end <= begin + 2 || begin == 0 || end + 1 >= value.size()) return;
  const double travel = value[end] - value[begin];
  if (std::abs(travel) < smallest_travel) return;  // too small a move to show a profile
  gait::Move move;
  move.controller = id;
  move.from = value[begin];
  move.to = value[end];
  move.split =
      std::nan("");  // the swing progress is a move without a split (linear delta), as the walk makes it
  const double mean_rate = travel * fps / static_cast<double>(end - begin);
  for (std::size_t f = begin; f <= end; ++f) {
    const double speed = 0.5 * (value[f + 1] - value[f - 1]) * fps / mean_rate;
    const double metric = gait::move_metric(move, value[f]);
    const auto& domain = gait::controller_info(id);
    if (!std::isfinite(speed) || !(speed > 0.0) ||
        !(metric >= domain.metric_min && metric <= domain.metric_max))
      continue;
    const double x[] = {metric};
    data.add_row(x, speed);
  }
}

// The swing ankle's height above the straight line from where it left the ground to where it lands.
std::vector<double> swing_lift(const motion::Clip& clip, int side, const motion::Stride& s) {
  std::vector<double> lift(clip.frames.size(), 0.0);
  const Vec2 a = clip.frames[s.toe_off_frame].legs[side].ankle;
  const Vec2 b = clip.frames[s.end_frame].legs[side].ankle;
  const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
  if (!(length > 0.0)) return lift;
  for (std::size_t f = 0; f < lift.size(); ++f) {
    const Vec2 p = clip.frames[f].legs[side].ankle;
    lift[f] = (dx * (p.y - a.y) - dy * (p.x - a.x)) / length;
  }
  return lift;
}

// The swing ankle's progress from where it left the ground (0) to where it lands (1), horizontally: what
// the walk's swing progress (the hip_swing controller's move) measures.
std::vector<double> swing_progress(const motion::Clip& clip, int side, const motion::Stride& s) {
  std::vector<double> progress(clip.frames.size(), 0.0);
  const double a = clip.frames[s.toe_off_frame].legs[side].ankle.x;
  const double run = clip.frames[s.end_frame].legs[side].ankle.x - a;
  if (!(std::abs(run) > 0.0)) return progress;
  for (std::size_t f = 0; f < progress.size(); ++f)
    progress[f] = (clip.frames[f].legs[side].ankle.x - a) / run;
  return progress;
}

struct CaptureFacts {
  gait::Style style;
  learn::Dataset knee_lift, knee_reach, hip_swing;
  std::size_t strides = 0;
};

Result<CaptureFacts> measure(const motion::Clip& clip, gait::Style style) {
  CaptureFacts facts;
  facts.knee_lift.input_count = facts.knee_reach.input_count = 1;
  facts.knee_lift.names = facts.knee_reach.names = {"alpha", "velocity"};
  facts.hip_swing.input_count = 1;
  facts.hip_swing.names = {"delta", "velocity"};
  const auto events = motion::events_from_contacts(clip);
  std::vector<double> durations, lengths, stance, peaks, peak_shares, loading, midstance, contact, trailing,
      toe_off_knee;
  for (int side : {motion::kLeft, motion::kRight}) {
    std::vector<double> knee(clip.frames.size());
    for (std::size_t f = 0; f < knee.size(); ++f) knee[f] = clip.frames[f].legs[side].knee_deg;
    for (const auto& s : motion::steady_strides(motion::strides_of(events.legs[side], side))) {
      const double frames = static_cast<double>(s.end_frame - s.begin_frame);
      durations.push_back(frames / clip.fps);
      lengths.push_back(clip.frames[s.end_frame].root.x - clip.frames[s.begin_frame].root.x);
      stance.push_back(static_cast<double>(s.toe_off_frame - s.begin_frame) / frames);
      const auto peak = static_cast<std::size_t>(
          std::max_element(knee.begin() + static_cast<std::ptrdiff_t>(s.toe_off_frame),
                           knee.begin() + static_cast<std::ptrdiff_t>(s.end_frame)) -
          knee.begin());
      peaks.push_back(knee[peak]);
      peak_shares.push_back(static_cast<double>(peak - s.toe_off_frame) /
                            static_cast<double>(s.end_frame - s.toe_off_frame));
      // Stance key poses at their usual places in the stride (gait_facts.md): contact at 0 %, the
      // loading peak within the first quarter, mid stance between 20 and 50 %, the other foot's contact at 50
      // %.
      const auto at = [&](double share) { return s.begin_frame + static_cast<std::size_t>(share * frames); };
      const auto first = knee.begin() + static_cast<std::ptrdiff_t>(s.begin_frame);
      contact.push_back(knee[s.begin_frame]);
      loading.push_back(*std::max_element(first, knee.begin() + static_cast<std::ptrdiff_t>(at(0.25))));
      midstance.push_back(*std::min_element(knee.begin() + static_cast<std::ptrdiff_t>(at(0.2)),
                                            knee.begin() + static_cast<std::ptrdiff_t>(at(0.5))));
      trailing.push_back(knee[at(0.5)]);
      toe_off_knee.push_back(knee[s.toe_off_frame]);
      const auto lift = swing_lift(clip, side, s);
      const auto top = static_cast<std::size_t>(
          std::max_element(lift.begin() + static_cast<std::ptrdiff_t>(s.toe_off_frame),
                           lift.begin() + static_cast<std::ptrdiff_t>(s.end_frame)) -
          lift.begin());
      add_move(facts.knee_lift, gait::ControllerId::kKneeLift, lift, s.toe_off_frame, top, clip.fps, 0.01);
      add_move(facts.knee_reach, gait::ControllerId::kKneeReach, lift, top, s.end_frame, clip.fps, 0.01);
      add_move(facts.hip_swing, gait::ControllerId::kHipSwing, swing_progress(clip, side, s), s.toe_off_frame,
               s.end_frame, clip.fps, 0.5);
      ++facts.strides;
    }
  }
  if (facts.strides == 0)
    return Diagnostics{{"", 0, 0, "the capture has no steady stride (heel strike, toe off, heel strike)"}};
  // A stride is two steps; stance = two double supports + one single support, so each double support
  // is (stance - 1/2) of the stride, and the style counts double support per step: 2 stance - 1.
  style.tempo_steps_per_min = std::clamp(120.0 / median(durations), 20.0, 250.0);
  style.step_length_leg_lengths =
      std::clamp(0.5 * std::abs(median(lengths)) / clip.body.leg_length_m(), 0.2, 1.5);
  style.double_support_share = std::clamp(2.0 * median(stance) - 1.0, 0.05, 0.45);
  style.knee_swing_peak_deg = std::clamp(median(peaks), 20.0, 110.0);
  style.knee_peak_share = std::clamp(median(peak_shares), 0.1, 0.6);
  style.lead_knee_contact_deg = std::clamp(median(contact), 0.0, 30.0);
  style.heel_strike_knee_deg = style.lead_knee_contact_deg;  // the heel strikes with the capture's knee
  style.knee_loading_deg = std::clamp(median(loading), 0.0, 45.0);
  style.knee_midstance_deg = std::clamp(median(midstance), 0.0, 30.0);
  style.trail_knee_contact_deg = std::clamp(median(trailing), 0.0, 40.0);
  style.toe_off_knee_deg = std::clamp(median(toe_off_knee), 0.0, 70.0);
  facts.style = style;
  return facts;
}

struct Fit {
  std::string fll;
  std::size_t samples = 0;
  double before = 0.0, after = 0.0;
  std::string changes;  // in words, a line per term that moved
};

// Where a term's membership is highest: a triangle's vertex, a trapezoid's plateau middle, a bell's centre.
std::optional<double> peak_of(const fuzzy::Term& t) {
  using fuzzy::TermType;
  if (t.type == TermType::Triangle && t.parameters.size() == 3) return t.parameters[1];
  if (t.type == TermType::Trapezoid && t.parameters.size() == 4) return 0.5 * (t.parameters[1] + t.parameters[2]);
  if ((t.type == TermType::Bell || t.type == TermType::Gaussian) && !t.parameters.empty()) return t.parameters[0];
  if (t.type == TermType::Constant && t.parameters.size() == 1) return t.parameters[0];
  return std::nullopt;
}

// What training changed, in words: per term that moved, where it now peaks (for an output: the speed it
// stands for, faster or slower), and the shape's numbers before and after.
std::string describe_changes(const fuzzy::Engine& before, const fuzzy::Engine& after) {
  std::ostringstream words;
  words.precision(3);
  const auto variables = [](const fuzzy::Engine& e) {
    std::vector<std::pair<const fuzzy::Variable*, bool>> all;
    for (const auto& v : e.inputs) all.emplace_back(&v, true);
    for (const auto& v : e.outputs) all.emplace_back(&v, false);
    return all;
  };
  const auto a = variables(before), b = variables(after);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const auto& [old_variable, input] = a[i];
    const auto& new_variable = *b[i].first;
    for (std::size_t t = 0; t < old_variable->terms.size() && t < new_variable.terms.size(); ++t) {
      const auto& was = old_variable->terms[t];
      const auto& now = new_variable.terms[t];
      if (was.parameters == now.parameters) continue;
      words << "  " << old_variable->name << " is " << was.name << ": ";
      const auto p0 = peak_of(was), p1 = peak_of(now);
      if (p0 && p1) {
        // delta runs from -1 at the move's start to +1 at arrival; alpha and sole_to_surface from 1 to 0.
        const bool later = old_variable->name == "delta" ? *p1 > *p0 : *p1 < *p0;
        if (input)
          words << "highest at " << *p0 << " -> " << *p1 << " (" << (later ? "later" : "earlier") << " in the move)";
        else
          words << "stands for " << *p0 << " -> " << *p1 << " (" << (*p1 > *p0 ? "faster" : "slower") << ")";
      } else {
        words << "reshaped";
      }
      words << "; " << fuzzy::to_string(was.type) << " ";
      for (double v : was.parameters) words << v << " ";
      words << "->";
      for (double v : now.parameters) words << " " << v;
      words << "\n";
    }
  }
  return words.str();
}

Result<Fit> fit_controller(const std::string& text, const std::string& label, const learn::Dataset& data,
                           const CaptureTrainingOptions& a) {
  auto engine = fuzzy::read_fll(text, label);
  if (!engine) return engine.errors();
  Fit fit{text, data.rows(), std::nan(""), std::nan(""), {}};
  if (data.rows() < 8) return fit;  // too little to learn from: keep the controller
  auto description = learn::network_from_engine(*engine, label);
  if (!description) return description.errors();
  auto network = learn::Network::build(*description).value();
  fit.before = learn::root_mean_square_error(learn::predict(network, data), data.targets);
  learn::TrainingOptions options;
  options.epochs = a.epochs;
  options.step_size = a.step_size;
  auto summary = learn::train(network, data, nullptr, options);
  if (!summary) return summary.errors();
  fit.after = summary->best_training_rmse;
  const fuzzy::Engine before_training = *engine;
  learn::write_parameters(network, engine.value());
  fit.changes = describe_changes(before_training, *engine);
  fit.fll = fuzzy::write_fll_over(text, *engine);  // the starting file's comments and layout kept
  return fit;
}

}  // namespace

Result<motion::Clip> clip_from_stride_table(const std::filesystem::path& table, const StrideTiming& a) {
  const std::string path = table.string();
  auto text = motion::read_text_file(table);
  if (!text) return text.errors();
  std::istringstream in(*text);
  std::vector<double> percent, knee;
  std::ptrdiff_t percent_column = -1, knee_column = -1;
  Diagnostics problems;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (percent_column < 0) {
      const auto find = [&](const char* name) {
        return std::find(cells.begin(), cells.end(), name) - cells.begin();
      };
      percent_column = find("percent_stride");
      knee_column = find("knee_flexion_deg");
      if (percent_column == static_cast<std::ptrdiff_t>(cells.size()) ||
          knee_column == static_cast<std::ptrdiff_t>(cells.size()))
        return Diagnostics{{path, number, 1, "expected a header with percent_stride and knee_flexion_deg"}};
      continue;
    }
    try {
      percent.push_back(std::stod(cells.at(static_cast<std::size_t>(percent_column))));
      knee.push_back(std::stod(cells.at(static_cast<std::size_t>(knee_column))));
    } catch (const std::exception&) {
      problems.push_back(
          {path, number, 1, "expected numbers in the percent_stride and knee_flexion_deg columns"});
    }
  }
  if (!problems.empty()) return problems;
  if (percent.size() < 4) return Diagnostics{{path, 0, 0, "expected at least 4 rows of the stride"}};
  motion::Clip clip;
  clip.fps = 100.0 / a.stride_s;  // one frame per percent of the stride
  const double scale = a.leg_length_m / clip.body.leg_length_m();
  clip.body.thigh_m *= scale, clip.body.shank_m *= scale, clip.body.ankle_height_m *= scale;
  const auto knee_at = [&](double p) {
    const auto upper = std::upper_bound(percent.begin(), percent.end(), p) - percent.begin();
    if (upper == 0) return knee.front();
    if (upper == static_cast<std::ptrdiff_t>(percent.size())) return knee.back();
    const auto i = static_cast<std::size_t>(upper - 1);
    return knee[i] + (knee[i + 1] - knee[i]) * (p - percent[i]) / (percent[i + 1] - percent[i]);
  };
  for (std::size_t i = 0; i < 800; ++i) {  // 8 strides
    motion::Frame frame;
    frame.time_s = static_cast<double>(i) / clip.fps;
    frame.root.x = a.stride_length_m * static_cast<double>(i) / 100.0;
    for (int side : {motion::kRight, motion::kLeft}) {
      const double p = std::fmod(static_cast<double>(i) + (side == motion::kLeft ? 50.0 : 0.0), 100.0);
      frame.legs[side].knee_deg = knee_at(p);
      frame.legs[side].contact = p < a.toe_off_percent;
    }
    clip.frames.push_back(frame);
  }
  return clip;
}


Result<TrainedSet> train_from_clip(const motion::Clip& capture, const SetFiles& from,
                                   const CaptureTrainingOptions& options) {
  return train_from_clips({{"capture", &capture}}, from, options);
}

namespace {

void add_rows(learn::Dataset& into, const learn::Dataset& rows) {
  for (std::size_t r = 0; r < rows.rows(); ++r) into.add_row(rows.input_row(r), rows.targets[r]);
}

// A capture's walk as a point on the speed axis: v / sqrt(g L) = (s / L) f sqrt(L / g), from its measured
// step (in leg lengths) and cadence (steps per second) and its leg length.
double speed_of(const gait::Style& style, double leg_length_m) {
  return gait::dimensionless_speed(style.step_length_leg_lengths * leg_length_m * style.tempo_steps_per_min / 60.0,
                                   leg_length_m);
}

std::string term_name(const std::string& name, std::size_t k) {
  std::string id;
  for (char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id.front()))) id = "capture_" + id;
  return id + "_" + std::to_string(k + 1);
}

}  // namespace

Result<TrainedSet> train_from_clips(const std::vector<NamedCapture>& captures, const SetFiles& from,
                                    const CaptureTrainingOptions& options) {
  if (options.epochs == 0 || !(options.step_size > 0.0))
    return Diagnostics{{"", 0, 0, "training: expected at least one epoch and a positive step size"}};
  if (captures.empty()) return Diagnostics{{"", 0, 0, "training: expected at least one capture"}};
  auto start_style = read_style(from);
  if (!start_style) return start_style.errors();
  std::vector<CaptureFacts> all;
  for (const auto& c : captures) {
    auto measured = measure(*c.clip, *start_style);
    if (!measured) {
      auto errors = measured.errors();
      if (captures.size() > 1)
        for (auto& e : errors) e.message = c.name + ": " + e.message;
      return errors;
    }
    all.push_back(std::move(measured).value());
  }
  // The swing controllers learn from every capture's swings at once: one set for all the speeds.
  CaptureFacts pooled = all.front();
  for (std::size_t i = 1; i < all.size(); ++i) {
    add_rows(pooled.knee_lift, all[i].knee_lift);
    add_rows(pooled.knee_reach, all[i].knee_reach);
    add_rows(pooled.hip_swing, all[i].hip_swing);
    pooled.strides += all[i].strides;
  }

  TrainedSet trained;
  trained.strides = pooled.strides;
  trained.style_fll = from.style_fll;
  trained.frontal_fll = from.frontal_fll;
  std::ostringstream report;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& style = all[i].style;
    if (captures.size() > 1) report << captures[i].name << ": " << all[i].strides << " steady strides, ";
    report << "style: tempo " << style.tempo_steps_per_min << " steps/min, step length "
           << style.step_length_leg_lengths << " leg lengths, stance " << 50.0 * (1.0 + style.double_support_share)
           << " % of the stride, swing knee peak " << style.knee_swing_peak_deg << " deg at "
           << 100.0 * style.knee_peak_share << " % of the swing; stance knee " << style.lead_knee_contact_deg
           << " deg at contact, " << style.knee_loading_deg << " loading, " << style.knee_midstance_deg
           << " mid stance, " << style.trail_knee_contact_deg << " trailing, " << style.toe_off_knee_deg
           << " at toe off\n";
  }
  // Two candidate sets: the swing progress (hip_swing) as the starting set has it, or fitted to the
  // capture's ankle progress too; the walk calibration keeps the one whose walk follows the capture better.
  std::array<std::string, gait::kControllerCount> kept, fitted;
  for (std::size_t k = 0; k < gait::kControllerCount; ++k) {
    const auto id = static_cast<gait::ControllerId>(k);
    const std::string stem = gait::controller_info(id).file;
    kept[k] = fitted[k] = from.fll[k];
    const learn::Dataset* data = id == gait::ControllerId::kKneeLift    ? &pooled.knee_lift
                                 : id == gait::ControllerId::kKneeReach ? &pooled.knee_reach
                                 : id == gait::ControllerId::kHipSwing  ? &pooled.hip_swing
                                                                        : nullptr;
    if (!data) continue;
    const auto fit = fit_controller(kept[k], stem + ".fll", *data, options);
    if (!fit) return fit.errors();
    fitted[k] = fit->fll;
    if (id != gait::ControllerId::kHipSwing) kept[k] = fit->fll;
    if (std::isnan(fit->after))
      report << stem << ": kept as it was (" << fit->samples
             << " samples: the source has no swing foot path)\n";
    else
      report << stem << ": " << fit->samples << " samples, normalized speed RMSE " << fit->before << " before, "
             << fit->after << " after\n"
             << fit->changes;
  }
  // The candidate sets' engines, read as any set's files are (set_files.hpp).
  const auto engines_of = [&](const std::array<std::string, gait::kControllerCount>& texts) {
    return read_engines(SetFiles{"trained set", texts, std::nullopt, std::nullopt, std::nullopt});
  };
  std::vector<gait::Style> styles;
  for (const auto& f : all) styles.push_back(f.style);
  trained.fll = kept;
  if (options.calibrate) {
    auto kept_engines = engines_of(kept), fitted_engines = engines_of(fitted);
    if (!kept_engines) return kept_engines.errors();
    if (!fitted_engines) return fitted_engines.errors();
    // Each capture calibrates its own style with the same controllers; the fitted hip_swing is kept when the
    // walks follow their captures closer with it, over all of them.
    std::vector<Calibrated> with_kept, with_fitted;
    std::vector<std::string> kept_reports, fitted_reports;
    WalkScore kept_total, fitted_total;
    for (std::size_t i = 0; i < all.size(); ++i) {
      std::ostringstream kept_report, fitted_report;
      with_kept.push_back(calibrate_style(*kept_engines, all[i].style, *captures[i].clip, kept_report));
      with_fitted.push_back(calibrate_style(*fitted_engines, all[i].style, *captures[i].clip, fitted_report));
      kept_reports.push_back(kept_report.str());
      fitted_reports.push_back(fitted_report.str());
      for (auto [total, c] : {std::pair{&kept_total, &with_kept.back()}, std::pair{&fitted_total, &with_fitted.back()}}) {
        total->rmse_deg += c->score.rmse_deg;
        total->broken_limits += c->score.broken_limits;
      }
    }
    const bool fit_progress = fitted_total.better_than(kept_total);
    trained.fll = fit_progress ? fitted : kept;
    trained.broken_limits = (fit_progress ? fitted_total : kept_total).broken_limits;
    report << "hip_swing: "
           << (fit_progress ? "fitted to the capture's ankle progress" : "kept from the starting set")
           << " (the walk then follows the capture closer)\n";
    for (std::size_t i = 0; i < all.size(); ++i) {
      styles[i] = (fit_progress ? with_fitted : with_kept)[i].style;
      if (captures.size() > 1) report << captures[i].name << ": ";
      report << (fit_progress ? fitted_reports : kept_reports)[i];
    }
  }
  trained.style = styles.front();
  if (captures.size() > 1) {
    // The style follows the speed: a style controller whose terms are the captures' speeds, every key but
    // the tempo from that capture's calibrated style; style.json keeps the tempo and step of the capture in
    // the middle of the speeds (a walk asked for no speed).
    std::vector<std::size_t> order(all.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::vector<double> speed(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) speed[i] = speed_of(styles[i], captures[i].clip->body.leg_length_m());
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return speed[x] < speed[y]; });
    // Captures within 0.005 of one speed are one point of the style controller, the mean of their styles
    // (one walker at one speed, two ways): its terms need distinct speeds.
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i : order) {
      if (groups.empty() || speed[i] > speed[groups.back().front()] + 0.005) groups.emplace_back();
      groups.back().push_back(i);
    }
    if (groups.size() < 2)
      return Diagnostics{{"", 0, 0, "training: the captures all walk at one speed (v / sqrt(g L) " +
                                        fuzzy::format_number(speed[order.front()]) +
                                        "): give captures at different speeds, or train on one"}};
    std::vector<motion::SpeedGroup> points;
    std::vector<gait::Style> at;
    for (const auto& group : groups) {
      motion::SpeedGroup point;
      std::string name;
      gait::Style mean = styles[group.front()];
      for (const auto& m : gait::style_members()) mean.*m.member = 0.0;
      for (std::size_t i : group) {
        name += (name.empty() ? "" : "_") + captures[i].name;
        point.speed += speed[i] / static_cast<double>(group.size());
        for (const auto& m : gait::style_members()) mean.*m.member += styles[i].*m.member / static_cast<double>(group.size());
      }
      point.name = term_name(name, points.size());
      point.step_leg_lengths = mean.step_length_leg_lengths;
      points.push_back(std::move(point));
      at.push_back(mean);
    }
    std::vector<std::string> members;
    for (const auto& m : gait::style_members())
      if (std::string_view(m.name) != "tempo_steps_per_min" && std::string_view(m.name) != "step_length_leg_lengths")
        members.emplace_back(m.name);
    trained.style_fll = write_style_fll(points, at, members);
    trained.style = styles[order[order.size() / 2]];
    trained.follows_speed = true;
    report << "style controller: the key poses at the captures' speeds (v / sqrt(g L)";
    for (const auto& p : points) report << " " << p.name << " " << p.speed;
    report << "), linear between\n";
  }
  trained.report = report.str();
  return trained;
}

std::string write_trained_set(const TrainedSet& trained, const std::filesystem::path& folder,
                              const std::string& report) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return folder.string() + ": cannot create the folder (" + ec.message() + ")";
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t k = 0; k < gait::kControllerCount; ++k)
    files.emplace_back(std::string(gait::controller_info(static_cast<gait::ControllerId>(k)).file) + ".fll",
                       trained.fll[k]);
  // One capture: style.json names every key, and the starting set's style controller, which goes with it,
  // gives only the step at an asked speed (`walk --speed`). Several: the trained style controller gives every
  // key by speed, and style.json only the tempo and step of a walk asked for no speed.
  const std::vector<std::string> defaults{"tempo_steps_per_min", "step_length_leg_lengths"};
  files.emplace_back("style.json", trained.follows_speed ? gait::write_style_json(trained.style, defaults)
                                                         : gait::write_style_json(trained.style));
  if (trained.style_fll) files.emplace_back("style.fll", *trained.style_fll);
  if (trained.frontal_fll) files.emplace_back("frontal.fll", *trained.frontal_fll);
  files.emplace_back("report.txt", report);
  for (const auto& [name, text] : files)
    if (auto problem = io::write_file_atomically(folder / name, text); !problem.empty()) return problem;
  return "";
}

}  // namespace fuzzygait::training
