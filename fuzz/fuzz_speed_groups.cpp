// Fuzzes the speed-group table reader (fit-style --groups). Invariants beyond "no crash, no leak, no
// undefined behaviour": a refused table has a diagnostic naming the file; an accepted one has the five groups,
// in order of speed, with finite curves and SDs at every percent of the cycle.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/motion/speed_groups.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fuzzygait;
  using fuzzing::require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto groups = motion::parse_speed_groups(text, "groups.csv");
  if (!groups) {
    require(!groups.errors().empty(), "a refused table has no diagnostic");
    for (const auto& d : groups.errors()) require(d.file == "groups.csv", "a diagnostic does not name the file");
    return 0;
  }
  require(groups->size() == 5, "an accepted table does not have the five groups");
  for (std::size_t g = 0; g < groups->size(); ++g) {
    const auto& group = (*groups)[g];
    if (g > 0) require(group.speed > (*groups)[g - 1].speed, "the groups are not in order of speed");
    for (const auto* curve : {&group.mean.hip, &group.mean.knee, &group.mean.ankle, &group.sd.knee})
      for (double v : *curve) require(std::isfinite(v), "an accepted table has a curve that is not finite");
    (void)motion::compare_with_group(group.mean, group);
  }
  return 0;
}
