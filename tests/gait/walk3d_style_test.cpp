// The 3D body's frontal and transverse motion against people's at each of Schwartz's (2008) five speed
// groups (../shared/reference/schwartz2008_all_planes.csv): pelvis obliquity, pelvis rotation, hip adduction
// and foot progression inside the group's 1 SD band over >= 75 % of the cycle, r >= 0.8 with the group's mean
// for the first three; and at free speed the step width (Donelan et al. 2001), the pelvis's sway (Tesio et
// al.) and the arm swing. Judged from motion3d.csv alone (tests/support/files3d.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "support/files3d.hpp"
#include "walk_support.hpp"

namespace fuzzygait::gait::testing {
namespace {

namespace ft = fuzzygait::testing;

const char* const kGroups[5] = {"very_slow", "slow", "free", "fast", "very_fast"};
const double kGroupSpeed[5] = {0.172, 0.290, 0.429, 0.560, 0.694};  // v / sqrt(g L), Schwartz 2008

// angle -> group -> (mean, sd) every 2 % of the cycle, read from the table as it stands.
struct Band {
  std::vector<double> mean, sd;
};
std::map<std::string, std::map<std::string, Band>> read_table() {
  std::ifstream in(fuzzygait::testing::shared_dir() / "reference/schwartz2008_all_planes.csv");
  std::map<std::string, std::map<std::string, Band>> table;
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    for (int g = 0; g < 5; ++g) {
      auto& band = table[cells[0]][kGroups[g]];
      band.mean.push_back(std::stod(cells[2 + 2 * g]));
      band.sd.push_back(std::stod(cells[3 + 2 * g]));
    }
  }
  return table;  // rows come in order of percent_cycle, 0 to 100
}

ft::Motion3d walk_3d(double dimensionless_speed, double height_m = 1.75) {
  auto terrain = world::Terrain::build(spec("flat"));
  const auto& set = builtin_set("default");
  WalkSettings settings;
  settings.body = body::from_height(height_m);
  settings.speed_m_per_s = dimensionless_speed * std::sqrt(kGravityM_S2 * settings.body.leg_length_m());
  auto gait = Gait::build(settings, terrain.value(), set);
  EXPECT_TRUE(gait.ok()) << to_string(gait.errors());
  const auto walk = simulate_walk(gait.value(), {16, 60.0, {}});
  const auto body3d = build_body3d(walk.clip, set.frontal(), body3d_settings_for(gait.value()));
  const auto path = std::filesystem::temp_directory_path() /
                    ("fuzzygait_3d_style_" + std::to_string(::getpid()) + "_" + std::to_string(dimensionless_speed) + ".csv");
  EXPECT_EQ(motion::write_motion3d_csv(path, walk.clip, body3d), "");
  auto m = ft::read_motion3d(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(m.problem, "");
  return m;
}

struct Judged {
  double inside = 0.0, r = 0.0;
};
Judged judge(const std::vector<double>& curve, const Band& band) {
  Judged j;
  for (std::size_t i = 0; i < curve.size(); ++i) j.inside += std::abs(curve[i] - band.mean[i]) <= band.sd[i] ? 1.0 : 0.0;
  j.inside /= static_cast<double>(curve.size());
  j.r = ft::correlation(curve, band.mean);
  return j;
}

class Walk3dStyle : public ::testing::TestWithParam<int> {};

TEST_P(Walk3dStyle, PelvisHipAndFootFollowPeoplesAtThisSpeed) {
  const int g = GetParam();
  static const auto table = read_table();
  const auto m = walk_3d(kGroupSpeed[g]);
  ASSERT_GT(m.frames.size(), 300u);
  std::vector<double> obliquity, rotation;
  std::array<std::vector<double>, 2> adduction, progression;
  for (const auto& f : m.frames) {
    const auto a = ft::frontal_angles(f);
    obliquity.push_back(a.obliquity_left);
    rotation.push_back(a.rotation_left);
    for (int s = 0; s < 2; ++s) {
      adduction[s].push_back(a.adduction[s]);
      progression[s].push_back(a.progression[s]);
    }
  }
  // The right side's obliquity and rotation are the left's with the sign turned, at the right's own phase.
  std::vector<double> obliquity_right, rotation_right;
  for (std::size_t i = 0; i < obliquity.size(); ++i) {
    obliquity_right.push_back(-obliquity[i]);
    rotation_right.push_back(-rotation[i]);
  }
  const auto both = [&](const std::vector<double>& left, const std::vector<double>& right) {
    auto a = ft::cycle_mean(m, 0, left), b = ft::cycle_mean(m, 1, right);
    EXPECT_EQ(a.size(), 51u);
    EXPECT_EQ(b.size(), 51u);
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) a[i] = 0.5 * (a[i] + b[i]);
    return a;
  };
  const std::string group = kGroups[g];
  const std::pair<const char*, std::vector<double>> curves[4] = {
      {"pelvis_obliquity", both(obliquity, obliquity_right)},
      {"pelvis_rotation", both(rotation, rotation_right)},
      {"hip_adduction", both(adduction[0], adduction[1])},
      {"foot_progression", both(progression[0], progression[1])}};
  for (const auto& [name, curve] : curves) {
    ASSERT_EQ(curve.size(), 51u);
    const Judged j = judge(curve, table.at(name).at(group));
    std::printf("3d %-9s %-16s inside 1 SD %3.0f %% of the cycle, r %.3f\n", group.c_str(), name, 100.0 * j.inside, j.r);
    EXPECT_GE(j.inside, 0.75) << name;
    if (std::string(name) != "foot_progression") {
      EXPECT_GE(j.r, 0.8) << name;
    }
  }
}

std::string group_name(const ::testing::TestParamInfo<int>& group) {
  return kGroups[group.param];
}
INSTANTIATE_TEST_SUITE_P(SpeedGroups, Walk3dStyle, ::testing::Range(0, 5), group_name);

// At free speed: step width 0.10-0.16 leg lengths (Donelan et al. 2001: 0.13 L preferred), the pelvis's sway
// 2-5 cm from side to side (Tesio et al.: the centre of mass's path about 5 cm across), the shoulder's flexion
// over a 20-40 deg range and against the same side's hip (r <= -0.8).
TEST(Walk3dStyle, StepWidthSwayAndArmSwingAtFreeSpeed) {
  const double leg = body::from_height(1.75).leg_length_m();
  const auto m = walk_3d(kGroupSpeed[2]);
  std::vector<double> left_heel_z, right_heel_z;
  for (std::size_t i = 1; i < m.frames.size(); ++i) {
    for (int s = 0; s < 2; ++s)
      if (m.frames[i].contact[s] && !m.frames[i - 1].contact[s])
        (s == 0 ? left_heel_z : right_heel_z).push_back(m.frames[i].points[ft::point_index(s == 0 ? "L_heel" : "R_heel")].z);
  }
  ASSERT_GE(left_heel_z.size(), 4u);
  ASSERT_GE(right_heel_z.size(), 4u);
  const double width = (right_heel_z.back() - left_heel_z.back()) / leg;
  std::vector<double> sway, shoulder, thigh;
  for (const auto& f : m.frames) {
    sway.push_back(f.points[0].z);
    const auto a = ft::frontal_angles(f);
    shoulder.push_back(a.shoulder_flexion[0]);
    thigh.push_back(a.thigh_flexion[0]);
  }
  const auto sway_cycle = ft::cycle_mean(m, 0, sway, 2);
  const auto shoulder_cycle = ft::cycle_mean(m, 0, shoulder, 2);
  const auto thigh_cycle = ft::cycle_mean(m, 0, thigh, 2);
  const auto range = [](const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  const double r = ft::correlation(shoulder_cycle, thigh_cycle);
  std::printf("3d free: step width %.3f L, pelvis sway %.1f cm, shoulder flexion range %.1f deg, r with the hip %.3f\n",
              width, 100.0 * range(sway_cycle), range(shoulder_cycle), r);
  EXPECT_GE(width, 0.10);
  EXPECT_LE(width, 0.16);
  EXPECT_GE(range(sway_cycle), 0.02);
  EXPECT_LE(range(sway_cycle), 0.05);
  EXPECT_GE(range(shoulder_cycle), 20.0);
  EXPECT_LE(range(shoulder_cycle), 40.0);
  EXPECT_LE(r, -0.8);
}

}  // namespace
}  // namespace fuzzygait::gait::testing
