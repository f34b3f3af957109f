#pragma once
// The walk every bench_gait benchmark steps, so that character_step/fuzzygait and character_step/fuzzylite
// measure the same gait side by side: the built-in "default" set, flat ground, a 1.75 m adult, the set's
// step length and tempo, the internal step 1/480 s, warmed up past its first steps.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::bench {

struct BenchWalk {
  std::unique_ptr<gait::ControllerSet> set;
  std::unique_ptr<world::Terrain> terrain;
  std::unique_ptr<gait::Gait> gait;

  static const BenchWalk& get() {
    static const BenchWalk walk = make();
    return walk;
  }

 private:
  static BenchWalk make() {
    BenchWalk w;
    auto set = gait::ControllerSet::load_builtin("default");
    if (!set) {
      std::fprintf(stderr, "bench_gait: %s", to_string(set.errors()).c_str());
      std::abort();
    }
    w.set = std::make_unique<gait::ControllerSet>(std::move(set).value());
    w.terrain = std::make_unique<world::Terrain>();
    gait::WalkSettings settings;
    settings.body = body::from_height(1.75);
    auto g = gait::Gait::build(settings, *w.terrain, *w.set);
    if (!g) std::abort();
    w.gait = std::make_unique<gait::Gait>(std::move(g).value());
    return w;
  }
};

// A state two seconds into the walk (about four steps): the loop measures steady walking, not the start.
inline gait::CharacterState warmed_state(const gait::Gait& gait, gait::ControllerSet::Workspace& workspace) {
  auto state = gait.start({});
  while (state.time_s < 2.0) gait.step(state, workspace);
  return state;
}

}  // namespace fuzzygait::bench
