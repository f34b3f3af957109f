#include "fuzzygait/motion/metrics_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

TEST(MetricsJson, HoldsEveryFigureWithUnitsAndNullForMissingOnes) {
  const Clip clip = testing::make_synthetic_walk({});
  const TerrainPolyline flat = TerrainPolyline::flat();
  const WalkReport report = make_walk_report(clip, &flat);
  const auto json = nlohmann::json::parse(format_metrics_json(report));
  EXPECT_NEAR(json["median_step_m"].get<double>(), 0.6, 1e-9);
  EXPECT_NEAR(json["cadence_steps_per_min"].get<double>(), 120.0, 1e-9);
  EXPECT_NEAR(json["stance_fraction_left"].get<double>(), 0.6, 0.011);
  EXPECT_TRUE(json["stance_fraction_right"].is_number());
  EXPECT_TRUE(json["swing_knee_peak_deg_left"].is_number());
  EXPECT_TRUE(json["winter"]["knee"]["rmse_deg"].is_number());
  EXPECT_TRUE(json["winter"]["hip"]["r"].is_number());
  EXPECT_TRUE(json["winter"]["gait_profile_score_deg"].is_number());
  EXPECT_NEAR(json["checks"]["max_contact_slide_m"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(json["checks"]["min_swing_toe_clearance_m"].is_number());

  const WalkReport no_terrain = make_walk_report(clip, nullptr);
  const auto json2 = nlohmann::json::parse(format_metrics_json(no_terrain));
  EXPECT_TRUE(json2["checks"].is_null());
  Clip still = clip;
  for (Frame& f : still.frames) f.legs[kLeft].contact = f.legs[kRight].contact = true;
  const auto json3 = nlohmann::json::parse(format_metrics_json(make_walk_report(still, nullptr)));
  EXPECT_TRUE(json3["median_step_m"].is_null());
}

}  // namespace
}  // namespace fuzzygait::motion
