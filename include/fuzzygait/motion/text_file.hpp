#pragma once
// Reads a user's text file whole, with a size bound so a wrong path to a huge file fails cleanly.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::motion {

// 2 GiB: ten million BVH frames of a small skeleton would be larger; we reject those by frame count.
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{2} << 30;

Result<std::string> read_text_file(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
