#pragma once
// A fresh folder per test under the system's temporary folder, removed afterwards, so tests that write
// files never see each other's outputs (ctest runs them in parallel).
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "support/run_cli.hpp"

namespace fuzzygait::testing {

class ScratchDir {
 public:
  explicit ScratchDir(std::string_view tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("fuzzygait_hardening_" + std::string(tag) + "_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(std::string_view name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// Files under `folder` (recursively); 0 when it does not exist.
inline int file_count(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) return 0;
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder, ec))
    if (entry.is_regular_file()) ++count;
  return count;
}

// Single quotes for the shell; paths under the temporary folder contain no quote.
inline std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

// The real command line, bounded in time so that a hang fails the test instead of stalling the suite.
inline CommandResult run_cli_bounded(const std::string& arguments, int seconds = 120) {
  return run_command("timeout " + std::to_string(seconds) + " " + cli_path() + " " + arguments);
}

// True when stderr shows a sanitizer report or a crash rather than the program's own message: under
// AddressSanitizer a crash exits 1, the same status as a rejected file.
inline bool looks_like_a_crash(const CommandResult& result) {
  for (const char* sign : {"Sanitizer", "runtime error:", "Segmentation fault", "terminate called", "Aborted"})
    if (result.err.find(sign) != std::string::npos) return true;
  return result.exit_code >= 124;
}

}  // namespace fuzzygait::testing
