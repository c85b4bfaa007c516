#pragma once
// Runs the pourlab binary with arguments and captures its exit code, stdout, stderr and
// wall time (the bad-input cases must end within 2 s).
#include <string>
#include <vector>

namespace pourlab::testing {

struct CommandResult {
  int exit_code = -1;  // -1: killed by a signal (a crash)
  std::string out, err;
  double seconds = 0;
};

CommandResult run_pourlab(const std::vector<std::string>& args);
/// Writes `source` into a fresh temporary file NAME.lua and returns its path.
std::string write_temp_task(const std::string& name, const std::string& source);

}  // namespace pourlab::testing
