#pragma once
// motion.csv (DESIGN.md, "Files a walk writes"): one header line, one row per frame. Positions are
// written with 6 decimals (metres: 0.5 um rounding), angles with 4, so a clip read back matches the
// written one to well under 0.01 mm.
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/motion/clip.hpp"

namespace fuzzygait::motion {

// The header line without its line break: frame,time_s,root_x,... ,L_contact,R_contact.
std::string motion_csv_header();
constexpr std::size_t kMotionCsvColumns = 39;

std::string format_motion_csv(const Clip& clip);
// Empty on success, else a message naming the file and the reason.
std::string write_motion_csv(const std::filesystem::path& path, const Clip& clip);

// Every malformed row is reported (file:line:column and what was expected). The clip's fps is taken
// from the time column; its body is left at the defaults (body.json carries the measurements).
Result<Clip> parse_motion_csv(std::string_view text, const std::string& file_name);
Result<Clip> read_motion_csv(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
