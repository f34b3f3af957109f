// Fuzzes the motion3d.csv reader. Invariants beyond "no crash, no leak, no undefined behaviour": a refused
// file has diagnostics naming the file, a line and a column; an accepted one has at least one frame, as many
// times, point sets and contact pairs, time increasing, every coordinate finite within 1e6 m, and written
// again with every digit it reads back to the same values.
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"

namespace {

void append_shortest(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  fuzzygait::fuzzing::require(error == std::errc(), "a read value cannot be written");
  out.append(",").append(buffer.data(), end);
}

std::string format_again(const fuzzygait::motion::Motion3d& motion) {
  std::string out = fuzzygait::motion::motion3d_csv_header() + "\n";
  for (std::size_t f = 0; f < motion.time_s.size(); ++f) {
    out += std::to_string(f);
    append_shortest(out, motion.time_s[f]);
    for (const auto& p : motion.points[f]) {
      append_shortest(out, p.x);
      append_shortest(out, p.y);
      append_shortest(out, p.z);
    }
    out += motion.contacts[f][0] ? ",1" : ",0";
    out += motion.contacts[f][1] ? ",1\n" : ",0\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fuzzygait;
  using fuzzing::require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto motion = motion::parse_motion3d_csv(text, "fuzz.csv");
  if (!motion) {
    require(!motion.errors().empty(), "a rejected file has no diagnostic");
    for (const auto& d : motion.errors()) {
      require(d.file == "fuzz.csv", "a diagnostic does not name the file");
      require(d.line > 0 && d.column > 0, "a diagnostic does not name a line and column");
    }
    return 0;
  }
  const std::size_t frames = motion->time_s.size();
  require(frames > 0, "an accepted file has no frame");
  require(motion->points.size() == frames && motion->contacts.size() == frames,
          "an accepted file's times, points and contacts differ in count");
  for (std::size_t f = 0; f < frames; ++f) {
    require(std::isfinite(motion->time_s[f]), "a time is not finite");
    if (f > 0) require(motion->time_s[f] > motion->time_s[f - 1], "time does not increase");
    for (const auto& p : motion->points[f]) {
      for (const double v : {p.x, p.y, p.z})
        require(std::isfinite(v) && std::abs(v) <= 1e6, "a coordinate is not finite within 1e6 m");
    }
  }
  const auto again = motion::parse_motion3d_csv(format_again(*motion), "again.csv");
  require(again.ok(), "a motion3d.csv written again does not read back");
  require(again->time_s == motion->time_s && again->contacts == motion->contacts,
          "a motion3d.csv read back has other times or contacts");
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t p = 0; p < motion::kBodyPoints3d; ++p) {
      const auto a = motion->points[f][p], b = again->points[f][p];
      require(a.x == b.x && a.y == b.y && a.z == b.z, "a motion3d.csv read back has other points");
    }
  }
  return 0;
}
