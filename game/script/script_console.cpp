// The bounded print console (script_console.hpp).
#include "script/script_console.hpp"

#include <utility>

namespace pourlab::script {

ScriptConsole::ScriptConsole(std::function<void(std::string_view)> sink, ConsoleLimits limits)
    : sink_(std::move(sink)), limits_(limits) {}

void ScriptConsole::add(std::string_view line) {
  if (truncated_) return;
  std::string text(line.substr(0, limits_.max_line_bytes));
  if (line.size() > limits_.max_line_bytes) text += " ... (line cut)";
  if (lines_ + 1 > limits_.max_lines || bytes_ + text.size() > limits_.max_bytes) {
    truncated_ = true;
    emit(std::string(kPrintTruncated));
    return;
  }
  ++lines_;
  bytes_ += text.size();
  emit(std::move(text));
}

void ScriptConsole::emit(std::string line) {
  if (sink_) sink_(line);
  kept_.push_back(std::move(line));
  while (kept_.size() > limits_.kept_lines) kept_.pop_front();
}

std::vector<std::string> ScriptConsole::last(std::size_t n) const {
  const std::size_t first = kept_.size() > n ? kept_.size() - n : 0;
  return {kept_.begin() + static_cast<std::ptrdiff_t>(first), kept_.end()};
}

}  // namespace pourlab::script
