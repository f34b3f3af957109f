#pragma once
// The controller sets shipped in data/controllers/ (default, light, heavy), compiled into the library so a
// walk needs no data folder. ControllerSet::load_builtin reads them exactly as load reads a folder.
#include <span>
#include <string_view>

namespace fuzzygait::gait {

struct BuiltinFile {
  std::string_view path;  // "<set>/<file>", e.g. "default/hip_swing.fll"
  std::string_view text;
};

std::span<const BuiltinFile> builtin_controller_files();

}  // namespace fuzzygait::gait
