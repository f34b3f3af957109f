#include "fuzzygait/motion/motion3d_csv.hpp"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/text_file.hpp"
#include "text_fields.hpp"

namespace fuzzygait::motion {
namespace {

constexpr std::array<const char*, kBodyPoints3d> kNames = {
    "pelvis", "L_hip",   "L_knee",     "L_ankle",  "L_heel",   "L_ball",     "L_toe",    "R_hip",
    "R_knee", "R_ankle", "R_heel",     "R_ball",   "R_toe",    "chest",      "neck",     "head",
    "L_shoulder", "L_elbow", "L_wrist", "R_shoulder", "R_elbow", "R_wrist"};

}  // namespace

std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& s, const SkeletonWorld& world) noexcept {
  const SkeletonIndices& ids = s.ids;
  const auto at = [&world](int j) { return world.position[static_cast<std::size_t>(j)]; };
  const auto turned = [&world](int j, Vec3 v) { return rotate(world.rotation[static_cast<std::size_t>(j)], v); };
  const auto end_of = [&](int j) { return at(j) + turned(j, s.joints[static_cast<std::size_t>(j)].end_site_m); };
  std::array<Vec3, kBodyPoints3d> p{};
  p[0] = at(ids.hips);
  for (int side = 0; side < 2; ++side) {
    const std::size_t b = 1 + 6 * static_cast<std::size_t>(side);
    p[b] = at(ids.up_leg[side]);
    p[b + 1] = at(ids.leg[side]);
    p[b + 2] = at(ids.foot[side]);
    p[b + 3] = at(ids.foot[side]) + turned(ids.foot[side], s.heel_from_foot_m);
    p[b + 4] = at(ids.toe[side]);
    p[b + 5] = end_of(ids.toe[side]);
  }
  p[13] = (at(ids.spine) + at(ids.neck)) * 0.5;
  p[14] = at(ids.neck);
  p[15] = (at(ids.head) + end_of(ids.head)) * 0.5;
  for (int side = 0; side < 2; ++side) {
    const std::size_t b = 16 + 3 * static_cast<std::size_t>(side);
    p[b] = at(ids.arm[side]);
    p[b + 1] = at(ids.fore_arm[side]);
    p[b + 2] = at(ids.hand[side]);
  }
  return p;
}

namespace {

void append_number(std::string& out, double value, int decimals) {
  char buffer[48];
  const int n = std::snprintf(buffer, sizeof buffer, ",%.*f", decimals, value == 0.0 ? 0.0 : value);
  if (n > 0) out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

const std::array<const char*, kBodyPoints3d>& body_point_names_3d() {
  return kNames;
}

std::array<Vec3, kBodyPoints3d> body_points_3d(const AnimatedSkeleton& skeleton, std::size_t frame) {
  SkeletonWorld world;
  skeleton_world(skeleton, skeleton_pose(skeleton, frame), world);
  return body_points_3d(skeleton, world);
}

std::string motion3d_csv_header() {
  std::string out = "frame,time_s";
  for (const char* name : kNames)
    for (const char* axis : {"_x", "_y", "_z"}) out.append(",").append(name).append(axis);
  return out + ",L_contact,R_contact";
}

std::string format_motion3d_csv(const Clip& clip) {
  return format_motion3d_csv(clip, build_animated_skeleton(clip));
}

std::string format_motion3d_csv(const Clip& clip, const AnimatedSkeleton& skeleton) {
  assert(skeleton.frame_count() == clip.frames.size());
  std::string out = motion3d_csv_header() + "\n";
  out.reserve(out.size() + clip.frames.size() * (kBodyPoints3d * 3 * 11 + 32));
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    out += std::to_string(f);
    append_number(out, clip.frames[f].time_s, 6);
    for (const Vec3& p : body_points_3d(skeleton, f)) {
      append_number(out, p.x, 6);
      append_number(out, p.y, 6);
      append_number(out, p.z, 6);
    }
    for (const LegFrame& leg : clip.frames[f].legs) out += leg.contact ? ",1" : ",0";
    out += '\n';
  }
  return out;
}

Motion3d motion3d_of(const Clip& clip, const AnimatedSkeleton& skeleton) {
  assert(skeleton.frame_count() == clip.frames.size());
  Motion3d motion;
  motion.time_s.reserve(clip.frames.size());
  motion.points.reserve(clip.frames.size());
  motion.contacts.reserve(clip.frames.size());
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    motion.time_s.push_back(clip.frames[f].time_s);
    motion.points.push_back(body_points_3d(skeleton, f));
    motion.contacts.push_back({clip.frames[f].legs[kLeft].contact, clip.frames[f].legs[kRight].contact});
  }
  return motion;
}

std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip) {
  return io::write_file_atomically(path, format_motion3d_csv(clip));
}

std::string write_motion3d_csv(const std::filesystem::path& path, const Clip& clip, const AnimatedSkeleton& skeleton) {
  return io::write_file_atomically(path, format_motion3d_csv(clip, skeleton));
}

namespace {

constexpr std::size_t kFirstPoint = 2;
constexpr std::size_t kFirstContact = kFirstPoint + 3 * kBodyPoints3d;
constexpr std::size_t kColumns = kFirstContact + 2;
// Further than any walk goes, and far inside where 6 decimals stop being micrometres.
constexpr double kMaxCoordinateM = 1e6;
// A row of 70 numbers of 20 characters is under 1.5 KiB; anything far longer is not motion3d.csv.
constexpr std::size_t kMaxLineLength = 16384;
constexpr std::size_t kMaxFrames = 10'000'000;
constexpr std::size_t kMaxReported = 50;

struct Motion3dRowReader {
  const std::string& file;
  const std::vector<detail::TextField>& names;  // the header's columns
  Diagnostics& errors;

  void report(std::size_t line, std::size_t column, std::string message) {
    if (errors.size() < kMaxReported) errors.push_back({file, line, column, std::move(message)});
  }

  std::string found(const detail::TextField& field) const {
    return ", found '" + std::string(field.text.substr(0, 40)) + "'";
  }

  // One row into `motion`, or its problems reported and false.
  bool read(const detail::TextLine& line, std::size_t frame, Motion3d& motion) {
    const auto fields = detail::split_commas(line.text);
    if (fields.size() != kColumns) {
      const std::size_t column = fields.size() < kColumns ? line.text.size() + 1 : fields[kColumns].column;
      report(line.number, column,
             "expected " + std::to_string(kColumns) + " comma-separated columns as in the header, found " +
                 std::to_string(fields.size()));
      return false;
    }
    bool ok = true;
    std::size_t number = 0;
    const auto [end, error] =
        std::from_chars(fields[0].text.data(), fields[0].text.data() + fields[0].text.size(), number);
    if (error != std::errc() || end != fields[0].text.data() + fields[0].text.size() || number != frame) {
      report(line.number, fields[0].column,
             "expected frame number " + std::to_string(frame) + " (0, 1, 2, ... from the first row)" +
                 found(fields[0]));
      ok = false;
    }
    std::array<double, kColumns> row{};
    for (std::size_t c = 1; c < kColumns; ++c) {
      const auto name = [&] { return std::string(names[c].text); };
      if (!detail::parse_number(fields[c].text, row[c])) {
        report(line.number, fields[c].column, "expected a number for " + name() + found(fields[c]));
        ok = false;
      } else if (c >= kFirstPoint && c < kFirstContact && !(std::abs(row[c]) <= kMaxCoordinateM)) {
        report(line.number, fields[c].column,
               "expected " + name() + " within 1e6 m of the origin" + found(fields[c]));
        ok = false;
      } else if (c >= kFirstContact && row[c] != 0.0 && row[c] != 1.0) {
        report(line.number, fields[c].column,
               "expected a contact flag 0 or 1 for " + name() + found(fields[c]));
        ok = false;
      }
    }
    if (ok && !motion.time_s.empty() && !(row[1] > motion.time_s.back())) {
      report(line.number, fields[1].column, "expected time_s to increase from row to row" + found(fields[1]));
      ok = false;
    }
    if (!ok) return false;
    std::array<Vec3, kBodyPoints3d> points{};
    for (std::size_t p = 0; p < kBodyPoints3d; ++p) {
      const std::size_t c = kFirstPoint + 3 * p;
      points[p] = {row[c], row[c + 1], row[c + 2]};
    }
    motion.time_s.push_back(row[1]);
    motion.points.push_back(points);
    motion.contacts.push_back({row[kFirstContact] == 1.0, row[kFirstContact + 1] == 1.0});
    return true;
  }
};

// The header's problem, if it is not motion3d_csv_header() exactly.
std::optional<Diagnostic> motion3d_header_problem(const detail::TextLine& line, const std::string& file,
                                                  const std::string& header) {
  if (line.text == header) return std::nullopt;
  if (auto problem = detail::header_problem(line, file, header, "motion3d.csv")) return problem;
  // The same column names, but spaces around them.
  std::size_t at = 0;
  while (at < line.text.size() && at < header.size() && line.text[at] == header[at]) ++at;
  return Diagnostic{file, line.number, at + 1, "expected the header exactly as written, without spaces"};
}

}  // namespace

Result<Motion3d> parse_motion3d_csv(std::string_view text, std::string_view file_name) {
  const std::string file(file_name);
  std::size_t start = 0;
  detail::TextLine line;
  if (!detail::next_line(text, start, line))
    return Diagnostics{{file, 1, 1, "expected the motion3d.csv header, found an empty file"}};
  const std::string header = motion3d_csv_header();
  if (auto problem = motion3d_header_problem(line, file, header)) return Diagnostics{*problem};
  const auto names = detail::split_commas(header);
  Diagnostics errors;
  Motion3dRowReader reader{file, names, errors};
  Motion3d motion;
  std::size_t rows = 0;
  while (detail::next_line(text, start, line)) {
    if (line.text.empty() && start >= text.size()) break;  // a blank last line
    if (rows == kMaxFrames) {
      reader.report(line.number, 1, "too many rows (at most 10000000 frames expected)");
      return errors;
    }
    const std::size_t frame = rows++;
    if (line.text.size() > kMaxLineLength) {
      reader.report(line.number, kMaxLineLength + 1, "line too long (at most 16384 characters expected)");
      continue;
    }
    reader.read(line, frame, motion);
  }
  if (rows == 0) errors.push_back({file, 2, 1, "expected at least one frame row after the header"});
  if (!errors.empty()) return errors;
  return motion;
}

Result<Motion3d> read_motion3d_csv(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.errors();
  return parse_motion3d_csv(*text, path.string());
}

}  // namespace fuzzygait::motion
