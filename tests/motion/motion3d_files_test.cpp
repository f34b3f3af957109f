// motion3d.csv's header and ground.obj's triangles, as DESIGN.md describes them.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "support/files3d.hpp"
#include "synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

TEST(Motion3dCsv, HeaderListsEveryPointInDesignOrderThenTheContacts) {
  std::string expected = "frame,time_s";
  for (const std::string& name : fuzzygait::testing::point_names_3d())
    expected += "," + name + "_x," + name + "_y," + name + "_z";
  expected += ",L_contact,R_contact";
  EXPECT_EQ(motion3d_csv_header(), expected);
}

TEST(Motion3dCsv, OneRowPerFrameWithEveryColumn) {
  const Clip clip = fuzzygait::testing::make_synthetic_walk(fuzzygait::testing::SyntheticWalk{});
  const std::string text = format_motion3d_csv(clip);
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')), 2 + 66 + 2 - 1u) << line;
  }
  EXPECT_EQ(rows, clip.frames.size());
}

TEST(GroundObj, StairsBecomeTrianglesFacingUpOrTowardTheWalker) {
  // Level, a riser up, a tread, a riser down, then a slope: the profile's pieces in walking order.
  const std::vector<Vec2> profile = {{-1.0, 0.0}, {0.0, 0.0},  {0.0, 0.17}, {0.28, 0.17},
                                     {0.28, 0.0}, {1.0, 0.0}, {2.0, 0.2}};
  std::stringstream in(format_ground_obj(profile, 0.8));
  std::vector<fuzzygait::testing::P3> v;
  std::vector<std::array<int, 3>> faces;
  for (std::string kind; in >> kind;) {
    if (kind == "v") {
      fuzzygait::testing::P3 p;
      in >> p.x >> p.y >> p.z;
      v.push_back(p);
    } else if (kind == "f") {
      std::array<int, 3> f{};
      in >> f[0] >> f[1] >> f[2];
      faces.push_back(f);
    } else {
      std::string rest;
      std::getline(in, rest);
    }
  }
  ASSERT_EQ(v.size(), 2 * profile.size());
  ASSERT_EQ(faces.size(), 2 * (profile.size() - 1));
  int up = 0, toward = 0, away = 0;
  for (const auto& f : faces) {
    const auto a = v[f[0] - 1], b = v[f[1] - 1], c = v[f[2] - 1];
    const auto u = b - a, w = c - a;
    const fuzzygait::testing::P3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
    EXPECT_GE(n.y, 0.0);
    if (n.y > 0) ++up;
    if (n.y == 0 && n.x < 0) ++toward;
    if (n.y == 0 && n.x > 0) ++away;
    EXPECT_EQ(std::abs(std::abs(a.z) - 0.8) < 1e-9, true);
  }
  EXPECT_EQ(up, 8);      // four treads or slopes, two triangles each
  EXPECT_EQ(toward, 2);  // the riser up faces the walker
  EXPECT_EQ(away, 2);    // the riser down faces the way the walker goes
  fuzzygait::testing::Ground g;
  g.vertices = v;
  for (const auto& f : faces)
    g.triangles.push_back({static_cast<std::size_t>(f[0] - 1), static_cast<std::size_t>(f[1] - 1),
                           static_cast<std::size_t>(f[2] - 1)});
  EXPECT_NEAR(g.height_at(0.1, 0.3), 0.17, 1e-9);
  EXPECT_NEAR(g.height_at(1.5, -0.7), 0.1, 1e-9);
  EXPECT_NEAR(g.height_at(-0.5, 0.0), 0.0, 1e-9);
}

}  // namespace
}  // namespace fuzzygait::motion
