// Malformed scene files through `fuzzygait walk --scene FILE --out DIR`: every one rejected with a
// message naming the file and the line, no crash, no stack exhausted by deep nesting, nothing written.
#include <gtest/gtest.h>

#include <string>

#include "hardening/bad_file.hpp"

namespace fuzzygait::testing {
namespace {

const char* const kValidScene =
    R"({"segments": [{"type": "flat", "length": 2.5}, {"type": "slope", "degrees": 8, "length": 3},
                {"type": "stairs", "rise": 0.17, "run": 0.28, "count": 10}]}
)";

const BadFile kBadScenes[] = {
    {"arrays_nested_100000_deep", [](const std::string&) {
       return std::string(100000, '[') + std::string(100000, ']'); }},
    {"objects_nested_100000_deep", [](const std::string&) {
       return "{\"segments\": " + repeated("{\"a\": ", 100000) + "1" + std::string(100000, '}') + "}"; }},
    {"truncated_in_a_key", [](const std::string& v) { return v.substr(0, v.find("length") + 3); }},
    {"truncated_after_a_segment", [](const std::string& v) { return v.substr(0, v.find("}, {") + 1); }},
    {"binary_junk", [](const std::string&) { return binary_junk(4096, 6); }},
    {"nul_byte", [](const std::string& v) { return replaced(v, "\"flat\"", std::string("\"fl\0at\"", 7)); }},
    {"ill_formed_utf8", [](const std::string& v) { return replaced(v, "\"flat\"", "\"fl\xc3\x28" "at\""); }},
    {"unknown_segment_type", [](const std::string& v) { return replaced(v, "\"flat\"", "\"ramp\""); }},
    {"unknown_key", [](const std::string& v) { return replaced(v, "\"length\": 2.5", "\"lenght\": 2.5"); }},
    {"repeated_key", [](const std::string& v) {
       return replaced(v, "\"length\": 2.5", "\"length\": 2.5, \"length\": 3"); }},
    {"missing_key", [](const std::string& v) { return replaced(v, "\"degrees\": 8, ", ""); }},
    {"string_for_a_number", [](const std::string& v) { return replaced(v, "\"length\": 2.5", "\"length\": \"2.5\""); }},
    {"slope_of_60_degrees", [](const std::string& v) { return replaced(v, "\"degrees\": 8", "\"degrees\": 60"); }},
    {"slope_of_minus_75_degrees", [](const std::string& v) {
       return replaced(v, "\"degrees\": 8", "\"degrees\": -75"); }},
    {"negative_length", [](const std::string& v) { return replaced(v, "\"length\": 2.5", "\"length\": -2.5"); }},
    {"zero_rise", [](const std::string& v) { return replaced(v, "\"rise\": 0.17", "\"rise\": 0"); }},
    {"a_trillion_stairs", [](const std::string& v) { return replaced(v, "\"count\": 10", "\"count\": 1e12"); }},
    {"fractional_stair_count", [](const std::string& v) { return replaced(v, "\"count\": 10", "\"count\": 2.5"); }},
    {"number_out_of_range", [](const std::string& v) { return replaced(v, "\"length\": 2.5", "\"length\": 1e400"); }},
    {"nan_literal", [](const std::string& v) { return replaced(v, "\"length\": 2.5", "\"length\": NaN"); }},
    {"two_million_treads", [](const std::string&) {
       return "{\"segments\": [" + repeated("{\"type\": \"stairs\", \"rise\": 0.1, \"run\": 0.3, \"count\": 10000}, ", 199) +
              "{\"type\": \"flat\", \"length\": 1}]}"; }},
    {"segments_not_an_array", [](const std::string&) { return std::string("{\"segments\": {\"type\": \"flat\"}}"); }},
    {"top_level_array", [](const std::string&) { return std::string("[{\"type\": \"flat\", \"length\": 1}]"); }},
    {"trailing_garbage", [](const std::string& v) { return v + "}}garbage"; }},
    {"seventeen_megabytes", [](const std::string& v) { return v + std::string(17u << 20, ' '); }, false},
    {"empty_file", [](const std::string&) { return std::string(); }, false},
};

class BadScene : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadScene, IsRejectedWithFileAndLine) {
  const ScratchDir dir("scene");
  const auto file = dir / "scene.json";
  write_text(file, GetParam().make(kValidScene));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("walk --scene " + quoted(file) + " --steps 2 --out " + quoted(out));
  expect_rejected(result, file, GetParam().names_a_line, out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(kBadScenes), bad_file_name);

TEST(ValidScene, TheCorpusBaseWalks) {
  const ScratchDir dir("scene_ok");
  const auto file = dir / "scene.json";
  write_text(file, kValidScene);
  const auto out = dir / "out";
  const auto result = run_cli_bounded("walk --scene " + quoted(file) + " --steps 2 --out " + quoted(out));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_GE(file_count(out), 5);
}

}  // namespace
}  // namespace fuzzygait::testing
