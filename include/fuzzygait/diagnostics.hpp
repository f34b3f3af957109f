#pragma once
// User-input errors, gathered rather than thrown one at a time: a reader reports every problem it can
// find, each with the file, line and column and what was expected (STYLE.md, "three kinds of error").
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fuzzygait {

struct Diagnostic {
  std::string file;     // as the user named it; empty for text that came from memory
  std::size_t line = 0;    // 1-based; 0 when the problem is not tied to a line
  std::size_t column = 0;  // 1-based; 0 when unknown
  std::string message;  // what was found and what was expected

  // "file:line:column: message", the form compilers use, so editors can jump to it.
  std::string to_string() const {
    std::string text = file.empty() ? std::string("<input>") : file;
    // append() rather than ":" + ...: GCC 12 at -O3 warns falsely (-Wrestrict) on the latter.
    if (line > 0) text.append(":").append(std::to_string(line));
    if (line > 0 && column > 0) text.append(":").append(std::to_string(column));
    return text.append(": ").append(message);
  }
};

using Diagnostics = std::vector<Diagnostic>;

inline std::string to_string(const Diagnostics& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += d.to_string() + "\n";
  return text;
}

// A value, or every problem that kept it from being made.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design, like std::expected
  Result(Diagnostics errors) : errors_(std::move(errors)) {}  // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const T& operator*() const { return *value_; }
  const Diagnostics& errors() const { return errors_; }

 private:
  std::optional<T> value_;
  Diagnostics errors_;
};

}  // namespace fuzzygait
