// fg_walk_settings.start_x_m through the C API: where along the terrain a character or crowd member
// starts, checked against the terrain, and the crowd still moving each member as alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzygait/fuzzygait.h"

namespace {

struct Terrains {
  fg_controller_set* set = nullptr;
  fg_terrain* flat = nullptr;
  fg_terrain* slope = nullptr;
  fg_terrain* stairs = nullptr;  // 2 m approach, 5 treads of 0.29 m: ends at 3.45 m
  Terrains() {
    fg_error e;
    set = fg_controller_set_builtin("default", &e);
    flat = fg_terrain_from_spec("flat", &e);
    slope = fg_terrain_from_spec("slope:7", &e);
    stairs = fg_terrain_from_spec("stairs:0.16:0.29:5", &e);
  }
  ~Terrains() {
    fg_controller_set_destroy(set);
    fg_terrain_destroy(flat);
    fg_terrain_destroy(slope);
    fg_terrain_destroy(stairs);
  }
};

double lowest_above(const fg_leg_pose& leg, const fg_terrain* terrain) {
  return std::min({leg.heel.y_m - fg_terrain_height_at(terrain, leg.heel.x_m),
                   leg.ball.y_m - fg_terrain_height_at(terrain, leg.ball.x_m),
                   leg.toe.y_m - fg_terrain_height_at(terrain, leg.toe.x_m)});
}

TEST(CApiStartX, DefaultsToTheTerrainsStart) {
  EXPECT_EQ(fg_default_walk_settings().start_x_m, 0.0);
  EXPECT_EQ(fg_default_crowd_member().walk.start_x_m, 0.0);
}

TEST(CApiStartX, ACharacterStandsOnTheGroundThereAndWalks) {
  Terrains t;
  for (const fg_terrain* terrain : {t.flat, t.slope, t.stairs}) {
    fg_walk_settings w = fg_default_walk_settings();
    w.start_x_m = 2.9;
    fg_error e;
    fg_character* c = fg_character_create(t.set, terrain, &w, &e);
    ASSERT_NE(c, nullptr) << e.message;
    fg_pose start;
    ASSERT_EQ(fg_character_pose(c, &start), FG_OK);
    for (const fg_leg_pose* leg : {&start.left, &start.right}) {
      EXPECT_EQ(leg->contact, 1);
      EXPECT_NEAR(lowest_above(*leg, terrain), 0.0, 0.005);
      EXPECT_LT(leg->toe.x_m, 2.9);
      EXPECT_GT(leg->heel.x_m, 2.2);
    }
    ASSERT_EQ(fg_character_advance(c, 2.0), FG_OK);
    fg_pose later;
    ASSERT_EQ(fg_character_pose(c, &later), FG_OK);
    EXPECT_GE(later.heel_strikes, 2u);
    EXPECT_GT(later.root.x_m, start.root.x_m + 0.8);
    fg_character_destroy(c);
  }
}

TEST(CApiStartX, AStartOffTheTerrainIsAnInvalidArgument) {
  Terrains t;
  const struct {
    const fg_terrain* terrain;
    double x;
  } bad[] = {{t.stairs, -0.01}, {t.stairs, 3.46}, {t.stairs, NAN}, {t.flat, INFINITY}, {t.flat, 20000.0}};
  for (const auto& b : bad) {
    fg_walk_settings w = fg_default_walk_settings();
    w.start_x_m = b.x;
    fg_error e;
    EXPECT_EQ(fg_character_create(t.set, b.terrain, &w, &e), nullptr) << b.x;
    EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
    EXPECT_EQ(std::string(e.message).rfind("start_x_m: expected metres along the terrain from 0 to ", 0), 0u)
        << e.message;
  }
  fg_walk_settings w = fg_default_walk_settings();
  w.start_x_m = -1.0;
  w.tempo_steps_per_min = -5.0;
  fg_error e;
  EXPECT_EQ(fg_character_create(t.set, t.stairs, &w, &e), nullptr);
  EXPECT_EQ(std::string(e.message),
            "tempo_steps_per_min: expected 0 (the style's) or a positive number, got -5.000000\n"
            "start_x_m: expected metres along the terrain from 0 to 3.450000, got -1.000000");
  w = fg_default_walk_settings();
  w.start_x_m = 3.45;  // the end of the last tread: allowed
  fg_character* c = fg_character_create(t.set, t.stairs, &w, &e);
  EXPECT_NE(c, nullptr) << e.message;
  fg_character_destroy(c);
}

TEST(CApiStartX, ACrowdNamesTheMemberWithABadStart) {
  Terrains t;
  std::vector<fg_crowd_member> members(3, fg_default_crowd_member());
  for (auto& m : members) {
    m.set = t.set;
    m.terrain = t.stairs;
  }
  members[1].walk.start_x_m = 9.0;
  const fg_crowd_settings settings = fg_default_crowd_settings();
  fg_error e;
  EXPECT_EQ(fg_crowd_create(&settings, members.data(), members.size(), &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  EXPECT_EQ(std::string(e.message), "members[1]: start_x_m: expected metres along the terrain from 0 to 3.450000, got 9.000000");
}

TEST(CApiStartX, ACrowdOfMixedStartsMovesAsEachAlone) {
  Terrains t;
  std::vector<fg_crowd_member> members;
  const fg_terrain* terrains[] = {t.flat, t.slope, t.stairs};
  for (std::size_t i = 0; i < 9; ++i) {
    fg_crowd_member m = fg_default_crowd_member();
    m.set = t.set;
    m.terrain = terrains[i % 3];
    m.walk.start_x_m = 0.4 * static_cast<double>(i);  // up to 3.2 m: on the stairs, short of their end
    m.walk.random_start = i % 4 == 2;
    m.walk.random_seed = i;
    members.push_back(m);
  }
  std::vector<fg_character*> alone;
  fg_error e;
  for (const auto& m : members) {
    alone.push_back(fg_character_create(m.set, m.terrain, &m.walk, &e));
    ASSERT_NE(alone.back(), nullptr) << e.message;
  }
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.threads = 3;
  fg_crowd* crowd = fg_crowd_create(&settings, members.data(), members.size(), &e);
  ASSERT_NE(crowd, nullptr) << e.message;
  auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  for (int frame = 0; frame < 90; ++frame) {
    ASSERT_EQ(fg_crowd_step(crowd), FG_OK);
    for (std::size_t i = 0; i < members.size(); ++i) {
      ASSERT_EQ(fg_character_advance(alone[i], settings.frame_time_s), FG_OK);
      fg_pose a, b;
      ASSERT_EQ(fg_crowd_pose(crowd, i, &a), FG_OK);
      ASSERT_EQ(fg_character_pose(alone[i], &b), FG_OK);
      ASSERT_TRUE(same(a.root.x_m, b.root.x_m) && same(a.root.y_m, b.root.y_m) &&
                  same(a.left.toe.y_m, b.left.toe.y_m) && same(a.right.knee_deg, b.right.knee_deg))
          << "member " << i << " frame " << frame;
    }
  }
  fg_pose first, last;
  fg_crowd_pose(crowd, 0, &first);
  fg_crowd_pose(crowd, 8, &last);
  EXPECT_GT(last.root.x_m, first.root.x_m + 2.0);  // spread along the terrain
  for (auto* c : alone) fg_character_destroy(c);
  fg_crowd_destroy(crowd);
}

}  // namespace
