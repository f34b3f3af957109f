// Walks one character for two seconds with the installed static C++ layers.
#include <cstdio>
#include <fuzzygait/body/anthropometry.hpp>
#include <fuzzygait/gait/walk.hpp>

int main() {
  using namespace fuzzygait;
  const world::Terrain terrain;
  auto set = gait::ControllerSet::load_builtin("default");
  if (!set) return 1;
  gait::WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto gait = gait::Gait::build(settings, terrain, *set);
  if (!gait) return 1;
  const auto walk = gait::simulate_walk(*gait, {.steps = 3});
  std::printf("C++ gait walked %d steps\n", walk.steps_taken);
  return walk.steps_taken == 3 ? 0 : 1;
}
