#pragma once
// body.json: the segment lengths and heel offset a walk used (every SegmentLengths member, in metres,
// named with its unit), plus the derived leg and foot lengths for readers' convenience.
#include <filesystem>
#include <string>
#include <string_view>

#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::motion {

std::string format_body_json(const body::SegmentLengths& body);
std::string write_body_json(const std::filesystem::path& path, const body::SegmentLengths& body);

// Every member must be present and a number in the body layer's plausible range (body::check_segments);
// derived keys are ignored. Each problem names file:line:column of the key's value.
Result<body::SegmentLengths> parse_body_json(std::string_view text, const std::string& file_name);
Result<body::SegmentLengths> read_body_json(const std::filesystem::path& path);

}  // namespace fuzzygait::motion
