// The speed-source seam of ControllerSet::Workspace (bench_gait's fuzzylite peer steps the same gait
// through it): it replaces every controller evaluation, gets the clamped metric, and is off by default.
#include <gtest/gtest.h>

#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {
namespace {

struct Recorder {
  const ControllerSet* set = nullptr;
  ControllerSet::Workspace inner;  // the compiled controllers, asked on the source's behalf
  std::vector<double> metrics;
  std::size_t calls = 0;
  static double speed(void* context, ControllerId id, double metric) {
    auto& r = *static_cast<Recorder*>(context);
    ++r.calls;
    if (r.metrics.size() < 64) r.metrics.push_back(metric);
    return r.set->speed(id, metric, r.inner);
  }
  static double constant(void*, ControllerId, double) { return 0.75; }
};

TEST(SpeedSource, ReplacesTheControllersWithTheMetricClamped) {
  auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  auto ws = set->make_workspace();
  const double compiled = set->speed(ControllerId::kKneeLift, 0.3, ws);
  EXPECT_NE(compiled, 0.75);
  ws.set_speed_source(&Recorder::constant, nullptr);
  EXPECT_EQ(set->speed(ControllerId::kKneeLift, 0.3, ws), 0.75);
  Recorder r{&set.value(), set->make_workspace(), {}, 0};
  ws.set_speed_source(&Recorder::speed, &r);
  EXPECT_EQ(set->speed(ControllerId::kHipSwing, -7.0, ws),
            set->speed(ControllerId::kHipSwing, -1.0, r.inner));
  ASSERT_EQ(r.metrics.size(), 1u);
  EXPECT_EQ(r.metrics[0], -1.0);  // hip_swing's delta lives in [-1, 1]
  ws.set_speed_source(nullptr, nullptr);
  EXPECT_EQ(set->speed(ControllerId::kKneeLift, 0.3, ws), compiled);
}

TEST(SpeedSource, AWalkThroughASourceThatAsksTheSameControllersIsTheSameWalk) {
  auto set = ControllerSet::load_builtin("default");
  ASSERT_TRUE(set.ok());
  const world::Terrain terrain;
  WalkSettings settings;
  settings.body = body::from_height(1.75);
  auto gait = Gait::build(settings, terrain, *set);
  ASSERT_TRUE(gait.ok());
  auto plain_ws = set->make_workspace();
  auto seam_ws = set->make_workspace();
  Recorder r{&set.value(), set->make_workspace(), {}, 0};
  seam_ws.set_speed_source(&Recorder::speed, &r);
  auto plain = gait->start({});
  auto seam = gait->start({});
  for (int k = 0; k < 1500; ++k) {
    gait->step(plain, plain_ws);
    gait->step(seam, seam_ws);
  }
  EXPECT_GT(r.calls, 1500u);  // every step asks several controllers
  EXPECT_GE(plain.steps, 4u);
  const auto a = gait->frame(plain), b = gait->frame(seam);
  EXPECT_EQ(a.root.x, b.root.x);
  EXPECT_EQ(a.legs[0].knee_deg, b.legs[0].knee_deg);
  EXPECT_EQ(a.legs[1].toe.y, b.legs[1].toe.y);
}

}  // namespace
}  // namespace fuzzygait::gait
