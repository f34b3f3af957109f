#pragma once
// A controller file's whole text, or the diagnostic naming it: what read_fll_file and read_controller_file share.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::fuzzy {

inline Result<std::string> read_file_text(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Diagnostics{{path.string(), 0, 0, "cannot read: not a file (or it does not exist)"}};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Diagnostics{{path.string(), 0, 0, "cannot open for reading"}};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fuzzygait::fuzzy
