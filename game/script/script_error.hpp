#pragma once
// ScriptError: everything that goes wrong in a task script -- a syntax error, a runtime
// error, a broken sandbox rule, a limit exceeded, a task file that breaks the task API --
// reaches C++ as one of these. It is an InputError, so the command line prints what() as one
// line on stderr and exits 2 (docs/conventions.md); the game shows it on screen.
//
// what() reads "file:line: message[ in context]", e.g.
//   scripts/tasks/x.lua:12: time budget exceeded (10,000,000 instructions) in update()
//   scripts/tasks/x.lua:3: 'io' is not available in task scripts (sandbox)
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace pourlab::script {

/// Which rule was broken. Plain script mistakes are `runtime` or `syntax`; the rest are the
/// sandbox's rules (docs/sandbox.md) or the task API's (raised by the task runtime).
enum class Rule {
  runtime,       // error() in the script, a nil index, a bad argument to a binding, ...
  syntax,        // the chunk does not compile
  file,          // a task file or module that cannot be read
  sandbox,       // a library, function or option task scripts may not use (io, os, dofile,
                 // bytecode, string.dump, collectgarbage("stop"), require outside scripts/lib/)
  time_budget,   // the instruction budget of one call into the script ran out
  wall_clock,    // the wall-clock safety net fired (a runaway the count did not catch)
  memory_cap,    // the counting allocator refused to go over the cap
  size_cap,      // a string.rep / table.concat / string.format result over the size cap
  pattern_cost,  // a string pattern whose worst-case backtracking is over the cap
  task_api,      // the file broke the task API (no table returned, score outside 0..100, ...)
  internal,      // a C++ exception escaped a binding: a bug in the bindings, not the script
};

/// A short name for messages and --json: "runtime error", "time budget", ...
const char* rule_name(Rule rule);

class ScriptError : public InputError {
 public:
  /// line 0 = unknown; context names the call ("update()"), empty when none.
  ScriptError(Rule rule, std::string file, int line, std::string message,
              std::string context = {}, std::string traceback = {});

  Rule rule() const { return rule_; }
  const std::string& file() const { return file_; }  // chunk name, e.g. scripts/tasks/x.lua
  int line() const { return line_; }                  // 1-based; 0 when not known
  const std::string& message() const { return message_; }  // without "file:line: "
  const std::string& context() const { return context_; }  // "update()" or empty
  /// "stack traceback:\n\tscripts/tasks/x.lua:12: in function 'update'\n..." or empty.
  const std::string& traceback() const { return traceback_; }

 private:
  Rule rule_;
  std::string file_;
  int line_;
  std::string message_;
  std::string context_;
  std::string traceback_;
};

/// "file:line: message in context" -- the one-line form (what()).
std::string format_script_error(std::string_view file, int line, std::string_view message,
                                std::string_view context);

}  // namespace pourlab::script
