// A walk's folder with one malformed file (motion.csv, terrain.csv, body.json) through
// `fuzzygait plot curves DIR --out FILE.png`, and malformed FLD datasets through `fuzzygait fuzzy eval
// --data`: every one rejected with a message naming the file and the line, nothing written.
#include <gtest/gtest.h>

#include <string>

#include "hardening/bad_file.hpp"

namespace fuzzygait::testing {
namespace {

// Line `line` (0 = the header) with its comma-separated field `field` replaced by `value`.
std::string with_field(const std::string& text, std::size_t line, std::size_t field, const std::string& value) {
  std::size_t begin = 0;
  for (std::size_t i = 0; i < line; ++i) begin = text.find('\n', begin) + 1;
  for (std::size_t i = 0; i < field; ++i) begin = text.find(',', begin) + 1;
  const std::size_t end = text.find_first_of(",\n", begin);
  return text.substr(0, begin) + value + text.substr(end);
}

std::string without_tail_of_line(const std::string& text, std::size_t line) {
  std::size_t begin = 0;
  for (std::size_t i = 0; i < line; ++i) begin = text.find('\n', begin) + 1;
  return text.substr(0, begin + (text.find('\n', begin) - begin) / 2);
}

struct BadWalkFile {
  const char* file;  // which file of the folder is broken
  BadFile bad;
};

void PrintTo(const BadWalkFile& bad, std::ostream* out) { *out << bad.file << ": " << bad.bad.name; }

std::string walk_file_name(const ::testing::TestParamInfo<BadWalkFile>& info) {
  std::string name = info.param.file;
  for (auto& c : name)
    if (c == '.') c = '_';
  return name + "_" + info.param.bad.name;
}

const BadWalkFile kBadWalkFiles[] = {
    {"motion.csv", {"header_renamed", [](const std::string& v) { return replaced(v, "root_x", "rootx"); }}},
    {"motion.csv", {"row_cut_short", [](const std::string& v) { return without_tail_of_line(v, 3); }}},
    {"motion.csv", {"extra_column", [](const std::string& v) { return with_field(v, 2, 38, "0,1"); }}},
    {"motion.csv", {"word_for_a_number", [](const std::string& v) { return with_field(v, 2, 3, "high"); }}},
    {"motion.csv", {"nan_position", [](const std::string& v) { return with_field(v, 2, 14, "nan"); }}},
    {"motion.csv", {"number_out_of_range", [](const std::string& v) { return with_field(v, 2, 3, "1e999"); }}},
    {"motion.csv", {"contact_of_2", [](const std::string& v) { return with_field(v, 2, 38, "2"); }}},
    {"motion.csv", {"megabyte_field", [](const std::string& v) { return with_field(v, 2, 5, std::string(3 << 20, '7')); }}},
    {"motion.csv", {"binary_junk", [](const std::string&) { return binary_junk(4096, 7); }}},
    {"motion.csv", {"empty_file", [](const std::string&) { return std::string(); }, false}},
    {"terrain.csv", {"word_for_a_number", [](const std::string& v) { return with_field(v, 2, 1, "flat"); }}},
    {"terrain.csv", {"x_decreasing", [](const std::string& v) { return with_field(v, 2, 0, "-100"); }}},
    {"terrain.csv", {"empty_field", [](const std::string& v) { return with_field(v, 2, 0, "") + "1\n"; }}},
    {"terrain.csv", {"binary_junk", [](const std::string&) { return binary_junk(4096, 8); }}},
    {"body.json", {"number_out_of_range", [](const std::string& v) {
                     return replaced(v, "\"shank_m\": 0.4305", "\"shank_m\": 1e999"); }}},
    {"body.json", {"nested_100000_deep", [](const std::string&) {
                     return std::string(100000, '[') + std::string(100000, ']'); }}},
    {"body.json", {"negative_thigh", [](const std::string& v) { return replaced(v, "\"thigh_m\": 0.", "\"thigh_m\": -0."); }}},
    {"body.json", {"string_for_a_number", [](const std::string& v) {
                     return replaced(v, "\"shank_m\": 0.4305", "\"shank_m\": \"0.4305\""); }}},
    {"body.json", {"binary_junk", [](const std::string&) { return binary_junk(4096, 9); }}},
};

class BadWalkFolder : public ::testing::TestWithParam<BadWalkFile> {
 protected:
  // One real walk, made once; each test copies it and breaks one file.
  static void SetUpTestSuite() {
    folder_ = new ScratchDir("walk_base");
    const auto result = run_cli_bounded("walk --steps 4 --out " + quoted(folder_->path()));
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static ScratchDir* folder_;
};
ScratchDir* BadWalkFolder::folder_ = nullptr;

TEST_P(BadWalkFolder, IsRejectedWithFileAndLine) {
  const ScratchDir dir("walk_folder");
  const auto walk = dir / "walk";
  std::filesystem::copy(folder_->path(), walk);
  const auto file = walk / GetParam().file;
  write_text(file, GetParam().bad.make(read_text(file)));
  const auto out = dir / "out";
  const auto result = run_cli_bounded("plot curves " + quoted(walk) + " --out " + quoted(out / "curves.png"));
  expect_rejected(result, file, GetParam().bad.names_a_line, out);
}

TEST_F(BadWalkFolder, TheUnbrokenFolderPlots) {
  const ScratchDir dir("walk_folder_ok");
  const auto result = run_cli_bounded("plot curves " + quoted(folder_->path()) + " --out " + quoted(dir / "c.png"));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(file_count(dir.path()), 1);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadWalkFolder, ::testing::ValuesIn(kBadWalkFiles), walk_file_name);

// sinc's training data: a header of names, then rows of numbers.
std::string valid_fld() { return read_text(source_dir() / "data/learn/sinc_training.fld"); }

const BadFile kBadFld[] = {
    {"short_row", [](const std::string& v) { return replaced(v, "-10 -8 -0.00672", "-10 -0.00672"); }},
    {"word_for_a_number", [](const std::string& v) { return replaced(v, "-10 -8 -0.00672", "-10 eight -0.00672"); }},
    {"number_out_of_range", [](const std::string& v) { return replaced(v, "-10 -8 -0.00672", "-10 -8e999 -0.00672"); }},
    {"binary_junk", [](const std::string&) { return binary_junk(4096, 10); }},
    {"empty_file", [](const std::string&) { return std::string(); }, false},
};

class BadFld : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadFld, IsRejectedWithFileAndLine) {
  const ScratchDir dir("fld");
  const auto file = dir / "data.fld";
  write_text(file, GetParam().make(valid_fld()));
  const auto out = dir / "out";
  const auto fll = source_dir() / "data/learn/sinc.fll";
  const auto result =
      run_cli_bounded("fuzzy eval " + quoted(fll) + " --data " + quoted(file) + " -o " + quoted(out / "values.fld"));
  expect_rejected(result, file, GetParam().names_a_line, out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFld, ::testing::ValuesIn(kBadFld), bad_file_name);

}  // namespace
}  // namespace fuzzygait::testing
