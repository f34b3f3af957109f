// The C API's 3D body: the skeleton's names and rest offsets, a character's 3D pose and a crowd's, the same
// bits as each other and as the C++ library's walk, and every bad argument refused.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/fuzzygait.h"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "support/paths.hpp"

namespace {

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// A frame time whose multiples are exact sums, so that a character advanced frame by frame keeps the
// crowd's clock to the bit.
constexpr double kFrameS = 1.0 / 64.0;

struct Walk3d {
  fg_controller_set* set = nullptr;
  fg_terrain* terrain = nullptr;
  Walk3d() {
    fg_error e;
    set = fg_controller_set_builtin("default", &e);
    terrain = fg_terrain_from_spec("stairs:0.16:0.29:5", &e);
  }
  ~Walk3d() {
    fg_controller_set_destroy(set);
    fg_terrain_destroy(terrain);
  }
};

TEST(CApi3d, NamesTheSkeletonsJointsAndPoints) {
  EXPECT_STREQ(fg_joint_name_3d(0), "Hips");
  EXPECT_STREQ(fg_joint_name_3d(1), "LeftUpLeg");
  EXPECT_STREQ(fg_joint_name_3d(FG_JOINTS_3D - 1), "RightHand");
  EXPECT_EQ(fg_joint_name_3d(FG_JOINTS_3D), nullptr);
  EXPECT_EQ(fg_joint_parent_3d(0), -1);
  for (size_t j = 1; j < FG_JOINTS_3D; ++j) {
    EXPECT_GE(fg_joint_parent_3d(j), 0) << j;
    EXPECT_LT(fg_joint_parent_3d(j), static_cast<int>(j)) << "parents come first";
  }
  EXPECT_EQ(fg_joint_parent_3d(FG_JOINTS_3D), -1);
  EXPECT_STREQ(fg_point_name_3d(0), "pelvis");
  EXPECT_STREQ(fg_point_name_3d(FG_POINTS_3D - 1), "R_wrist");
  EXPECT_EQ(fg_point_name_3d(FG_POINTS_3D), nullptr);
}

TEST(CApi3d, ACharacterPosesAsACrowdMemberAndAsTheLibrarysWalk) {
  Walk3d w;
  fg_error e;
  fg_walk_settings walk = fg_default_walk_settings();
  walk.body_height_m = 1.6;
  fg_character* character = fg_character_create(w.set, w.terrain, &walk, &e);
  ASSERT_NE(character, nullptr) << e.message;
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.frame_time_s = kFrameS;
  settings.write_poses_3d = 1;
  fg_crowd_member member = fg_default_crowd_member();
  member.set = w.set;
  member.terrain = w.terrain;
  member.walk = walk;
  fg_crowd* crowd = fg_crowd_create(&settings, &member, 1, &e);
  ASSERT_NE(crowd, nullptr) << e.message;
  ASSERT_NE(fg_crowd_rotations_3d(crowd), nullptr);

  fg_vec3 rest_character[FG_JOINTS_3D], rest_crowd[FG_JOINTS_3D];
  ASSERT_EQ(fg_character_rest_offsets_3d(character, rest_character), FG_OK);
  ASSERT_EQ(fg_crowd_rest_offsets_3d(crowd, 0, rest_crowd), FG_OK);
  EXPECT_EQ(0, std::memcmp(rest_character, rest_crowd, sizeof rest_crowd));
  const fuzzygait::body::SegmentLengths body = fuzzygait::body::from_height(1.6);
  EXPECT_NEAR(std::abs(rest_character[2].y_m), body.thigh_m, 1e-12) << "LeftLeg hangs a thigh below the hip";

  double widest_sway = 0.0;
  for (int k = 0; k <= 240; ++k) {
    if (k > 0) {
      ASSERT_EQ(fg_character_advance(character, kFrameS), FG_OK);
      ASSERT_EQ(fg_crowd_step(crowd), FG_OK);
    }
    fg_pose3d a, b;
    ASSERT_EQ(fg_character_pose_3d(character, &a), FG_OK);
    ASSERT_EQ(fg_crowd_pose_3d(crowd, 0, &b), FG_OK);
    ASSERT_TRUE(same(a.time_s, b.time_s)) << k;
    ASSERT_TRUE(same(a.root.x_m, b.root.x_m) && same(a.root.y_m, b.root.y_m) && same(a.root.z_m, b.root.z_m)) << k;
    for (size_t j = 0; j < FG_JOINTS_3D; ++j) {
      const fg_quat &p = a.rotation[j], &q = b.rotation[j];
      ASSERT_TRUE(same(p.x, q.x) && same(p.y, q.y) && same(p.z, q.z) && same(p.w, q.w)) << k << " " << j;
      EXPECT_NEAR(p.x * p.x + p.y * p.y + p.z * p.z + p.w * p.w, 1.0, 1e-12);
    }
    for (size_t n = 0; n < FG_POINTS_3D; ++n)
      ASSERT_TRUE(same(a.points[n].x_m, b.points[n].x_m) && same(a.points[n].z_m, b.points[n].z_m)) << k << " " << n;
    EXPECT_EQ(a.left_contact, b.left_contact);
    EXPECT_EQ(a.right_contact, b.right_contact);
    EXPECT_TRUE(a.points[0].x_m == a.root.x_m && a.points[0].z_m == a.root.z_m) << "the pelvis is the Hips";
    widest_sway = std::max(widest_sway, std::abs(a.root.z_m));
  }
  EXPECT_GT(widest_sway, 0.005) << "the pelvis sways over the supporting foot";
  fg_crowd_destroy(crowd);
  fg_character_destroy(character);
}

TEST(CApi3d, TheCrowdsArraysAreTheLibrarysWalkBitForBit) {
  Walk3d w;
  fg_error e;
  fg_crowd_settings settings = fg_default_crowd_settings();  // 1/60 s, as the walk's 60 fps
  settings.write_poses_3d = 1;
  fg_crowd_member member = fg_default_crowd_member();
  member.set = w.set;
  member.terrain = w.terrain;
  member.walk.body_height_m = 1.6;
  fg_crowd* crowd = fg_crowd_create(&settings, &member, 1, &e);
  ASSERT_NE(crowd, nullptr) << e.message;

  // The same walk in C++, its 3D body as `fuzzygait walk` writes motion.glb and motion3d.csv.
  using namespace fuzzygait;
  auto set = gait::ControllerSet::load_builtin("default");
  auto scene = world::parse_terrain_spec("stairs:0.16:0.29:5");
  auto terrain = world::Terrain::build(*scene);
  gait::WalkSettings walk;
  walk.body = body::from_height(1.6);
  auto gait = gait::Gait::build(walk, *terrain, *set);
  ASSERT_TRUE(gait.ok());
  gait::WalkRun run;
  run.fps = 60.0;
  const auto clip = gait::simulate_walk(*gait, run).clip;
  const auto skeleton = gait::build_body3d(clip, set->frontal(), gait::body3d_settings_for(*gait));
  ASSERT_GT(clip.frames.size(), 200u);
  for (std::size_t k = 0; k < 200; ++k) {
    if (k > 0) {
      ASSERT_EQ(fg_crowd_step(crowd), FG_OK);
    }
    const double* q = fg_crowd_rotations_3d(crowd);
    for (std::size_t j = 0; j < FG_JOINTS_3D; ++j, q += 4) {
      const motion::Quat& r = skeleton.rotation(k, j);
      ASSERT_TRUE(same(q[0], r.x) && same(q[1], r.y) && same(q[2], r.z) && same(q[3], r.w)) << k << " " << j;
    }
    const auto points = motion::body_points_3d(skeleton, k);
    const double* p = fg_crowd_positions_3d_m(crowd);
    for (std::size_t n = 0; n < FG_POINTS_3D; ++n, p += 3)
      ASSERT_TRUE(same(p[0], points[n].x) && same(p[1], points[n].y) && same(p[2], points[n].z)) << k << " " << n;
    const double* root = fg_crowd_roots_3d_m(crowd);
    ASSERT_TRUE(same(root[2], skeleton.root_position_m[k].z)) << k;
  }
  fg_crowd_destroy(crowd);
}

TEST(CApi3d, WithoutThe3dPosesThereAreNoArraysAndNoPose) {
  Walk3d w;
  fg_error e;
  fg_crowd_settings settings = fg_default_crowd_settings();
  EXPECT_EQ(settings.write_poses_3d, 0);
  fg_crowd_member member = fg_default_crowd_member();
  member.set = w.set;
  member.terrain = w.terrain;
  fg_crowd* crowd = fg_crowd_create(&settings, &member, 1, &e);
  ASSERT_NE(crowd, nullptr) << e.message;
  EXPECT_EQ(fg_crowd_rotations_3d(crowd), nullptr);
  EXPECT_EQ(fg_crowd_roots_3d_m(crowd), nullptr);
  EXPECT_EQ(fg_crowd_positions_3d_m(crowd), nullptr);
  fg_pose3d pose;
  EXPECT_EQ(fg_crowd_pose_3d(crowd, 0, &pose), FG_INVALID_ARGUMENT);
  fg_vec3 rest[FG_JOINTS_3D];
  EXPECT_EQ(fg_crowd_rest_offsets_3d(crowd, 0, rest), FG_OK) << "the skeleton is there all the same";
  fg_crowd_destroy(crowd);

  settings.write_poses = 0;
  settings.write_poses_3d = 1;
  EXPECT_EQ(fg_crowd_create(&settings, &member, 1, &e), nullptr);
  EXPECT_EQ(e.status, FG_INVALID_ARGUMENT);
  EXPECT_NE(std::string(e.message).find("write_poses_3d"), std::string::npos) << e.message;
}

TEST(CApi3d, BadArgumentsAreRefused) {
  Walk3d w;
  fg_error e;
  fg_walk_settings walk = fg_default_walk_settings();
  fg_character* character = fg_character_create(w.set, w.terrain, &walk, &e);
  ASSERT_NE(character, nullptr);
  fg_pose3d pose;
  fg_vec3 rest[FG_JOINTS_3D];
  EXPECT_EQ(fg_character_pose_3d(nullptr, &pose), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_pose_3d(character, nullptr), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_rest_offsets_3d(nullptr, rest), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_character_rest_offsets_3d(character, nullptr), FG_INVALID_ARGUMENT);
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.write_poses_3d = 1;
  fg_crowd_member member = fg_default_crowd_member();
  member.set = w.set;
  member.terrain = w.terrain;
  fg_crowd* crowd = fg_crowd_create(&settings, &member, 1, &e);
  ASSERT_NE(crowd, nullptr);
  EXPECT_EQ(fg_crowd_pose_3d(crowd, 1, &pose), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_pose_3d(crowd, 0, nullptr), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_pose_3d(nullptr, 0, &pose), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_rest_offsets_3d(crowd, 1, rest), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_rest_offsets_3d(nullptr, 0, rest), FG_INVALID_ARGUMENT);
  EXPECT_EQ(fg_crowd_rotations_3d(nullptr), nullptr);
  EXPECT_EQ(fg_crowd_pose_3d(crowd, 0, &pose), FG_OK);
  fg_crowd_destroy(crowd);
  fg_character_destroy(character);
}

}  // namespace

namespace {

// A scene with a path, loaded through the C API: the character walks around its corners in 3D.
TEST(CApi3d, ACharacterOnASceneWithAPathFollowsIt) {
  fg_error e;
  fg_controller_set* set = fg_controller_set_builtin("default", &e);
  ASSERT_NE(set, nullptr) << e.message;
  const std::string scene = (fuzzygait::testing::source_dir() / "tests/world/scenes/path_corners.json").string();
  fg_terrain* terrain = fg_terrain_load_scene(scene.c_str(), &e);
  ASSERT_NE(terrain, nullptr) << e.message;
  fg_walk_settings walk = fg_default_walk_settings();
  fg_character* character = fg_character_create(set, terrain, &walk, &e);
  ASSERT_NE(character, nullptr) << e.message;
  // The path (tests/world/scenes/path_corners.json): along +x to a corner at x = 5 (radius 1.5), along +z to
  // one at z = 4 (radius 1), then along +x again. Walked for 14 s at about 1.3 m/s, it reaches the last leg.
  for (int k = 0; k < 14 * 64; ++k) ASSERT_EQ(fg_character_advance(character, kFrameS), FG_OK);
  fg_pose3d pose;
  ASSERT_EQ(fg_character_pose_3d(character, &pose), FG_OK);
  EXPECT_NEAR(pose.root.z_m, 4.0, 0.1) << "on the last leg, z = 4";
  EXPECT_GT(pose.root.x_m, 5.0);
  // Facing along +x again: the right hip (point 7) to the right (+z) of the left (point 1).
  EXPECT_GT(pose.points[7].z_m - pose.points[1].z_m, 0.1);
  fg_character_destroy(character);
  fg_terrain_destroy(terrain);
  fg_controller_set_destroy(set);
}

}  // namespace
