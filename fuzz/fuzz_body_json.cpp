// Fuzzes the body.json reader (segment lengths, widths and arms). Invariants: a failure has at least one
// diagnostic naming the file; an accepted body passes the body layer's checks, makes a 3D skeleton of
// finite offsets, and writes a body.json that reads back to the same body.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/skeleton3d.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fuzzygait;
  using fuzzing::require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto body = motion::parse_body_json(text, "fuzz.json");
  if (!body) {
    require(!body.errors().empty(), "a rejected body has no diagnostic");
    for (const auto& d : body.errors()) require(d.file == "fuzz.json", "a diagnostic does not name the file");
    return 0;
  }
  require(body::check_segments(*body).empty(), "an accepted body fails the body layer's checks");
  const auto skeleton = motion::skeleton_layout(*body);
  for (const auto& joint : skeleton.joints) {
    require(std::isfinite(joint.offset_m.x) && std::isfinite(joint.offset_m.y) && std::isfinite(joint.offset_m.z),
            "a skeleton offset is not finite");
  }
  const auto again = motion::parse_body_json(motion::format_body_json(*body), "again.json");
  require(again.ok(), "a written body.json does not read back");
  const auto upper = body::upper_body_of(*body), upper_again = body::upper_body_of(*again);
  require(upper.shoulder_width_m == upper_again.shoulder_width_m && again->thigh_m == body->thigh_m,
          "a body.json read back is another body");
  return 0;
}
