#pragma once
// One malformed file of a corpus and what its rejection must look like through the real command line:
// exit status 1, a message that starts with the file's name (and a line where the problem has one), no
// sanitizer report or crash, a message of reasonable size, and no output file left behind.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "hardening/scratch_dir.hpp"

namespace fuzzygait::testing {

struct BadFile {
  const char* name;                           // the test's name
  std::string (*make)(const std::string& valid);  // the malformed text, from a valid file of the format
  bool names_a_line = true;                   // false: a whole-file problem ("file: ...") is enough
};

inline void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.name; }

inline std::string bad_file_name(const ::testing::TestParamInfo<BadFile>& info) { return info.param.name; }

// Bytes from a fixed linear congruential sequence: binary junk, NUL bytes included, the same every run.
inline std::string binary_junk(std::size_t size, std::uint32_t seed) {
  std::string bytes(size, '\0');
  for (auto& byte : bytes) {
    seed = seed * 1664525u + 1013904223u;
    byte = static_cast<char>(seed >> 24);
  }
  return bytes;
}

// `text` with the first `from` replaced by `to`; fails the test when `from` is absent, so a corpus
// entry never silently stops being malformed when the valid file changes.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the valid file no longer contains `" << from << "`";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

inline std::string repeated(const std::string& piece, std::size_t times) {
  std::string text;
  text.reserve(piece.size() * times);
  for (std::size_t i = 0; i < times; ++i) text += piece;
  return text;
}

inline void expect_rejected(const CommandResult& result, const std::filesystem::path& file, bool names_a_line,
                            const std::filesystem::path& out_dir) {
  const std::string shown = result.err.substr(0, 2000);
  EXPECT_FALSE(looks_like_a_crash(result)) << "exit " << result.exit_code << "\n" << shown;
  EXPECT_EQ(result.exit_code, 1) << shown;
  const std::string name = file.string();
  EXPECT_EQ(result.err.rfind(name, 0), 0u) << "the message does not start with the file's name:\n" << shown;
  if (names_a_line) {
    const bool line_follows = result.err.size() > name.size() + 1 && result.err[name.size()] == ':' &&
                              std::isdigit(static_cast<unsigned char>(result.err[name.size() + 1]));
    EXPECT_TRUE(line_follows) << "the message does not name a line:\n" << shown;
  }
  EXPECT_LT(result.err.size(), 100000u) << "a message of " << result.err.size() << " bytes";
  EXPECT_EQ(file_count(out_dir), 0) << "an output file was left behind in " << out_dir;
}

}  // namespace fuzzygait::testing
