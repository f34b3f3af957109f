// fg_walk_settings.speed_m_per_s through the C API: a character asked for a speed walks at it with the
// set's step for it; a nonsense speed, or a speed with both a step and a tempo, is refused with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fuzzygait/fuzzygait.h"

namespace {

TEST(CapiSpeed, ACharacterAskedForASpeedWalksAtIt) {
  fg_error e;
  fg_controller_set* set = fg_controller_set_builtin("default", &e);
  fg_terrain* flat = fg_terrain_from_spec("flat", &e);
  fg_walk_settings w = fg_default_walk_settings();
  EXPECT_EQ(w.speed_m_per_s, 0.0);
  w.speed_m_per_s = 1.1;
  fg_character* c = fg_character_create(set, flat, &w, &e);
  ASSERT_NE(c, nullptr) << e.message;
  fg_pose start{}, later{};
  ASSERT_EQ(fg_character_advance(c, 3.0), FG_OK);
  ASSERT_EQ(fg_character_pose(c, &start), FG_OK);
  ASSERT_EQ(fg_character_advance(c, 4.0), FG_OK);
  ASSERT_EQ(fg_character_pose(c, &later), FG_OK);
  // Past the start from standing, over whole steps or not: within 3 % of the speed asked for.
  const double speed = (later.root.x_m - start.root.x_m) / (later.time_s - start.time_s);
  EXPECT_NEAR(speed, 1.1, 0.033);
  fg_character_destroy(c);
  fg_terrain_destroy(flat);
  fg_controller_set_destroy(set);
}

TEST(CapiSpeed, ANonsenseSpeedIsRefused) {
  fg_error e;
  fg_controller_set* set = fg_controller_set_builtin("default", &e);
  fg_terrain* flat = fg_terrain_from_spec("flat", &e);
  for (double speed : {-1.0, 0.05, 4.0, std::nan("")}) {
    fg_walk_settings w = fg_default_walk_settings();
    w.speed_m_per_s = speed;
    EXPECT_EQ(fg_character_create(set, flat, &w, &e), nullptr) << speed;
    EXPECT_NE(std::string(e.message).find("speed_m_per_s"), std::string::npos) << e.message;
  }
  fg_walk_settings w = fg_default_walk_settings();
  w.speed_m_per_s = 1.2;
  w.step_length_m = 0.6;
  w.tempo_steps_per_min = 110.0;
  EXPECT_EQ(fg_character_create(set, flat, &w, &e), nullptr);
  EXPECT_NE(std::string(e.message).find("give at most two"), std::string::npos) << e.message;
  fg_terrain_destroy(flat);
  fg_controller_set_destroy(set);
}

}  // namespace
