// One hour of simulated walking through the gait API: nothing non-finite ever
// reaches a frame, the segments stay rigid, the contacts stay exact (no sinking, no sliding, no floating
// support) and the pelvis stays at a walking height above the ground the whole time.
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/physical_checks.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "fuzzygait/world/terrain_spec.hpp"

namespace fuzzygait::testing {
namespace {

// "Exact" contacts and rigid segments: a micrometre, far above rounding at kilometres from the origin
// (an ulp of 5,000 m is 1e-12 m) and far below anything visible.
constexpr double kExactM = 1e-6;

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool finite(const motion::Frame& f) {
  if (!std::isfinite(f.time_s) || !finite(f.root) || !std::isfinite(f.trunk_pitch_deg)) return false;
  for (const auto& leg : f.legs) {
    for (double angle : {leg.hip_deg, leg.knee_deg, leg.ankle_deg, leg.ball_deg})
      if (!std::isfinite(angle)) return false;
    for (Vec2 p : {leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe})
      if (!finite(p)) return false;
  }
  return true;
}

struct LongWalk {
  gait::WalkResult walk;
  world::Terrain terrain;
  body::SegmentLengths body;
};

LongWalk walk_for(const char* terrain_spec, double seconds, double fps) {
  auto scene = world::parse_terrain_spec(terrain_spec);
  EXPECT_TRUE(scene.ok());
  auto terrain = world::Terrain::build(scene.value());
  EXPECT_TRUE(terrain.ok());
  LongWalk result{{}, terrain.value(), {}};
  auto controllers = gait::ControllerSet::load_builtin("default");
  EXPECT_TRUE(controllers.ok()) << to_string(controllers.errors());
  gait::WalkSettings settings;
  settings.body = body::build_segments_from_height(1.75).value();
  auto built = gait::Gait::build(settings, result.terrain, controllers.value());
  EXPECT_TRUE(built.ok()) << to_string(built.errors());
  result.body = built->body();
  // The first steps start from standing, and stairs are climbed more slowly than the period: a fifth more
  // steps than the period says.
  const int steps = static_cast<int>(std::ceil(1.2 * seconds / built->step_period_s())) + 2;
  result.walk = gait::simulate_walk(built.value(), gait::WalkRun{steps, fps, {}});
  EXPECT_EQ(result.walk.steps_taken, steps);
  return result;
}

void expect_sound(const LongWalk& long_walk, double seconds) {
  const auto& clip = long_walk.walk.clip;
  ASSERT_FALSE(clip.frames.empty());
  EXPECT_GE(clip.frames.back().time_s, seconds);
  EXPECT_FALSE(long_walk.walk.stalled) << "a swing foot never found the ground";
  const double leg = long_walk.body.leg_length_m();
  int non_finite = 0;
  double lowest = 1e9, highest = -1e9;
  for (const auto& frame : clip.frames) {
    if (!finite(frame)) {
      ++non_finite;
      continue;
    }
    const double height = frame.root.y - long_walk.terrain.height_at(frame.root.x);
    lowest = std::min(lowest, height);
    highest = std::max(highest, height);
  }
  EXPECT_EQ(non_finite, 0) << "frames with NaN or infinity";
  // Walking, the hip rises above a straight leg only by the heel's lift in terminal stance, and never
  // sinks to a deep knee bend.
  EXPECT_LE(highest, leg + long_walk.body.foot_length_m()) << "pelvis above a straight leg on tiptoe";
  EXPECT_GE(lowest, 0.75 * leg) << "pelvis sank toward the ground";

  const motion::TerrainPolyline profile(long_walk.terrain.vertices_between(long_walk.walk.min_x - 1.0,
                                                                           long_walk.walk.max_x + 1.0));
  // Grounded means on the surface to the micrometre: a point only near it is not bearing weight.
  motion::PhysicalCheckSettings exact;
  exact.grounded_tolerance_m = kExactM;
  const auto checks = motion::check_physics(clip, profile, exact);
  EXPECT_LT(checks.max_segment_deviation_m, kExactM) << "segments stretched";
  EXPECT_LT(checks.max_penetration_m, kExactM) << "a foot point went into the ground";
  EXPECT_LT(checks.max_support_float_m, kExactM) << "a supporting foot floated";
  EXPECT_LT(checks.max_contact_slide_m, kExactM) << "a supporting foot slid";
  EXPECT_GT(checks.swings_judged, 0);
}

TEST(LongWalk, OneHourOnFlatGround) {
  const double hour_s = 3600.0;
  const auto long_walk = walk_for("flat", hour_s, 30.0);
  expect_sound(long_walk, hour_s);
  // About 1.2 m/s for an hour: several kilometres, far from the origin where rounding grows.
  EXPECT_GT(long_walk.walk.max_x, 3000.0);
}

TEST(LongWalk, TenMinutesUpAndBeyondAStairway) {
  const double seconds = 600.0;
  const auto long_walk = walk_for("stairs:0.15:0.30:200", seconds, 30.0);
  expect_sound(long_walk, seconds);
}

}  // namespace
}  // namespace fuzzygait::testing
