#include "json_locations.hpp"

#include "fuzzygait/text_position.hpp"

#include <set>

namespace fuzzygait::world::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Offset just past the string whose opening quote is at `start` (or the end of an unterminated one).
std::size_t skip_string(std::string_view text, std::size_t start) {
  std::size_t i = start + 1;
  while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
  return i < text.size() ? i + 1 : text.size();
}

// The key's text with the common escapes decoded (\uXXXX kept as written: such a key only loses its
// position, the diagnostics then point at the enclosing object).
std::string decode_key(std::string_view raw) {
  std::string key;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '\\' || i + 1 == raw.size()) {
      key += raw[i];
      continue;
    }
    const char c = raw[++i];
    switch (c) {
      case 'n':
        key += '\n';
        break;
      case 't':
        key += '\t';
        break;
      case 'r':
        key += '\r';
        break;
      case 'b':
        key += '\b';
        break;
      case 'f':
        key += '\f';
        break;
      case 'u':
        key += "\\u";
        break;
      default:
        key += c;
        break;
    }
  }
  return key;
}

class Locator {
 public:
  explicit Locator(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a UTF-8 byte order mark, which nlohmann skips
  }

  JsonLocations run() {
    skip_space();
    value("", {pos_, pos_});
    return std::move(result_);
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  }

  void value(const std::string& path, ValueLocation where) {
    result_.values.emplace(path, where);
    if (pos_ >= text_.size()) return;
    if (text_[pos_] == '{') return object(path);
    if (text_[pos_] == '[') return array(path);
    if (text_[pos_] == '"') {
      pos_ = skip_string(text_, pos_);
      return;
    }
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != ',' && text_[pos_] != ']' &&
           text_[pos_] != '}') {
      ++pos_;
    }
  }

  void object(const std::string& path) {
    ++pos_;
    std::set<std::string> seen;
    for (skip_space(); pos_ < text_.size() && text_[pos_] != '}'; skip_space()) {
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      const std::size_t key_start = pos_;
      pos_ = skip_string(text_, pos_);
      const std::string key = decode_key(text_.substr(key_start + 1, pos_ - key_start - 2));
      skip_space();
      ++pos_;  // the colon
      skip_space();
      const std::string child = child_path(path, key);
      const ValueLocation where{key_start, pos_};
      if (!seen.insert(key).second) result_.duplicate_keys.emplace_back(child, where);
      value(child, where);
    }
    ++pos_;
  }

  void array(const std::string& path) {
    ++pos_;
    std::size_t index = 0;
    for (skip_space(); pos_ < text_.size() && text_[pos_] != ']'; skip_space()) {
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      value(element_path(path, index++), {pos_, pos_});
    }
    ++pos_;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  JsonLocations result_;
};

}  // namespace

LineColumn line_column(std::string_view text, std::size_t offset) {
  const TextPosition at = text_position(text, offset);
  return {at.line, at.column};
}

std::optional<std::size_t> find_excess_depth(std::string_view text, int max_depth) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      i = skip_string(text, i) - 1;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

ValueLocation JsonLocations::find(const std::string& path) const {
  for (std::string p = path;;) {
    if (const auto it = values.find(p); it != values.end()) return it->second;
    if (p.empty()) return {};
    const std::size_t cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
}

JsonLocations locate_json_values(std::string_view text) {
  return Locator(text).run();
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string element_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

}  // namespace fuzzygait::world::detail
