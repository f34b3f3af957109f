// Training's calibration by walking the trained set (train_calibration.hpp).
#include "fuzzygait/training/train_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/motion/knee_figures.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/reference_curves.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::training {
namespace {

// The limits on trained walks, each with a margin so that what the calibration accepts still passes once written
// to motion.csv and read back (rounding), and on a body a little different from the one it walked.
constexpr double kStanceMarginPoints = 3.5;  // the limit: 5 points of the stride
constexpr double kPeakMarginDeg = 6.0;       // the limit: 8 deg
constexpr double kLeastCorrelation = 0.92;   // the limit: 0.9
// The walk's physical checks (tests/gait), with margins.
constexpr double kMostSegmentDriftM = 0.0005, kMostPenetrationM = 0.003, kMostFloatM = 0.007,
                 kMostSlideM = 0.0035, kLeastClearanceM = 0.007;

// The walk as `analyze` sees its motion.bvh (contacts from the feet, as in a capture) counts too, as much
// as the two walks' mean, with the limits themselves less a little: the two ways of finding the events
// differ by a few points of stance, and a walk judged either way should pass.
constexpr double kAnalyzedWeight = 1.0, kAnalyzedStanceMarginPoints = 4.5, kAnalyzedLeastCorrelation = 0.9;

constexpr int kWalkSteps = 16;

int limits_broken(const motion::KneeFigures& got, const motion::KneeFigures& want,
                  const motion::PhysicalChecks& k) {
  int broken = 0;
  broken += std::abs(got.stance_percent - want.stance_percent) > kStanceMarginPoints;
  broken += std::abs(got.swing_peak_deg - want.swing_peak_deg) > kPeakMarginDeg;
  broken += !(motion::compare_curves(got.knee, want.knee).r >= kLeastCorrelation);
  broken += !(k.max_segment_deviation_m < kMostSegmentDriftM);
  broken += !(k.max_penetration_m <= kMostPenetrationM);
  broken += !(k.max_support_float_m <= kMostFloatM);
  broken += !(k.max_contact_slide_m <= kMostSlideM);
  broken += !(k.min_swing_toe_clearance_m >= kLeastClearanceM);
  return broken;
}

// The values a parameter may take: its measured value and the candidates around it, within its range.
struct Knob {
  const char* name;
  double gait::Style::*member;
  std::vector<double> candidates;
};

std::vector<Knob> knobs(const gait::Style& m) {
  auto around = [](double measured, std::initializer_list<double> offsets, double lo, double hi) {
    std::vector<double> v;
    for (double d : offsets) v.push_back(std::clamp(measured + d, lo, hi));
    return v;
  };
  const double share = m.knee_peak_share;
  const double contact = m.heel_strike_knee_deg;
  return {
      // The knee the heel strikes with: the capture's, or less (the walk's pelvis at contact may sit lower
      // or further back than the capture's), or straight as the starting sets land.
      {"heel_strike_knee_deg",
       &gait::Style::heel_strike_knee_deg,
       {contact, 0.0, 0.25 * contact, 0.5 * contact, 0.75 * contact}},
      // The lift's peak comes earlier in the walk's swing than the capture's knee peak (the foot still
      // passes under the hip), by how much depends on the body and the style.
      {"knee_peak_share",
       &gait::Style::knee_peak_share,
       {share, std::max(0.1, 0.75 * share), std::max(0.1, 0.5 * share), std::max(0.1, 0.35 * share)}},
      {"toe_clearance_m", &gait::Style::toe_clearance_m, {0.02, 0.015, 0.01}},
      // Where the pelvis is at contact, between the trailing ball and the leading ankle.
      {"contact_split", &gait::Style::contact_split, {0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6}},
      // The knee the contact pose is planned with: the walk lands when the heel first reaches the ground,
      // which with the pelvis still behind its plan is a straighter knee than planned.
      {"lead_knee_contact_deg",
       &gait::Style::lead_knee_contact_deg,
       {m.lead_knee_contact_deg, 0.0, 3.0, 6.0, 10.0, 15.0, 20.0, 25.0}},
      {"knee_loading_deg", &gait::Style::knee_loading_deg,
       around(m.knee_loading_deg, {-6.0, -3.0, 3.0}, 0.0, 45.0)},
      {"knee_midstance_deg", &gait::Style::knee_midstance_deg,
       around(m.knee_midstance_deg, {-6.0, -3.0, 3.0}, 0.0, 30.0)},
      {"trail_knee_contact_deg", &gait::Style::trail_knee_contact_deg,
       around(m.trail_knee_contact_deg, {-6.0, -3.0, 3.0, 6.0}, 0.0, 40.0)},
      {"swing_sole_toes_up_deg", &gait::Style::swing_sole_toes_up_deg, {0.0, 4.0, 8.0, 12.0}},
      {"toe_off_knee_deg", &gait::Style::toe_off_knee_deg,
       around(m.toe_off_knee_deg, {-10.0, -5.0, 5.0}, 0.0, 70.0)},
      {"heel_strike_ankle_deg", &gait::Style::heel_strike_ankle_deg, {-5.0, 0.0, 5.0, 10.0}},
      {"toe_off_heel_rise_deg", &gait::Style::toe_off_heel_rise_deg, {25.0, 35.0, 45.0}},
      {"heel_rise_share", &gait::Style::heel_rise_share, {0.5, 0.6, 0.7, 0.8}},
      // Terminal swing on the way's line, the knee unfolding before the landing (captures extend early).
      {"knee_reach_share", &gait::Style::knee_reach_share, {1.0, 0.95, 0.9, 0.85, 0.8}},
  };
}

}  // namespace

// Adds how the walk scores as `analyze` sees its motion.bvh (contacts found from the feet, the capture's
// way); false when that view has no stride to compare.
bool add_analyzed(const motion::Clip& walk, const motion::KneeFigures& target, WalkScore& score) {
  auto bvh = motion::parse_bvh(motion::format_bvh(walk), "motion.bvh");
  if (!bvh) return false;
  auto seen = motion::extract_sagittal(*bvh);
  if (!seen) return false;
  const auto analyzed = motion::knee_figures(seen->clip);
  const auto similarity = motion::compare_curves(analyzed.knee, target.knee);
  if (!std::isfinite(similarity.rmse_deg)) return false;
  score.rmse_deg += kAnalyzedWeight * similarity.rmse_deg;
  score.broken_limits +=
      std::abs(analyzed.stance_percent - target.stance_percent) > kAnalyzedStanceMarginPoints;
  score.broken_limits += !(similarity.r >= kAnalyzedLeastCorrelation);
  return true;
}

WalkScore score_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                      const gait::Style& style, const motion::Clip& capture,
                      const motion::KneeFigures& target) {
  constexpr double kNoWalk = 1e3;
  const WalkScore unusable{kNoWalk, 100};
  auto set = gait::ControllerSet::build(engines, style, "trained set");
  if (!set) return unusable;
  static const auto flat = world::Terrain::build(world::parse_terrain_spec("flat").value());
  if (!flat) return unusable;
  WalkScore score;
  const std::array<body::SegmentLengths, 2> bodies{capture.body, body::from_height(1.75)};
  for (const auto& b : bodies) {
    gait::WalkSettings settings;
    settings.body = b;
    auto gait = gait::Gait::build(settings, *flat, *set);
    if (!gait) return unusable;
    const auto walk = gait::simulate_walk(*gait, {kWalkSteps, 60.0, {}});
    const auto got = motion::knee_figures(walk.clip);
    const motion::TerrainPolyline ground(flat->vertices_between(walk.min_x - 0.5, walk.max_x + 0.5));
    const auto checks = motion::check_physics(walk.clip, ground);
    const double rmse = motion::compare_curves(got.knee, target.knee).rmse_deg;
    if (!std::isfinite(rmse)) return unusable;
    score.rmse_deg += rmse / static_cast<double>(bodies.size());
    score.broken_limits += limits_broken(got, target, checks);
    if (&b == &bodies[1] && !add_analyzed(walk.clip, target, score)) return unusable;
  }
  return score;
}

Calibrated calibrate_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                           const gait::Style& measured, const motion::Clip& capture, std::ostream& report) {
  const auto target = motion::knee_figures(capture);
  gait::Style best = measured;
  WalkScore best_score = score_style(engines, best, capture, target);
  const WalkScore first = best_score;
  constexpr int kRounds = 2;
  for (int round = 0; round < kRounds; ++round) {
    for (const auto& knob : knobs(measured)) {
      const gait::Style start = best;
      for (double value : knob.candidates) {
        if (value == start.*(knob.member)) continue;
        gait::Style candidate = start;
        candidate.*(knob.member) = value;
        const auto score = score_style(engines, candidate, capture, target);
        if (score.better_than(best_score)) {
          best_score = score;
          best = candidate;
        }
      }
    }
  }
  report << "walk calibration: knee curve RMSE " << first.rmse_deg << " -> " << best_score.rmse_deg
         << " deg against the capture's (the mean of its body's and 1.75 m's walks, plus the 1.75 m walk as "
            "analyze"
            " sees it), limits broken "
         << first.broken_limits << " -> " << best_score.broken_limits << ";";
  for (const auto& knob : knobs(measured)) report << " " << knob.name << " " << best.*(knob.member);
  report << "\n";
  return {best, best_score};
}

}  // namespace fuzzygait::training
