#pragma once
// Progress of a long command on a terminal: one line on standard error, rewritten in place, only when
// standard error is a terminal (so logs, pipes and tests see nothing but the result).
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <string>

namespace fuzzygait::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string what) : what_(std::move(what)), enabled_(::isatty(STDERR_FILENO) == 1) {}
  ~ProgressLine() { finish(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Redraws at most once per percent, so a million calls cost nothing.
  void update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return;
    const int percent = static_cast<int>(done * 100 / total);
    if (percent == last_percent_) return;
    last_percent_ = percent;
    std::fprintf(stderr, "\r%s: %zu/%zu (%d%%)", what_.c_str(), done, total, percent);
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  std::string what_;
  bool enabled_;
  bool shown_ = false;
  int last_percent_ = -1;
};

}  // namespace fuzzygait::cli
