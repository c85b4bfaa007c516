#pragma once
// What a task's print() and warn() wrote: each line goes on to a sink (the terminal) and is
// kept in a bounded buffer of the newest lines, for the window's console overlay to show.
// Capped per session (lines and bytes), so that print in a loop -- in update, 120 times a
// second, or in an endless loop the time budget ends -- floods neither the terminal nor
// memory: past the cap one "print output truncated" line is written and the rest dropped.
//
//   ScriptConsole console([](std::string_view l) { std::cerr << l << '\n'; });
//   console.add("scripts/tasks/x.lua:12: level 3.5");
//   for (const auto& line : console.last(10)) ...
#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace pourlab::script {

struct ConsoleLimits {
  std::size_t max_lines = 10'000;       // lines passed on per session
  std::size_t max_bytes = 1u << 20;     // bytes passed on per session
  std::size_t max_line_bytes = 1000;    // a longer line is cut (and marked)
  std::size_t kept_lines = 200;         // the newest lines kept for the overlay
};

/// The line written once the cap is reached.
inline constexpr std::string_view kPrintTruncated = "print output truncated";

class ScriptConsole {
 public:
  explicit ScriptConsole(std::function<void(std::string_view)> sink = {}, ConsoleLimits limits = {});

  /// One line of output (no trailing newline). Passed on and kept while under the cap.
  void add(std::string_view line);
  /// The newest at most n lines kept, oldest first (the truncation line included).
  std::vector<std::string> last(std::size_t n) const;
  /// Lines passed on so far (without the truncation line), and whether the cap was hit.
  std::size_t lines() const { return lines_; }
  std::size_t bytes() const { return bytes_; }
  bool truncated() const { return truncated_; }

 private:
  void emit(std::string line);

  std::function<void(std::string_view)> sink_;
  ConsoleLimits limits_;
  std::deque<std::string> kept_;
  std::size_t lines_ = 0;
  std::size_t bytes_ = 0;
  bool truncated_ = false;
};

}  // namespace pourlab::script
