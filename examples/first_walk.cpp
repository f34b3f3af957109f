// The same walk from C++, through the layers the C API wraps: the whole walk as a clip of frames.
#include <cstdio>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/world/terrain.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

int main() {
  using namespace fuzzygait;
  auto set = gait::ControllerSet::load_builtin("default");
  auto stairs = world::Terrain::build(world::parse_terrain_spec("stairs:0.17:0.28:10").value());
  if (!set || !stairs) return 1;
  gait::WalkSettings settings;
  settings.body = body::from_height(1.8);
  settings.speed_m_per_s = 1.1;  // the set chooses the step people take at that speed
  auto walk = gait::Gait::build(settings, *stairs, *set);
  if (!walk) {
    std::fprintf(stderr, "first_walk: %s\n", to_string(walk.errors()).c_str());
    return 1;
  }
  const motion::Clip clip = gait::simulate_walk(*walk, {12, 60.0, {}}).clip;  // 12 steps at 60 frames/s
  for (std::size_t f = 0; f < clip.frames.size(); f += 15)
    std::printf("%5.2f s  hip at x %.2f m  left knee %5.1f deg\n", clip.frames[f].time_s, clip.frames[f].root.x,
                clip.frames[f].legs[motion::kLeft].knee_deg);
  return 0;
}
