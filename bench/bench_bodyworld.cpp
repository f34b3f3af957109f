// The queries a character step makes per leg per frame, so their cost in the 1 us step budget is known.
#include <benchmark/benchmark.h>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/body/kinematics.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace {

using namespace fuzzygait;

void leg_forward_kinematics(benchmark::State& state) {
  const body::SegmentLengths segments = body::from_height(1.75);
  body::LegAngles angles{0.3, 0.6, -0.1, 0.2};
  for (auto _ : state) {
    benchmark::DoNotOptimize(angles);
    const body::LegPoints points = body::leg_points(segments, {0.0, 0.9}, 0.05, angles);
    benchmark::DoNotOptimize(points);
    angles.hip += 1e-9;
  }
}
BENCHMARK(leg_forward_kinematics);

void leg_inverse_kinematics(benchmark::State& state) {
  const body::SegmentLengths segments = body::from_height(1.75);
  Vec2 target{0.2, 0.1};
  for (auto _ : state) {
    benchmark::DoNotOptimize(target);
    const auto solution = body::solve_leg_ik(segments, {0.0, 0.85}, 0.05, target, 0.0);
    benchmark::DoNotOptimize(solution);
    target.x += 1e-9;
  }
}
BENCHMARK(leg_inverse_kinematics);

world::Terrain mixed_terrain(int stairs) {
  world::SceneDescription scene{{world::flat_segment(2.0), world::stairs_segment(0.17, 0.28, stairs),
                                 world::slope_segment(-8.0, 20.0)}};
  return *world::Terrain::build(scene);
}

void terrain_height_at(benchmark::State& state) {
  const world::Terrain terrain = mixed_terrain(static_cast<int>(state.range(0)));
  double x = 0.0;
  const double span = terrain.scene_end_x() + 4.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(terrain.height_at(x));
    x += 0.0137;
    if (x > span) x -= span;
  }
}
BENCHMARK(terrain_height_at)->Arg(10)->Arg(1000);

void terrain_signed_distance(benchmark::State& state) {
  const world::Terrain terrain = mixed_terrain(static_cast<int>(state.range(0)));
  double x = 0.0;
  const double span = terrain.scene_end_x() + 4.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(terrain.signed_distance({x, terrain.height_at(x) + 0.02}));
    x += 0.0137;
    if (x > span) x -= span;
  }
}
BENCHMARK(terrain_signed_distance)->Arg(10)->Arg(1000);

}  // namespace
