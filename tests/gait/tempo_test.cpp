// The walk keeps the tempo it is asked for: the time between heel strikes, taken from the gait's own clock at
// each landing (to its internal step, 1/480 s: 0.4 % at 110 steps/min; frames would round it to 1/60 s, +-3 %),
// is the tempo's step period. The heel reaches the ground a few milliseconds before the period ends (it lands on contact),
// so the cadence runs 0.6-1.5 % above the tempo; more than 2.5 % either way is a walk out of time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

struct TempoCase {
  const char* controllers;
  const char* terrain;
  double height_m;
  double tempo;
};

// Steps per minute from the median time between landings after the first two steps (the start).
double measured_cadence(const TempoCase& p) {
  const auto walk = stepped_walk(p.controllers, p.terrain, p.height_m, p.tempo);
  if (!walk.gait) return 0.0;
  const Gait* gait = &*walk.gait;
  auto ws = gait->controllers().make_workspace();
  auto state = gait->start({});
  std::vector<double> landings;
  while (landings.size() < 12 && state.time_s < 30.0) {
    gait->step(state, ws);
    if (state.landed) landings.push_back(state.time_s);
  }
  std::vector<double> periods;
  for (std::size_t k = 3; k < landings.size(); ++k) periods.push_back(landings[k] - landings[k - 1]);
  if (periods.empty()) return 0.0;
  std::nth_element(periods.begin(), periods.begin() + static_cast<long>(periods.size() / 2), periods.end());
  return 60.0 / periods[periods.size() / 2];
}

class Tempo : public ::testing::TestWithParam<TempoCase> {};

TEST_P(Tempo, HeelStrikesComeAtTheTempo) {
  const TempoCase& p = GetParam();
  const double cadence = measured_cadence(p);
  std::printf("%s, %s, %.2f m, tempo %.0f: %.2f steps/min (%+.2f %%)\n", p.controllers, p.terrain, p.height_m, p.tempo,
              cadence, 100.0 * (cadence / p.tempo - 1.0));
  EXPECT_NEAR(cadence / p.tempo, 1.0, 0.025);
}

INSTANTIATE_TEST_SUITE_P(
    PresetsBodiesTempos, Tempo,
    ::testing::Values(TempoCase{"default", "flat", 1.75, 110}, TempoCase{"default", "flat", 1.75, 90},
                      TempoCase{"default", "flat", 1.75, 130}, TempoCase{"light", "flat", 1.5, 124},
                      TempoCase{"heavy", "flat", 1.95, 90}, TempoCase{"heavy", "flat", 1.75, 110},
                      TempoCase{"default", "slope:6", 1.75, 110}, TempoCase{"default", "slope:-6", 1.75, 110},
                      TempoCase{"default", "stairs:0.17:0.28:8", 1.75, 100}));

}  // namespace
}  // namespace fuzzygait::gait::testing
