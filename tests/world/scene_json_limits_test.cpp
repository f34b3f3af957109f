// Hostile scene files: deep nesting, huge files, bad bytes, missing files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzzygait/world/scene_json.hpp"

namespace fuzzygait::world {
namespace {

TEST(SceneJsonLimits, DeepNestingIsRejectedWithoutRecursing) {
  const std::string deep = "{\"segments\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const auto scene = read_scene_json(deep, "deep.json");
  ASSERT_FALSE(scene.ok());
  ASSERT_EQ(scene.errors().size(), 1u);
  EXPECT_EQ(scene.errors()[0].line, 1u);
  EXPECT_EQ(scene.errors()[0].column, 14u + 63u);  // the 64th '[' is the 65th level
  EXPECT_EQ(scene.errors()[0].message.rfind("nesting deeper than 64 levels", 0), 0u);
}

TEST(SceneJsonLimits, BracketsInsideStringsDoNotCountAsNesting) {
  const std::string text = "{\"segments\": [], \"x" + std::string(200, '[') + "\\\"\": 1}";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());  // the key is unknown, but it is not nesting
  EXPECT_NE(scene.errors()[0].message.find("unknown key"), std::string::npos) << scene.errors()[0].message;
}

TEST(SceneJsonLimits, SixtyFourLevelsAreFine) {
  const std::string text = "{\"segments\": " + std::string(63, '[') + std::string(63, ']') + "}";
  const auto scene = read_scene_json(text, "s.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].message.find("nesting"), std::string::npos) << scene.errors()[0].message;
}

TEST(SceneJsonLimits, TextOverSixteenMebibytesIsRefused) {
  const std::string big(kMaxSceneFileBytes + 1, ' ');
  const auto scene = read_scene_json(big, "big.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].message, "the file is 16777217 bytes; scene files may be at most 16 MiB");
}

TEST(SceneJsonLimits, InvalidUtf8IsASyntaxErrorPrintedSafely) {
  const auto scene = read_scene_json("{\"segments\": [], \"\xff\": 1}", "u.json");
  ASSERT_FALSE(scene.ok());
  const std::string& message = scene.errors()[0].message;
  EXPECT_NE(message.find("ill-formed UTF-8"), std::string::npos) << message;
  EXPECT_NE(message.find("\\xff"), std::string::npos) << message;
  for (char c : message)
    EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f);
}

TEST(SceneJsonLimits, NullAndBooleansAreWrongTypes) {
  const auto scene = read_scene_json(
      R"({"segments": [{"type": "flat", "length": null}, {"type": "flat", "length": true}]})", "n.json");
  ASSERT_FALSE(scene.ok());
  ASSERT_EQ(scene.errors().size(), 2u);
  EXPECT_NE(scene.errors()[0].message.find("got null"), std::string::npos);
  EXPECT_NE(scene.errors()[1].message.find("got boolean"), std::string::npos);
}

TEST(SceneJsonLimits, TooManyTreadsInOneSceneAreRefused) {
  std::string text = "{\"segments\": [";
  for (int i = 0; i < 101; ++i)
    text += std::string(i ? "," : "") + R"({"type":"stairs","rise":0.1,"run":0.3,"count":10000})";
  text += "]}";
  const auto scene = read_scene_json(text, "many.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].message.rfind("segments: the scene has 1010002 pieces of ground", 0), 0u)
      << scene.errors()[0].message;
}

TEST(SceneJsonLimits, AByteOrderMarkIsSkippedAndPositionsStillMatch) {
  const auto good =
      read_scene_json("\xEF\xBB\xBF{\"segments\": [{\"type\": \"flat\", \"length\": 1}]}", "bom.json");
  ASSERT_TRUE(good.ok()) << good.errors()[0].message;
  const auto bad =
      read_scene_json("\xEF\xBB\xBF{\"segments\": [{\"type\": \"flat\", \"length\": 0}]}", "bom.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors()[0].column, 45u);  // counted in bytes, the mark included
  EXPECT_EQ(bad.errors()[0].message.rfind("segments[0].length:", 0), 0u);
}

TEST(SceneJsonLimits, TrailingTextAndCommentsAreSyntaxErrors) {
  const auto trailing = read_scene_json("{\"segments\": []}\n{}", "t.json");
  ASSERT_FALSE(trailing.ok());
  EXPECT_EQ(trailing.errors()[0].line, 2u);
  EXPECT_EQ(trailing.errors()[0].column, 1u);
  EXPECT_NE(trailing.errors()[0].message.find("expected end of input"), std::string::npos);
  const auto comment = read_scene_json("{\"segments\": [] // none\n}", "c.json");
  ASSERT_FALSE(comment.ok());
  EXPECT_EQ(comment.errors()[0].line, 1u);
}

TEST(SceneJsonLimits, WindowsLineEndingsKeepLineNumbers) {
  const auto scene = read_scene_json(
      "{\r\n\"segments\": [\r\n{\"type\": \"slope\", \"degrees\": 90, \"length\": 1}]}", "crlf.json");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].line, 3u);
  EXPECT_EQ(scene.errors()[0].column, 30u);
}

TEST(SceneJsonLimits, EscapedKeysAreDecodedBeforeTheyAreChecked) {
  const auto scene = read_scene_json(R"({"segments": [{"type": "flat", "len\u0067th": 2}]})", "e.json");
  ASSERT_TRUE(scene.ok()) << scene.errors()[0].message;
  EXPECT_EQ(scene->segments[0].length_m, 2.0);
  const auto unknown =
      read_scene_json(R"({"segments": [{"type": "flat", "length": 2, "tab\tkey": 1}]})", "e.json");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.errors()[0].message,
            "segments[0].tab\\x09key: unknown key \"tab\\x09key\" for a flat segment; expected type, length");
  EXPECT_EQ(unknown.errors()[0].column, 45u);
}

TEST(SceneJsonLimits, ManyBadSegmentsAreAllReported) {
  std::string text = "{\"segments\": [\n";
  for (int i = 0; i < 500; ++i) text += std::string(i ? ",\n" : "") + R"({"type": "flat", "length": -1})";
  text += "]}";
  const auto scene = read_scene_json(text, "m.json");
  ASSERT_FALSE(scene.ok());
  ASSERT_EQ(scene.errors().size(), 500u);
  EXPECT_EQ(scene.errors()[499].line, 501u);
  EXPECT_EQ(scene.errors()[499].message.rfind("segments[499].length:", 0), 0u);
}

class SceneFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fuzzygait_scene_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(SceneFile, ReadsAFileAndNamesItInDiagnostics) {
  const auto good = write("good.json", R"({"segments": [{"type": "flat", "length": 1}]})");
  const auto scene = read_scene_file(good);
  ASSERT_TRUE(scene.ok());
  EXPECT_EQ(scene->segments.size(), 1u);
  const auto bad = write("bad.json", "{\"segments\": [\n{\"type\": \"flat\", \"length\": 0}]}");
  const auto problems = read_scene_file(bad);
  ASSERT_FALSE(problems.ok());
  EXPECT_EQ(problems.errors()[0].file, bad.string());
  EXPECT_EQ(problems.errors()[0].line, 2u);
  EXPECT_EQ(problems.errors()[0].column, 28u);
}

TEST_F(SceneFile, MissingFilesAndFoldersAreReported) {
  const auto missing = read_scene_file(dir_ / "nope.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.errors()[0].message, "cannot open: no such file");
  const auto folder = read_scene_file(dir_);
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.errors()[0].message, "is a folder, expected a scene file");
}

TEST_F(SceneFile, AFileOverTheLimitIsRefusedBeforeReading) {
  const auto path = dir_ / "huge.json";
  { std::ofstream(path, std::ios::binary).flush(); }
  std::filesystem::resize_file(path, kMaxSceneFileBytes + 10);
  const auto scene = read_scene_file(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].message, "the file is 16777226 bytes; scene files may be at most 16 MiB");
}

TEST_F(SceneFile, AnEndlessDeviceIsCutOffAtTheLimit) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero here";
  const auto scene = read_scene_file("/dev/zero");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].message, "the file is larger than 16 MiB, the limit for scene files");
}

TEST_F(SceneFile, AnEmptyFileIsASyntaxErrorAtItsStart) {
  const auto scene = read_scene_file(write("empty.json", ""));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.errors()[0].line, 1u);
  EXPECT_EQ(scene.errors()[0].column, 1u);
}

}  // namespace
}  // namespace fuzzygait::world
