// The readers never crash, hang or accept garbage: every prefix of a valid file and random bytes give a
// result (usually errors), never undefined behaviour (run under the sanitizer build to make that strict).
#include <gtest/gtest.h>

#include <random>

#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/bvh_writer.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/motion/ground_obj.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"
#include "fuzzygait/motion/motion_csv.hpp"
#include "fuzzygait/motion/terrain_csv.hpp"
#include "motion/synthetic_walk.hpp"

namespace fuzzygait::motion {
namespace {

TEST(Robustness, EveryPrefixOfAValidBvhIsHandled) {
  const std::string text = format_bvh(testing::make_synthetic_walk({.fps = 30.0, .strides = 1}));
  // A cut inside the last row can leave a shorter but valid number; any earlier cut lacks values or rows.
  const std::size_t last_row = text.rfind('\n', text.size() - 2) + 1;
  std::size_t accepted = 0;
  for (std::size_t length = 0; length < last_row; length += 11) {
    const auto result = parse_bvh(std::string_view(text).substr(0, length), "prefix.bvh");
    if (result.ok()) {
      ++accepted;
      continue;
    }
    for (const Diagnostic& d : result.errors()) EXPECT_FALSE(d.message.empty());
  }
  EXPECT_EQ(accepted, 0u);  // a cut-off file is missing frames or values
  ASSERT_TRUE(parse_bvh(text, "whole.bvh").ok());
}

TEST(Robustness, RandomBytesAndMutationsNeverCrashAnyReader) {
  std::mt19937 random(7);
  const std::string bvh = format_bvh(testing::make_synthetic_walk({.fps = 20.0, .strides = 1}));
  const std::string csv = format_motion_csv(testing::make_synthetic_walk({.fps = 20.0, .strides = 1}));
  for (int trial = 0; trial < 300; ++trial) {
    std::string mutated_bvh = bvh;
    std::string mutated_csv = csv;
    for (int k = 0; k < 5; ++k) {
      mutated_bvh[random() % mutated_bvh.size()] = static_cast<char>(random() % 256);
      mutated_csv[random() % mutated_csv.size()] = static_cast<char>(random() % 256);
    }
    const auto parsed = parse_bvh(mutated_bvh, "m.bvh");
    if (parsed.ok()) (void)extract_sagittal(*parsed);  // a file that still parses must not break extraction
    (void)parse_motion_csv(mutated_csv, "m.csv");
    std::string noise(static_cast<std::size_t>(random() % 400), '\0');
    for (char& c : noise) c = static_cast<char>(random() % 256);
    EXPECT_FALSE(parse_bvh(noise, "n.bvh").ok());
    EXPECT_FALSE(parse_motion_csv(noise, "n.csv").ok());
    EXPECT_FALSE(parse_terrain_csv(noise, "n.csv").ok());
    EXPECT_FALSE(parse_body_json(noise, "n.json").ok());
    EXPECT_FALSE(parse_motion3d_csv(noise, "n.csv").ok());
    EXPECT_FALSE(parse_ground_obj(noise, "n.obj").ok());
  }
}

TEST(Robustness, MutatedMotion3dAndGroundFilesNeverCrashTheirReaders) {
  std::mt19937 random(11);
  const std::string csv = format_motion3d_csv(testing::make_synthetic_walk({.fps = 20.0, .strides = 1}));
  const std::vector<Vec2> stairs = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.17}, {1.3, 0.17}, {2.3, 0.27}};
  const std::string obj = format_ground_obj(stairs, 1.0, 5.0);
  for (int trial = 0; trial < 300; ++trial) {
    std::string mutated_csv = csv;
    std::string mutated_obj = obj;
    for (int k = 0; k < 5; ++k) {
      mutated_csv[random() % mutated_csv.size()] = static_cast<char>(random() % 256);
      mutated_obj[random() % mutated_obj.size()] = static_cast<char>(random() % 256);
    }
    const auto motion = parse_motion3d_csv(mutated_csv, "m.csv");
    for (const auto& d : motion.errors()) EXPECT_GT(d.column, 0u);
    const auto mesh = parse_ground_obj(mutated_obj, "m.obj");
    if (mesh.ok()) {
      for (const auto& t : mesh->triangles)
        for (const std::uint32_t v : t) EXPECT_LT(v, mesh->vertices.size());
    }
  }
}

TEST(Robustness, ADegenerateCaptureIsAnErrorNotACrash) {
  // Joints named like a rig but every offset zero: the legs have no length.
  const std::string text =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n"
      "JOINT LeftUpLeg\n{\nOFFSET 0 0 0\nJOINT LeftLeg\n{\nOFFSET 0 0 0\nJOINT LeftFoot\n{\nOFFSET 0 0 0\n"
      "JOINT LeftToeBase\n{\nOFFSET 0 0 0\n}\n}\n}\n}\n"
      "JOINT RightUpLeg\n{\nOFFSET 0 0 0\nJOINT RightLeg\n{\nOFFSET 0 0 0\nJOINT RightFoot\n{\nOFFSET 0 0 0\n"
      "JOINT RightToeBase\n{\nOFFSET 0 0 0\n}\n}\n}\n}\n"
      "JOINT Neck\n{\nOFFSET 0 0 0\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n0 0 0\n0 0 0\n";
  const auto bvh = parse_bvh(text, "zero.bvh");
  ASSERT_TRUE(bvh.ok()) << to_string(bvh.errors());
  const auto extracted = extract_sagittal(*bvh);
  ASSERT_FALSE(extracted.ok());
  EXPECT_NE(to_string(extracted.errors()).find("no length"), std::string::npos);
}

}  // namespace
}  // namespace fuzzygait::motion
