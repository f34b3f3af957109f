#pragma once
// Paths the tests need: the shared data beside the checkout, the source tree, the built command line.
#include <filesystem>
#include <string>

namespace fuzzygait::testing {

inline std::filesystem::path shared_dir() { return FUZZYGAIT_SHARED_DIR; }
inline std::filesystem::path source_dir() { return FUZZYGAIT_SOURCE_DIR; }
inline std::string cli_path() { return FUZZYGAIT_CLI; }

}  // namespace fuzzygait::testing
