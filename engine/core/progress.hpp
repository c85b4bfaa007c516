#pragma once
// Progress of a long job (tables, benchmarks, replay suites) on a terminal: one line on
// stderr rewritten in place, at most ten times a second, and nothing at all when stderr is
// not a terminal (so logs and CI output stay clean).
#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace pourlab {

class Progress {
 public:
  Progress(std::string label, long total)
      : label_(std::move(label)), total_(total), on_(isatty(STDERR_FILENO) != 0) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { finish(); }

  void update(long done) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double frac = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
    std::fprintf(stderr, "\r%s: %ld/%ld (%3.0f%%)", label_.c_str(), done, total_, 100.0 * frac);
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (on_ && shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  std::string label_;
  long total_;
  bool on_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace pourlab
