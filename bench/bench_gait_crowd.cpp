// Crowd frames: 10,000 characters advanced by one 60 Hz frame (8 internal steps each at 1/480 s), on one
// core and on every core; and, for scale, the same crowd advanced by one internal step per call.
//   crowd_step/10000           one frame, the caller's thread alone, poses written
//   crowd_step_threads/10000   one frame over CrowdThreads(0): one worker per hardware thread (wall time)
//   crowd_internal_step/10000  one internal step (frame time = the gait's time step), one core
//   crowd_step_states_only/10000  crowd_step without writing the pose arrays
//   crowd_step_dt60/10000      crowd_step with the gaits' internal step at 1/60 s: one step per frame
//   crowd_step_threads_dt60/10000  crowd_step_threads at that internal step (wall time)
//   crowd_step_dt60_3d/10000   crowd_step_dt60 with every character posed in 3D (CrowdDescription::body3d)
// Counters: ns per character per call, and bytes per character (stepped state, pose output).
#include <benchmark/benchmark.h>

#include "bench_gait_setup.hpp"
#include "fuzzygait/gait/crowd.hpp"

namespace {

using namespace fuzzygait;

// Four walks of the default set on flat ground (bodies 1.55 .. 1.85 m, their own tempos), so that the
// characters' steps drift out of phase as a crowd's would; every fifth starts from a random pose.
gait::Crowd make_crowd(std::size_t count, double frame_time_s, bool poses = true,
                       double time_step_s = 1.0 / 480.0, bool body3d = false) {
  const auto& walk = bench::BenchWalk::get();
  gait::CrowdDescription d;
  for (int k = 0; k < 4; ++k) {
    gait::WalkSettings settings;
    settings.body = body::from_height(1.55 + 0.1 * k);
    settings.tempo_steps_per_min = 100.0 + 8.0 * k;
    settings.time_step_s = time_step_s;
    d.gaits.push_back(*gait::Gait::build(settings, *walk.terrain, *walk.set));
  }
  for (std::size_t i = 0; i < count; ++i)
    d.members.push_back({static_cast<std::uint32_t>(i % 4), {i % 5 == 4, i}});
  d.frame_time_s = frame_time_s;
  d.poses = poses;
  d.body3d = body3d;
  auto crowd = gait::Crowd::build(std::move(d));
  if (!crowd) std::abort();
  return std::move(crowd).value();
}

void report(benchmark::State& state, std::size_t characters) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(characters));
  state.counters["ns_per_character"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(characters),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["state_bytes_per_character"] = static_cast<double>(gait::Crowd::kStateBytes);
  state.counters["pose_bytes_per_character"] = static_cast<double>(gait::Crowd::kPoseBytes);
}

void report_3d(benchmark::State& state, std::size_t characters) {
  report(state, characters);
  state.counters["state_bytes_per_character"] = static_cast<double>(gait::Crowd::kStateBytes + gait::Crowd::kState3dBytes);
  state.counters["pose_bytes_per_character"] = static_cast<double>(gait::Crowd::kPoseBytes + gait::Crowd::kPose3dBytes);
}

void run_frames(benchmark::State& state, gait::Crowd& crowd) {
  for (int k = 0; k < 30; ++k) crowd.step_frame();  // half a second: the first allocation, steps under way
  for (auto _ : state) {
    crowd.step_frame();
    benchmark::ClobberMemory();
  }
  report(state, crowd.size());
}

void crowd_step(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0);
  run_frames(state, crowd);
}
BENCHMARK(crowd_step)->Arg(10000)->Unit(benchmark::kMillisecond);

void crowd_step_states_only(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0, false);
  run_frames(state, crowd);
}
BENCHMARK(crowd_step_states_only)->Arg(10000)->Unit(benchmark::kMillisecond);

void crowd_step_dt60(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0, true, 1.0 / 60.0);
  run_frames(state, crowd);
}
BENCHMARK(crowd_step_dt60)->Arg(10000)->Unit(benchmark::kMillisecond);

void crowd_step_dt60_3d(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0, true, 1.0 / 60.0, true);
  for (int k = 0; k < 30; ++k) crowd.step_frame();
  for (auto _ : state) {
    crowd.step_frame();
    benchmark::ClobberMemory();
  }
  report_3d(state, crowd.size());
}
BENCHMARK(crowd_step_dt60_3d)->Arg(10000)->Unit(benchmark::kMillisecond);

void run_frames_threaded(benchmark::State& state, gait::Crowd& crowd) {
  gait::CrowdThreads threads(0);
  for (int k = 0; k < 30; ++k) crowd.step_frame(threads);
  for (auto _ : state) {
    crowd.step_frame(threads);
    benchmark::ClobberMemory();
  }
  report(state, crowd.size());
  state.counters["threads"] = threads.workers();
}

void crowd_step_threads(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0);
  run_frames_threaded(state, crowd);
}
BENCHMARK(crowd_step_threads)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void crowd_step_threads_dt60(benchmark::State& state) {
  auto crowd = make_crowd(static_cast<std::size_t>(state.range(0)), 1.0 / 60.0, true, 1.0 / 60.0);
  run_frames_threaded(state, crowd);
}
BENCHMARK(crowd_step_threads_dt60)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

void crowd_internal_step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const double dt = bench::BenchWalk::get().gait->time_step_s();
  auto crowd = make_crowd(n, dt);
  for (int k = 0; k < 240; ++k) crowd.step_frame();
  for (auto _ : state) {
    crowd.step_frame();
    benchmark::ClobberMemory();
  }
  report(state, n);
}
BENCHMARK(crowd_internal_step)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
