#pragma once
// What every fuzz target shares: a broken invariant is a finding, reported and aborted on so that
// libFuzzer saves the input that caused it.
#include <cstdio>
#include <cstdlib>

namespace fuzzygait::fuzzing {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

inline void require(bool condition, const char* what) {
  if (!condition) finding(what);
}

}  // namespace fuzzygait::fuzzing
