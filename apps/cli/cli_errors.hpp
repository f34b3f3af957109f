#pragma once
// The command line's two kinds of failure, each with its exit status:
// a nonsense argument exits 2, a file that cannot be used exits 1. Commands throw; main() prints and exits.
#include <stdexcept>
#include <string>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::cli {

constexpr int kExitInputError = 1;
constexpr int kExitUsageError = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
  explicit InputError(const Diagnostics& diagnostics) : std::runtime_error(to_string(diagnostics)) {}
};

}  // namespace fuzzygait::cli
