// The C API: handles, defaults, every error a plugin can meet, and the same motion as the C++ library.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/fuzzygait.h"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/allocation_counter.hpp"
#include "support/paths.hpp"

namespace {

std::string message(const fg_error& e) {
  return e.message;
}

void expect_same_bits(const fg_pose& a, const fg_pose& b) {
  // fg_pose has no padding between doubles; compare the fields that can differ, as bits.
  auto same = [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  };
  EXPECT_TRUE(same(a.root.x_m, b.root.x_m) && same(a.root.y_m, b.root.y_m));
  EXPECT_TRUE(same(a.trunk_pitch_deg, b.trunk_pitch_deg));
  for (auto [p, q] : {std::pair{&a.left, &b.left}, {&a.right, &b.right}}) {
    EXPECT_TRUE(same(p->hip_deg, q->hip_deg) && same(p->knee_deg, q->knee_deg) &&
                same(p->ankle_deg, q->ankle_deg) && same(p->ball_deg, q->ball_deg));
    EXPECT_TRUE(same(p->toe.x_m, q->toe.x_m) && same(p->toe.y_m, q->toe.y_m) &&
                same(p->heel.x_m, q->heel.x_m));
    EXPECT_EQ(p->contact, q->contact);
  }
  EXPECT_EQ(a.heel_strikes, b.heel_strikes);
}

struct Assets {
  fg_controller_set* set = nullptr;
  fg_controller_set* light = nullptr;
  fg_terrain* flat = nullptr;
  fg_terrain* stairs = nullptr;
  Assets() {
    fg_error e;
    set = fg_controller_set_builtin("default", &e);
    light = fg_controller_set_builtin("light", &e);
    flat = fg_terrain_from_spec("flat", &e);
    stairs = fg_terrain_from_spec("stairs:0.16:0.29:5", &e);
  }
  ~Assets() {
    fg_controller_set_destroy(set);
    fg_controller_set_destroy(light);
    fg_terrain_destroy(flat);
    fg_terrain_destroy(stairs);
  }
};

TEST(CApi, DefaultsAreTheLibrarysDefaults) {
  const fg_walk_settings w = fg_default_walk_settings();
  EXPECT_EQ(w.body_height_m, 1.75);
  EXPECT_EQ(w.time_step_s, fuzzygait::gait::WalkSettings{}.time_step_s);
  EXPECT_EQ(w.step_length_m, 0.0);
  EXPECT_EQ(w.random_start, 0);
  const fg_crowd_settings c = fg_default_crowd_settings();
  EXPECT_EQ(c.frame_time_s, 1.0 / 60.0);
  EXPECT_EQ(c.threads, 1u);
  EXPECT_EQ(c.write_poses, 1);
  const fg_crowd_member m = fg_default_crowd_member();
  EXPECT_EQ(m.set, nullptr);
  EXPECT_EQ(m.walk.body_height_m, 1.75);
  EXPECT_STREQ(fg_version(), "0.1.0");
  EXPECT_STREQ(fg_status_name(FG_MALFORMED_INPUT), "FG_MALFORMED_INPUT");
}

TEST(CApi, LoadErrorsSayWhatAndWhere) {
  fg_error e;
  EXPECT_EQ(fg_controller_set_builtin("grumpy", &e), nullptr);
  EXPECT_EQ(e.status, FG_NOT_FOUND);
  EXPECT_EQ(message(e), "grumpy: no such built-in controller set (default, light, heavy)");
  EXPECT_EQ(fg_controller_set_builtin(nullptr, &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_controller_set_load("/no/such/folder", &e), nullptr);
  EXPECT_EQ(e.status, FG_NOT_FOUND);
  EXPECT_NE(message(e).find("/no/such/folder: no such folder"), std::string::npos);
  EXPECT_EQ(fg_controller_set_builtin("grumpy", nullptr), nullptr);  // no error struct: still no crash

  EXPECT_EQ(fg_terrain_from_spec("slope:99", &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  EXPECT_NE(message(e).find("slope:99"), std::string::npos) << message(e);
  EXPECT_EQ(fg_terrain_load_scene("/no/such/scene.json", &e), nullptr);
  EXPECT_EQ(e.status, FG_NOT_FOUND);

  const auto bad = std::filesystem::temp_directory_path() / "fuzzygait_capi_bad_scene.json";
  std::ofstream(bad) << "{\"segments\": [\n  {\"type\": \"stairs\", \"rise\": 0.17}\n]}\n";
  EXPECT_EQ(fg_terrain_load_scene(bad.c_str(), &e), nullptr);
  EXPECT_EQ(e.status, FG_MALFORMED_INPUT);
  EXPECT_NE(message(e).find(bad.string() + ":2:"), std::string::npos) << message(e);
  std::filesystem::remove(bad);
}

TEST(CApi, AControllerFolderWithAMalformedFileIsMalformedInput) {
  const auto dir = std::filesystem::temp_directory_path() / "fuzzygait_capi_bad_set";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto builtin = fuzzygait::testing::source_dir() / "data/controllers/default";
  for (const auto& f : std::filesystem::directory_iterator(builtin))
    std::filesystem::copy(f.path(), dir / f.path().filename());
  fg_error e;
  fg_controller_set* good = fg_controller_set_load(dir.c_str(), &e);
  ASSERT_NE(good, nullptr) << message(e);
  EXPECT_EQ(e.status, FG_OK);
  fg_controller_set_destroy(good);
  std::ofstream(dir / "knee_lift.fll") << "Engine: broken\nInputVariable: alpha\n  range: 1 0 x\n";
  EXPECT_EQ(fg_controller_set_load(dir.c_str(), &e), nullptr);
  EXPECT_EQ(e.status, FG_MALFORMED_INPUT);
  EXPECT_NE(message(e).find("knee_lift.fll:3"), std::string::npos) << message(e);
  std::filesystem::remove_all(dir);
}

TEST(CApi, BadWalkSettingsListEveryProblem) {
  Assets a;
  fg_walk_settings w = fg_default_walk_settings();
  w.body_height_m = 7.0;
  w.step_length_m = -1.0;
  w.time_step_s = 0.0;
  fg_error e;
  EXPECT_EQ(fg_character_create(a.set, a.flat, &w, &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  const std::string text = message(e);
  EXPECT_NE(text.find("body height"), std::string::npos) << text;
  EXPECT_NE(text.find("step_length_m: expected 0 (the style's) or a positive number"), std::string::npos)
      << text;
  EXPECT_NE(text.find("time_step_s: expected 1/10000 to 1/30 s"), std::string::npos) << text;
  w = fg_default_walk_settings();
  w.thigh_m = 0.4;  // one length without the others
  EXPECT_EQ(fg_character_create(a.set, a.flat, &w, &e), nullptr);
  EXPECT_NE(message(e).find("shank_m"), std::string::npos) << message(e);
  EXPECT_EQ(fg_character_create(nullptr, a.flat, &w, &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
}

TEST(CApi, ACharacterWalksAsTheLibrarysGait) {
  Assets a;
  fg_walk_settings w = fg_default_walk_settings();
  w.body_height_m = 1.6;
  w.tempo_steps_per_min = 115.0;
  fg_error e;
  fg_character* c = fg_character_create(a.set, a.stairs, &w, &e);
  ASSERT_NE(c, nullptr) << message(e);

  // The same walk in C++.
  using namespace fuzzygait;
  auto set = gait::ControllerSet::load_builtin("default");
  auto scene = world::parse_terrain_spec("stairs:0.16:0.29:5");
  auto terrain = world::Terrain::build(*scene);
  gait::WalkSettings settings;
  settings.body = body::from_height(1.6);
  settings.tempo_steps_per_min = 115.0;
  auto g = gait::Gait::build(settings, *terrain, *set);
  auto ws = set->make_workspace();
  auto s = g->start({});
  double until = 0.0;
  for (int frame = 0; frame < 180; ++frame) {
    ASSERT_EQ(fg_character_advance(c, 1.0 / 60.0), FG_OK);
    until += 1.0 / 60.0;
    while (s.time_s < until - gait::kFrameTimeToleranceS) g->step(s, ws);  // as fg_character_advance, Crowd, simulate_walk
  }
  fg_pose pose;
  ASSERT_EQ(fg_character_pose(c, &pose), FG_OK);
  const auto f = g->frame(s);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(pose.root.x_m), std::bit_cast<std::uint64_t>(f.root.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(pose.right.knee_deg),
            std::bit_cast<std::uint64_t>(f.legs[1].knee_deg));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(pose.left.toe.y_m), std::bit_cast<std::uint64_t>(f.legs[0].toe.y));
  EXPECT_EQ(pose.heel_strikes, s.steps);
  EXPECT_GE(pose.heel_strikes, 4u);
  EXPECT_GT(pose.root.y_m, f.root.y - 1e-12);
  EXPECT_EQ(pose.time_s, s.time_s);

  EXPECT_EQ(fg_character_advance(c, 0.0), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_advance(c, NAN), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_advance(nullptr, 0.1), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_pose(c, nullptr), FG_INVALID_ARGUMENT);
  fg_character_destroy(c);
}

// Members of a crowd made through the C API move as characters made through it one by one.
std::vector<fg_crowd_member> mixed_members(const Assets& a, std::size_t count) {
  std::vector<fg_crowd_member> members;
  for (std::size_t i = 0; i < count; ++i) {
    fg_crowd_member m = fg_default_crowd_member();
    m.set = i % 2 ? a.light : a.set;
    m.terrain = i % 3 ? a.flat : a.stairs;
    m.walk.body_height_m = 1.3 + 0.1 * static_cast<double>(i % 6);
    m.walk.random_start = i % 4 == 1;
    m.walk.random_seed = i;
    members.push_back(m);
  }
  return members;
}

TEST(CApi, ACrowdMovesAsItsCharactersAloneWithAnyThreads) {
  Assets a;
  const auto members = mixed_members(a, 13);
  std::vector<fg_character*> alone;
  fg_error e;
  for (const auto& m : members) alone.push_back(fg_character_create(m.set, m.terrain, &m.walk, &e));
  for (unsigned threads : {1u, 4u}) {
    fg_crowd_settings settings = fg_default_crowd_settings();
    settings.threads = threads;
    fg_crowd* crowd = fg_crowd_create(&settings, members.data(), members.size(), &e);
    ASSERT_NE(crowd, nullptr) << message(e);
    ASSERT_EQ(fg_crowd_size(crowd), members.size());
    for (int frame = 0; frame < 100; ++frame) ASSERT_EQ(fg_crowd_step(crowd), FG_OK);
    EXPECT_NEAR(fg_crowd_time_s(crowd), 100.0 / 60.0, 1e-12);
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (threads == 1) {
        for (int frame = 0; frame < 100; ++frame) fg_character_advance(alone[i], 1.0 / 60.0);
      }
      fg_pose p, q;
      ASSERT_EQ(fg_crowd_pose(crowd, i, &p), FG_OK);
      ASSERT_EQ(fg_character_pose(alone[i], &q), FG_OK);
      expect_same_bits(p, q);
      // The arrays hold the same pose.
      EXPECT_EQ(fg_crowd_positions_m(crowd)[i * FG_POSE_POINTS * 2 + 2 * (1 + 6 + 5)], p.right.toe.x_m);
      EXPECT_EQ(fg_crowd_joint_angles_deg(crowd)[i * FG_POSE_ANGLES + 2], p.left.knee_deg);
      EXPECT_EQ(fg_crowd_contacts(crowd)[i], (p.left.contact ? 1 : 0) | (p.right.contact ? 2 : 0));
    }
    EXPECT_EQ(fg_crowd_pose(crowd, members.size(), nullptr), FG_INVALID_ARGUMENT);
    fg_crowd_destroy(crowd);
  }
  for (auto* c : alone) fg_character_destroy(c);
}

TEST(CApi, CrowdStepsDoNotAllocateAfterTheFirst) {
  Assets a;
  const auto members = mixed_members(a, 9);
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.threads = 3;
  fg_error e;
  fg_crowd* crowd = fg_crowd_create(&settings, members.data(), members.size(), &e);
  ASSERT_NE(crowd, nullptr);
  fg_crowd_step(crowd);
  const long before = fuzzygait::testing::allocation_count();
  for (int frame = 0; frame < 30; ++frame) fg_crowd_step(crowd);
  EXPECT_EQ(fuzzygait::testing::allocation_count() - before, 0);
  fg_crowd_destroy(crowd);
}

TEST(CApi, HandlesMayBeDestroyedInAnyOrder) {
  fg_error e;
  fg_controller_set* set = fg_controller_set_builtin("heavy", &e);
  fg_terrain* terrain = fg_terrain_from_spec("slope:5", &e);
  fg_crowd_member m = fg_default_crowd_member();
  m.set = set;
  m.terrain = terrain;
  const fg_crowd_settings settings = fg_default_crowd_settings();
  fg_crowd* crowd = fg_crowd_create(&settings, &m, 1, &e);
  fg_walk_settings w = fg_default_walk_settings();
  fg_character* c = fg_character_create(set, terrain, &w, &e);
  ASSERT_NE(crowd, nullptr);
  ASSERT_NE(c, nullptr);
  fg_controller_set_destroy(set);
  fg_terrain_destroy(terrain);
  for (int frame = 0; frame < 60; ++frame) fg_crowd_step(crowd);
  EXPECT_EQ(fg_character_advance(c, 1.0), FG_OK);
  fg_pose p, q;
  fg_crowd_pose(crowd, 0, &p);
  fg_character_pose(c, &q);
  expect_same_bits(p, q);
  fg_crowd_destroy(crowd);
  fg_character_destroy(c);
}

TEST(CApi, BadCrowdsListEveryBadMember) {
  Assets a;
  auto members = mixed_members(a, 4);
  members[1].terrain = nullptr;
  members[3].walk.tempo_steps_per_min = -5.0;
  members[2].walk.body_height_m = NAN;
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.frame_time_s = 2.0;
  fg_error e;
  EXPECT_EQ(fg_crowd_create(&settings, members.data(), members.size(), &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  const std::string text = message(e);
  EXPECT_NE(text.find("frame_time_s: expected more than 0 and at most 1 s"), std::string::npos) << text;
  EXPECT_NE(text.find("members[1]: set and terrain must not be NULL"), std::string::npos) << text;
  EXPECT_NE(text.find("members[3]: tempo_steps_per_min: expected 0"), std::string::npos) << text;
  EXPECT_NE(text.find("members[2]: body height"), std::string::npos) << text;
  EXPECT_EQ(fg_crowd_create(nullptr, members.data(), 1, &e), nullptr);
  EXPECT_EQ(fg_crowd_step(nullptr), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_size(nullptr), 0u);
  EXPECT_TRUE(std::isnan(fg_terrain_height_at(nullptr, 0.0)));
}

TEST(CApi, PosesOffLeavesNoArraysButPosesStillRead) {
  Assets a;
  const auto members = mixed_members(a, 3);
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.write_poses = 0;
  fg_error e;
  fg_crowd* crowd = fg_crowd_create(&settings, members.data(), members.size(), &e);
  ASSERT_NE(crowd, nullptr);
  fg_crowd_step(crowd);
  EXPECT_EQ(fg_crowd_positions_m(crowd), nullptr);
  EXPECT_EQ(fg_crowd_joint_angles_deg(crowd), nullptr);
  EXPECT_EQ(fg_crowd_contacts(crowd), nullptr);
  fg_pose p;
  EXPECT_EQ(fg_crowd_pose(crowd, 2, &p), FG_OK);
  EXPECT_GT(p.time_s, 0.0);
  fg_crowd_destroy(crowd);
}

TEST(CApi, MessagesLongerThanTheBufferAreCutNotOverrun) {
  Assets a;
  std::vector<fg_crowd_member> members(200, fg_default_crowd_member());  // 200 members without set or terrain
  const fg_crowd_settings settings = fg_default_crowd_settings();
  fg_error e;
  std::memset(&e, 'x', sizeof e);
  EXPECT_EQ(fg_crowd_create(&settings, members.data(), members.size(), &e), nullptr);
  EXPECT_EQ(std::strlen(e.message), FG_ERROR_MESSAGE_BYTES - 1u);
  EXPECT_EQ(std::string(e.message).rfind("members[0]: set and terrain must not be NULL", 0), 0u);
}

}  // namespace
