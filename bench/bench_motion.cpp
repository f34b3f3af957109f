// The motion layer's costs on a real capture (SNU normal walk, 1407 frames, 20 joints) and on a
// synthesized clip: per file, not per frame, since these run once per walk or per analysis.
#include <benchmark/benchmark.h>

#include <string>

#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/motion/metrics_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/text_file.hpp"

namespace {

using namespace fuzzygait::motion;

const std::string& capture_text() {
  static const std::string text = [] {
    auto read = read_text_file(std::string(FUZZYGAIT_SHARED_DIR) + "/mocap/snu_walk_normal.bvh");
    return read.ok() ? read.value() : std::string();
  }();
  return text;
}

const BvhClip& capture() {
  static const BvhClip clip = [] {
    auto parsed = parse_bvh(capture_text(), "snu_walk_normal.bvh");
    return parsed.ok() ? parsed.value() : BvhClip{};
  }();
  return clip;
}

void BM_ParseBvh(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(parse_bvh(capture_text(), "snu_walk_normal.bvh"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * capture_text().size()));
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

void BM_ForwardKinematicsPerFrame(benchmark::State& state) {
  BvhPose pose;
  std::size_t frame = 0;
  for (auto _ : state) {
    bvh_pose(capture(), frame, pose);
    benchmark::DoNotOptimize(pose.joint.data());
    frame = (frame + 1) % capture().frame_count;
  }
}
BENCHMARK(BM_ForwardKinematicsPerFrame);

void BM_ExtractSagittal(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(extract_sagittal(capture()));
}
BENCHMARK(BM_ExtractSagittal)->Unit(benchmark::kMillisecond);

void BM_WalkReport(benchmark::State& state) {
  const Clip clip = extract_sagittal(capture()).value().clip;
  const TerrainPolyline flat = TerrainPolyline::flat();
  for (auto _ : state) benchmark::DoNotOptimize(make_walk_report(clip, &flat));
}
BENCHMARK(BM_WalkReport)->Unit(benchmark::kMillisecond);

void BM_FormatMotionCsvAndBvh(benchmark::State& state) {
  const Clip clip = extract_sagittal(capture()).value().clip;
  for (auto _ : state) {
    benchmark::DoNotOptimize(format_motion_csv(clip));
    benchmark::DoNotOptimize(format_bvh(clip));
  }
}
BENCHMARK(BM_FormatMotionCsvAndBvh)->Unit(benchmark::kMillisecond);

}  // namespace
