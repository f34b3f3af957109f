#pragma once
// Where each value of a JSON text is, so that problems found after parsing can name a line and column.
// nlohmann::json keeps no positions; this is a second, light pass over text that nlohmann has accepted.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzygait::world::detail {

struct LineColumn {
  std::size_t line = 1;
  std::size_t column = 1;
};

// 1-based line and column (in bytes) of a byte offset; offsets past the end map to the end.
LineColumn line_column(std::string_view text, std::size_t offset);

// Offset of the first bracket that opens a container deeper than max_depth, scanning brackets outside
// strings only (no recursion, so any text is safe, valid JSON or not).
std::optional<std::size_t> find_excess_depth(std::string_view text, int max_depth);

struct ValueLocation {
  std::size_t key = 0;    // offset of the key's opening quote (the value's, for array elements and the root)
  std::size_t value = 0;  // offset of the value's first byte
};

struct JsonLocations {
  // By path: "" for the root, then "segments", "segments[2]", "segments[2].degrees".
  std::map<std::string, ValueLocation> values;
  // Keys that appear twice in one object: the path of the later one and its location.
  std::vector<std::pair<std::string, ValueLocation>> duplicate_keys;

  // The location of `path`, or of its nearest recorded ancestor (the root at worst).
  ValueLocation find(const std::string& path) const;
};

// Precondition: `text` is valid JSON no deeper than the limit (nlohmann accepted it).
JsonLocations locate_json_values(std::string_view text);

// JSON path helpers: "segments" + "[2]", "segments[2]" + ".degrees".
std::string child_path(const std::string& parent, const std::string& key);
std::string element_path(const std::string& parent, std::size_t index);

}  // namespace fuzzygait::world::detail
