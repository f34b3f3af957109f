#pragma once
// Writes a whole file or nothing: the text goes to a temporary file beside the target, which is then
// renamed over it, so an interrupted run never leaves half a result.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace fuzzygait::io {

// Returns an empty string on success, else a message naming the file and the reason.
inline std::string write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) return path.parent_path().string() + ": cannot create folder: " + ec.message();
  auto temporary = path;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return path.string() + ": cannot open for writing";
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      return path.string() + ": write failed (disk full?)";
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return path.string() + ": cannot replace: " + ec.message();
  }
  return {};
}

}  // namespace fuzzygait::io
