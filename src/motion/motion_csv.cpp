#include "fuzzygait/motion/motion_csv.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::array<const char*, 2> kSideNames = {"L", "R"};
constexpr std::array<const char*, 6> kPointNames = {"hip", "knee", "ankle", "heel", "ball", "toe"};
constexpr std::size_t kFirstAngle = 5;
constexpr std::size_t kFirstPoint = kFirstAngle + 8;
constexpr std::size_t kFirstContact = kFirstPoint + 24;
// A row of 39 numbers of 20 characters would be under 1 KiB; anything far longer is not motion.csv.
constexpr std::size_t kMaxLineLength = 16384;
constexpr std::size_t kMaxFrames = 10'000'000;
constexpr std::size_t kMaxReported = 50;

using Row = std::array<double, kMotionCsvColumns>;

std::array<Vec2*, 6> points_of(LegFrame& leg) {
  return {&leg.hip, &leg.knee, &leg.ankle, &leg.heel, &leg.ball, &leg.toe};
}

Row to_row(std::size_t index, const Frame& frame) {
  Row row{};
  row[0] = static_cast<double>(index);
  row[1] = frame.time_s;
  row[2] = frame.root.x;
  row[3] = frame.root.y;
  row[4] = frame.trunk_pitch_deg;
  for (std::size_t side = 0; side < 2; ++side) {
    LegFrame leg = frame.legs[side];
    const std::size_t a = kFirstAngle + 4 * side;
    row[a] = leg.hip_deg;
    row[a + 1] = leg.knee_deg;
    row[a + 2] = leg.ankle_deg;
    row[a + 3] = leg.ball_deg;
    const auto points = points_of(leg);
    for (std::size_t p = 0; p < points.size(); ++p) {
      row[kFirstPoint + 12 * side + 2 * p] = points[p]->x;
      row[kFirstPoint + 12 * side + 2 * p + 1] = points[p]->y;
    }
    row[kFirstContact + side] = leg.contact ? 1.0 : 0.0;
  }
  return row;
}

Frame from_row(const Row& row) {
  Frame frame;
  frame.time_s = row[1];
  frame.root = {row[2], row[3]};
  frame.trunk_pitch_deg = row[4];
  for (std::size_t side = 0; side < 2; ++side) {
    LegFrame& leg = frame.legs[side];
    const std::size_t a = kFirstAngle + 4 * side;
    leg.hip_deg = row[a];
    leg.knee_deg = row[a + 1];
    leg.ankle_deg = row[a + 2];
    leg.ball_deg = row[a + 3];
    const auto points = points_of(leg);
    for (std::size_t p = 0; p < points.size(); ++p) {
      *points[p] = {row[kFirstPoint + 12 * side + 2 * p], row[kFirstPoint + 12 * side + 2 * p + 1]};
    }
    leg.contact = row[kFirstContact + side] != 0.0;
  }
  return frame;
}

// Decimals per column: integers for frame and contacts, 4 for angles, 6 for seconds and metres.
int decimals(std::size_t column) {
  if (column == 0 || column >= kFirstContact) return 0;
  if (column == 4 || (column >= kFirstAngle && column < kFirstPoint)) return 4;
  return 6;
}

void append_number(std::string& out, double value, int digits) {
  if (value == 0.0) value = 0.0;  // no "-0.000000"
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

struct RowReader {
  const std::string& file;
  Diagnostics& errors;

  void report(std::size_t line, std::size_t column, std::string message) {
    if (errors.size() < kMaxReported) errors.push_back({file, line, column, std::move(message)});
  }

  bool read(const detail::TextLine& line, Row& row) {
    const auto fields = detail::split_commas(line.text);
    if (fields.size() != kMotionCsvColumns) {
      report(line.number, 0,
             "expected " + std::to_string(kMotionCsvColumns) + " comma-separated columns, found " +
                 std::to_string(fields.size()));
      return false;
    }
    bool ok = true;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      if (!detail::parse_number(fields[c].text, row[c])) {
        report(line.number, fields[c].column,
               "expected a number in column " + std::to_string(c + 1) + ", found '" +
                   std::string(fields[c].text.substr(0, 40)) + "'");
        ok = false;
      }
    }
    for (std::size_t side = 0; ok && side < 2; ++side) {
      const double contact = row[kFirstContact + side];
      if (contact != 0.0 && contact != 1.0) {
        report(line.number, fields[kFirstContact + side].column, "expected a contact flag 0 or 1");
        ok = false;
      }
    }
    return ok;
  }
};

}  // namespace

std::string motion_csv_header() {
  std::string header = "frame,time_s,root_x,root_y,trunk_pitch_deg";
  // append() rather than operator+ chains: GCC 12 warns falsely (-Wrestrict) on the latter.
  for (const char* side : kSideNames) {
    for (const char* joint : {"hip", "knee", "ankle", "ball"}) {
      header.append(",").append(side).append("_").append(joint).append("_deg");
    }
  }
  for (const char* side : kSideNames) {
    for (const char* point : kPointNames) {
      for (const char* axis : {"_x", "_y"})
        header.append(",").append(side).append("_").append(point).append(axis);
    }
  }
  return header.append(",L_contact,R_contact");
}

std::string format_motion_csv(const Clip& clip) {
  std::string out = motion_csv_header() + "\n";
  out.reserve(out.size() + clip.frames.size() * 400);
  for (std::size_t i = 0; i < clip.frames.size(); ++i) {
    const Row row = to_row(i, clip.frames[i]);
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) out += ',';
      append_number(out, row[c], decimals(c));
    }
    out += '\n';
  }
  return out;
}

std::string write_motion_csv(const std::filesystem::path& path, const Clip& clip) {
  return io::write_file_atomically(path, format_motion_csv(clip));
}

Result<Clip> parse_motion_csv(std::string_view text, const std::string& file_name) {
  Diagnostics errors;
  const auto lines = detail::split_lines(text);
  if (lines.empty())
    return Diagnostics{{file_name, 1, 1, "expected the motion.csv header, found an empty file"}};
  if (auto problem = detail::header_problem(lines.front(), file_name, motion_csv_header(), "motion.csv"))
    return Diagnostics{*problem};
  if (lines.size() > kMaxFrames + 1) {
    return Diagnostics{{file_name, 0, 0, "too many rows (at most 10000000 frames expected)"}};
  }
  Clip clip;
  clip.frames.reserve(lines.size() - 1);
  RowReader reader{file_name, errors};
  Row row{};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& line = lines[i];
    if (line.text.empty() && i + 1 == lines.size()) break;
    if (line.text.size() > kMaxLineLength) {
      reader.report(line.number, 0, "line too long (at most 16384 characters expected)");
      continue;
    }
    if (!reader.read(line, row)) continue;
    if (!clip.frames.empty() && !(row[1] > clip.frames.back().time_s)) {
      reader.report(line.number, 0, "expected time_s to increase from row to row");
    }
    clip.frames.push_back(from_row(row));
  }
  if (clip.frames.empty() && errors.empty())
    errors.push_back({file_name, 2, 0, "expected at least one frame row"});
  if (!errors.empty()) return errors;
  if (clip.frames.size() >= 2) {
    const double span_s = clip.frames.back().time_s - clip.frames.front().time_s;
    clip.fps = static_cast<double>(clip.frames.size() - 1) / span_s;
  }
  return clip;
}

Result<Clip> read_motion_csv(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_motion_csv(*text, path.string());
}

}  // namespace fuzzygait::motion
