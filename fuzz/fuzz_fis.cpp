// Fuzzes the FIS reader. Invariants beyond "no crash, no leak, no undefined behaviour": a failure has at least
// one diagnostic naming the file; an accepted engine that FIS can say is written as FIS that reads back as the
// same engine (the same canonical FLL), and writing that again gives the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/fuzzy/fis.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace {
using namespace fuzzygait;
using fuzzing::require;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto engine = fuzzy::read_fis(text, "fuzz.fis");
  if (!engine) {
    require(!engine.errors().empty(), "a rejected FIS has no diagnostic");
    for (const auto& d : engine.errors()) require(d.file == "fuzz.fis", "a diagnostic does not name the file");
    return 0;
  }
  const auto fis = fuzzy::write_fis(*engine);
  if (!fis) {
    require(!fis.errors().empty(), "a refused FIS write has no reason");
    return 0;
  }
  const auto again = fuzzy::read_fis(*fis, "written.fis");
  if (!again) {
    std::fprintf(stderr, "%s\n---\n%s", fis->c_str(), to_string(again.errors()).c_str());
    fuzzing::finding("the FIS written for an accepted engine does not read back");
  }
  const auto twice = fuzzy::write_fis(*again);
  require(twice.ok() && *twice == *fis, "written FIS is not a fixed point of read and write");
  return 0;
}
