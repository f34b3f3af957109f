#pragma once
// Fitting a set's style controller (style.fll) to people's walk at several speeds: the key poses and timing
// of each speed group (Schwartz 2008: mean and SD curves of hip, knee and ankle, stance share) found by
// walking the set, a coordinate search from the same candidates for every group, and written as fuzzy rules
// whose terms are the groups' speeds (between two groups the values move linearly). The search walks the
// set: what it keeps is what the walk does, physical checks included, not what the parameters promise.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/motion/speed_groups.hpp"
#include "fuzzygait/training/group_walk.hpp"

namespace fuzzygait::training {

// A Style member the fit moves, and the values it tries.
struct StyleKnob {
  const char* member;  // a style.json key
  std::vector<double> candidates;
};
// The members that shape the walk through its key poses and timing, each over its useful range.
std::vector<StyleKnob> default_style_knobs();

struct StyleFitOptions {
  std::vector<double> heights_m{1.55, 1.75, 1.95};  // every group is walked by each body
  int rounds = 4;  // passes over every group and knob with the probes, after level_rounds without
  int steps = 14;                                   // per walk
  double smoothness = 40.0;  // loss per squared second difference of a knob across groups (share of its span)
  // Ground every group's style must also walk cleanly (physically_clean), by the middle body: a candidate
  // that breaks a check there costs 1000 a walk, however close it brings the level walk to people's.
  std::vector<std::string> probe_terrains{"slope:8",           "slope:-12",           "slope:15",
                                          "slope:-15",         "stairs:0.17:0.28:6",  "stairs:-0.17:0.28:6",
                                          "stairs:0.15:0.32:6", "stairs:-0.18:0.26:6"};
  // The first rounds search on level ground alone (closer to people, quickly), the rest with the probes.
  int level_rounds = 3;
  // Hold every walk to the starting set's smoothness where it exceeds SmoothnessLimits (the knee's fold, the
  // hip's jolts, the pace, the cadence; level ground, probes and midpoints), and the walk asked for no speed
  // to Winter's limits: the fit then keeps what tests/gait holds the shipped sets to, and comes less close.
  bool hold_smoothness = false;
  // The style keys to fit, from default_style_knobs() (empty: all of them).
  std::vector<std::string> keys;
};

// How far a walk is from its group: RMSE of hip (offset removed), knee and ankle, the share of the cycle out
// of the 1 SD band, correlation under 0.96 (ankle 0.85), stance, swing knee peak and loading peak beyond
// 1.5 points, 3 and 4 deg, the pelvis's excursion out of people's where it is known; a walk that stalls or breaks a physical check costs 1000. Lower is closer.
double group_loss(const GroupWalk& walk, const motion::SpeedGroup& group);

struct StyleFit {
  std::vector<motion::SpeedGroup> groups;
  std::vector<gait::Style> styles;  // per group: the key poses found
  std::vector<double> losses;       // per group, summed over the bodies
  std::vector<std::string> members; // the knobs written to style.fll, with step_length_leg_lengths
  std::string style_fll;            // the style controller
};

// round (1-based), rounds, group index, the group's loss now.
using StyleFitProgress = std::function<void(int, int, std::size_t, double)>;

// Starts each group from `start`'s style at the group's speed (style.json, and its style controller if any);
// the joint controllers are start's, given as `engines` (the same files).
Result<StyleFit> fit_style(const std::array<fuzzy::Engine, gait::kControllerCount>& engines,
                           const gait::ControllerSet& start, const std::vector<motion::SpeedGroup>& groups,
                           const StyleFitOptions& options = {}, const StyleFitProgress& progress = {});

// The style controller's FLL for per-group values of `members` (and the groups' step lengths).
std::string write_style_fll(const std::vector<motion::SpeedGroup>& groups, const std::vector<gait::Style>& styles,
                            const std::vector<std::string>& members);

}  // namespace fuzzygait::training
