// Blender's own importers open motion.bvh and motion.glb, and the knees of the imported skeleton match the
// walk's 3D knees (motion3d.csv) within 0.5 degrees on every frame; motion.glb and ground.obj imported together put the planted
// feet on the imported ground. Needs `blender` on PATH (Debian package blender, not in the
// project's packages: it is large); reported as skipped, not passed, without it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/gltf_writer.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "support/files3d.hpp"
#include "support/run_cli.hpp"

namespace fuzzygait {
namespace {

namespace fs = std::filesystem;

bool blender_available() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

struct KneeRow {
  double left, right;
};

std::vector<KneeRow> read_knees(const fs::path& csv) {
  std::istringstream in(testing::read_text(csv));
  std::string line;
  std::getline(in, line);  // header
  std::vector<KneeRow> rows;
  while (std::getline(in, line)) {
    int frame = 0;
    KneeRow row{};
    if (std::sscanf(line.c_str(), "%d,%lf,%lf", &frame, &row.left, &row.right) == 3) rows.push_back(row);
  }
  return rows;
}

class BlenderImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!blender_available()) return;
    // One folder per process: CTest runs each test in its own process, possibly at the same time.
    folder_ = fs::temp_directory_path() / ("fuzzygait_test_blender_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    const auto walk = testing::run_cli("walk --steps 4 --out " + folder_.string());
    ASSERT_EQ(walk.exit_code, 0) << walk.err;
    auto clip = motion::read_motion_csv(folder_ / "motion.csv");
    ASSERT_TRUE(clip.ok()) << to_string(clip.errors());
    auto body = motion::read_body_json(folder_ / "body.json");
    ASSERT_TRUE(body.ok()) << to_string(body.errors());
    clip->body = *body;
    // `fuzzygait walk` writes motion.glb; write it here if this build's walk does not yet.
    if (!fs::exists(folder_ / "motion.glb")) {
      ASSERT_EQ(motion::write_gltf(folder_ / "motion.glb", *clip), "");
    }
    clip_ = std::move(clip).value();
    motion3d_ = testing::read_motion3d((folder_ / "motion3d.csv").string());
    ASSERT_EQ(motion3d_.problem, "");
  }

  // Imports `file` in Blender and returns the largest knee difference, in degrees, from the knees the walk's
  // 3D body has (the angle between thigh and shank in motion3d.csv, which the file's skeleton carries; the
  // 3D legs differ from motion.csv's sagittal ones by the frontal motion).
  static double max_knee_error(const std::string& file) {
    const auto out = folder_ / (file + ".knees.csv");
    const auto run = testing::run_command("blender -b --factory-startup --python-exit-code 1 -P " +
                                          std::string(FUZZYGAIT_SOURCE_DIR) + "/tests/blender/blender_knees.py -- " +
                                          (folder_ / file).string() + " " + std::to_string(clip_.fps) + " " +
                                          out.string());
    EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
    const auto knees = read_knees(out);
    EXPECT_EQ(knees.size(), motion3d_.frames.size()) << file;
    double worst = 0.0;
    for (std::size_t i = 0; i < std::min(knees.size(), motion3d_.frames.size()); ++i) {
      const auto& f = motion3d_.frames[i];
      for (int side = 0; side < 2; ++side) {
        const std::string s = side == 0 ? "L_" : "R_";
        const auto hip = f.points[testing::point_index(s + "hip")], knee = f.points[testing::point_index(s + "knee")],
                   ankle = f.points[testing::point_index(s + "ankle")];
        const auto thigh = knee - hip, shank = ankle - knee;
        const double cosine = testing::dot(thigh, shank) / (testing::norm(thigh) * testing::norm(shank));
        const double expected = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI;
        worst = std::max(worst, std::abs((side == 0 ? knees[i].left : knees[i].right) - expected));
      }
    }
    return worst;
  }

  static inline fs::path folder_;
  static inline motion::Clip clip_;
  static inline testing::Motion3d motion3d_;
};

TEST_F(BlenderImport, BvhKneesMatchTheWalks3dKnees) {
  if (!blender_available()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender to run this test)";
  const double worst = max_knee_error("motion.bvh");
  RecordProperty("max_knee_error_deg", std::to_string(worst));
  std::printf("motion.bvh: largest knee difference from motion3d.csv over %zu frames: %.4f deg\n",
              clip_.frames.size(), worst);
  EXPECT_LT(worst, 0.5);
}

TEST_F(BlenderImport, GlbKneesMatchTheWalks3dKnees) {
  if (!blender_available()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender to run this test)";
  const double worst = max_knee_error("motion.glb");
  RecordProperty("max_knee_error_deg", std::to_string(worst));
  std::printf("motion.glb: largest knee difference from motion3d.csv over %zu frames: %.4f deg\n",
              clip_.frames.size(), worst);
  EXPECT_LT(worst, 0.5);
}

// motion.glb and ground.obj imported with Blender's defaults share one world: on every frame, each ball joint
// as Blender evaluates the bones is where motion3d.csv has it (Blender's Z up: (x, -z, y)), and where the
// walk has the ball planted, Blender's ray down onto the imported ground finds it on the ground.
TEST(BlenderGround, PlantedFeetStandOnTheImportedGround) {
  if (!blender_available()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender to run this test)";
  const fs::path folder = fs::temp_directory_path() / ("fuzzygait_test_blender_ground_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  const auto walk = testing::run_cli("walk --terrain stairs:0.17:0.28:4 --steps 10 --out " + folder.string());
  ASSERT_EQ(walk.exit_code, 0) << walk.err;
  const auto motion = testing::read_motion3d((folder / "motion3d.csv").string());
  ASSERT_EQ(motion.problem, "");
  const auto ground = testing::read_ground_obj((folder / "ground.obj").string());
  ASSERT_EQ(ground.problem, "");
  const auto out = folder / "ground_check.csv";
  const auto run = testing::run_command("blender -b --factory-startup --python-exit-code 1 -P " +
                                        std::string(FUZZYGAIT_SOURCE_DIR) + "/tests/blender/blender_ground.py -- " +
                                        (folder / "motion.glb").string() + " " + (folder / "ground.obj").string() +
                                        " 60 " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  std::istringstream in(testing::read_text(out));
  std::string line;
  std::getline(in, line);
  std::size_t frame = 0;
  int planted = 0;
  double worst_position = 0.0, worst_planted = 0.0;
  for (; std::getline(in, line) && frame < motion.frames.size(); ++frame) {
    double v[9];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4],
                          &v[5], &v[6], &v[7], &v[8]),
              9)
        << line;
    const auto& f = motion.frames[frame];
    for (int side = 0; side < 2; ++side) {
      const auto ball = f.points[testing::point_index(side == 0 ? "L_ball" : "R_ball")];
      const double* b = &v[1 + 4 * side];
      worst_position = std::max({worst_position, std::abs(b[0] - ball.x), std::abs(b[1] + ball.z),
                                 std::abs(b[2] - ball.y)});
      const bool grounded = f.contact[side] && std::abs(ball.y - ground.height_at(ball.x, ball.z)) <= 0.002;
      if (!grounded) continue;
      ++planted;
      EXPECT_FALSE(std::isnan(b[3])) << "frame " << frame << ": no ground under the ball";
      worst_planted = std::max(worst_planted, std::abs(b[3]));
    }
  }
  EXPECT_EQ(frame, motion.frames.size());
  std::printf("Blender: ball joints within %.3f mm of motion3d.csv; %d planted balls, the farthest %.3f mm from "
              "the imported ground\n", worst_position * 1e3, planted, worst_planted * 1e3);
  EXPECT_LT(worst_position, 0.001);  // glTF stores floats
  EXPECT_GT(planted, 100);
  EXPECT_LE(worst_planted, 0.0025);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace fuzzygait
