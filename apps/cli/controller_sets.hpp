#pragma once
// `--controllers NAME`: a folder holding a set, or one of the shipped sets by name.
#include <filesystem>
#include <string>

#include "cli_errors.hpp"
#include "fuzzygait/gait/controller_set.hpp"

namespace fuzzygait::cli {

inline gait::ControllerSet controllers_from(const std::string& name) {
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec)) {
    auto set = gait::ControllerSet::load(name);
    if (!set) throw InputError(set.errors());
    return std::move(set).value();
  }
  if (gait::ControllerSet::is_builtin(name)) {
    auto set = gait::ControllerSet::load_builtin(name);
    if (!set) throw InputError(set.errors());
    return std::move(set).value();
  }
  throw UsageError("--controllers " + name + ": no such folder (or built-in set: default, light, heavy)");
}

}  // namespace fuzzygait::cli
