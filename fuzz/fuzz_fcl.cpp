// Fuzzes the FCL reader. Invariants beyond "no crash, no leak, no undefined behaviour": a failure has at least
// one diagnostic naming the file; an accepted engine that FCL can say is written as FCL that reads back as the
// same engine (the same canonical FLL), and writing that again gives the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/fuzzy/fcl.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace {
using namespace fuzzygait;
using fuzzing::require;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto engine = fuzzy::read_fcl(text, "fuzz.fcl");
  if (!engine) {
    require(!engine.errors().empty(), "a rejected FCL has no diagnostic");
    for (const auto& d : engine.errors()) require(d.file == "fuzz.fcl", "a diagnostic does not name the file");
    return 0;
  }
  const auto fcl = fuzzy::write_fcl(*engine);
  if (!fcl) {
    require(!fcl.errors().empty(), "a refused FCL write has no reason");
    return 0;
  }
  const auto again = fuzzy::read_fcl(*fcl, "written.fcl");
  if (!again) {
    std::fprintf(stderr, "%s\n---\n%s", fcl->c_str(), to_string(again.errors()).c_str());
    fuzzing::finding("the FCL written for an accepted engine does not read back");
  }
  require(fuzzy::write_fll(*again) == fuzzy::write_fll(*engine), "written FCL reads back as another engine");
  const auto twice = fuzzy::write_fcl(*again);
  require(twice.ok() && *twice == *fcl, "written FCL is not a fixed point of read and write");
  return 0;
}
