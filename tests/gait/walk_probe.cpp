// A probe of the default set beyond the tests' matrix: 16 bodies (1.2-1.95 m and odd proportions) on flat
// ground, slopes of +-5, 10 and 15 deg and stairs up and down (15 and 18 cm risers on 25, 28 and 32 cm runs),
// at six step lengths (0.5-1.05 leg lengths) and three cadences (90, 110, 130 steps/min): 5472 walks of 14
// steps, judged by the matrix's limits (penetration 5 mm, support float 1 cm, sliding 5 mm, mid-swing
// clearance 5 mm) and for forced landings. Prints each walk past a limit and the worst figures; exits 1 if
// any. Not a ctest test: what it finds is reported in docs/benchmarks.md.
//   build/tests/gait/walk_probe [TIME_STEP_S [SET_DIR]]   (0: the default internal step; the default set)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace {

using namespace fuzzygait;

struct Body {
  std::string name;
  body::SegmentLengths lengths;
};

std::vector<Body> bodies() {
  std::vector<Body> all;
  for (double h : {1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.75, 1.8, 1.9, 1.95}) {
    char name[16];
    std::snprintf(name, sizeof name, "%.2f m", h);
    all.push_back({name, body::from_height(h)});
  }
  const auto odd = [](double thigh, double shank, double foot) {
    return body::build_segments_from_lengths(thigh, shank, foot).value();
  };
  all.push_back({"long thighs", odd(0.56, 0.40, 0.26)});
  all.push_back({"long shanks", odd(0.42, 0.56, 0.27)});
  all.push_back({"29 cm feet", odd(0.45, 0.45, 0.29)});
  all.push_back({"32 cm feet", odd(0.40, 0.40, 0.32)});
  all.push_back({"short shanks", odd(0.36, 0.26, 0.19)});
  all.push_back({"short thighs", odd(0.30, 0.40, 0.22)});
  return all;
}

std::vector<std::string> terrains() {
  std::vector<std::string> all = {"flat", "slope:5", "slope:-5", "slope:10", "slope:-10", "slope:15", "slope:-15"};
  for (const char* rise : {"0.15", "0.18"}) {
    for (const char* run : {"0.25", "0.28", "0.32"}) {
      all.push_back(std::string("stairs:") + rise + ":" + run + ":6");
      all.push_back(std::string("stairs:-") + rise + ":" + run + ":6");
    }
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  const double time_step = argc > 1 ? std::atof(argv[1]) : 0.0;
  const auto set = argc > 2 ? gait::ControllerSet::load(argv[2]) : gait::ControllerSet::load_builtin("default");
  if (!set.ok()) {
    std::fprintf(stderr, "walk_probe: %s\n", to_string(set.errors()).c_str());
    return 2;
  }
  int walks = 0, faults = 0;
  double clearance = 1.0, penetration = 0.0, slide = 0.0, float_m = 0.0;
  for (const auto& b : bodies()) {
    for (const auto& spec : terrains()) {
      for (double step : {0.5, 0.6, 0.7, 0.8, 0.9, 1.05}) {
        for (double tempo : {90.0, 110.0, 130.0}) {
          const auto terrain = world::Terrain::build(world::parse_terrain_spec(spec).value()).value();
          gait::WalkSettings settings;
          settings.body = b.lengths;
          settings.step_length_m = step * b.lengths.leg_length_m();
          settings.tempo_steps_per_min = tempo;
          if (time_step > 0.0) settings.time_step_s = time_step;
          const auto gait = gait::Gait::build(settings, terrain, *set);
          ++walks;
          if (!gait.ok()) {
            ++faults;
            std::printf("%s, %s, step %.2f, %.0f/min: %s\n", b.name.c_str(), spec.c_str(), step, tempo,
                        to_string(gait.errors()).c_str());
            continue;
          }
          const auto walk = gait::simulate_walk(*gait, {14, 60.0, {}});
          const motion::TerrainPolyline ground(terrain.vertices_between(walk.min_x - 0.5, walk.max_x + 0.5));
          const auto k = motion::check_physics(walk.clip, ground);
          clearance = std::min(clearance, k.min_swing_toe_clearance_m);
          penetration = std::max(penetration, k.max_penetration_m);
          slide = std::max(slide, k.max_contact_slide_m);
          float_m = std::max(float_m, k.max_support_float_m);
          if (walk.stalled || k.max_penetration_m > 0.005 || k.max_support_float_m > 0.01 ||
              k.max_contact_slide_m > 0.005 || k.min_swing_toe_clearance_m < 0.005) {
            ++faults;
            std::printf("%s, %s, step %.2f, %.0f/min: penetration %.1f mm, float %.1f mm, sliding %.1f mm, "
                        "clearance %.1f mm%s\n",
                        b.name.c_str(), spec.c_str(), step, tempo, 1000 * k.max_penetration_m,
                        1000 * k.max_support_float_m, 1000 * k.max_contact_slide_m,
                        1000 * k.min_swing_toe_clearance_m, walk.stalled ? ", forced landing" : "");
          }
        }
      }
    }
  }
  std::printf("%d walks, %d past a limit; worst: penetration %.2f mm, float %.2f mm, sliding %.2f mm, clearance %.2f mm\n",
              walks, faults, 1000 * penetration, 1000 * float_m, 1000 * slide, 1000 * clearance);
  return faults == 0 ? 0 : 1;
}
