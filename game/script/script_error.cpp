// ScriptError: the one error type of the Lua layer (script_error.hpp).
#include "script/script_error.hpp"

#include <utility>

namespace pourlab::script {

const char* rule_name(Rule rule) {
  switch (rule) {
    case Rule::runtime: return "runtime error";
    case Rule::syntax: return "syntax error";
    case Rule::file: return "file";
    case Rule::sandbox: return "sandbox";
    case Rule::time_budget: return "time budget";
    case Rule::wall_clock: return "wall-clock safety net";
    case Rule::memory_cap: return "memory cap";
    case Rule::size_cap: return "size cap";
    case Rule::pattern_cost: return "pattern cost";
    case Rule::task_api: return "task API";
    case Rule::internal: return "internal error";
  }
  return "?";
}

std::string format_script_error(std::string_view file, int line, std::string_view message,
                                std::string_view context) {
  std::string out;
  if (!file.empty()) {
    out.append(file);
    if (line > 0) {
      out += ':';
      out += std::to_string(line);
    }
    out += ": ";
  }
  out.append(message);
  if (!context.empty()) {
    out += " in ";
    out.append(context);
  }
  return out;
}

ScriptError::ScriptError(Rule rule, std::string file, int line, std::string message,
                         std::string context, std::string traceback)
    : InputError(format_script_error(file, line, message, context)),
      rule_(rule),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)),
      context_(std::move(context)),
      traceback_(std::move(traceback)) {}

}  // namespace pourlab::script
