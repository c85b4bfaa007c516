#pragma once
// The `pourlab` command's subcommands. Each lives in its own cmd_NAME.cpp and registers
// itself on the app; main.cpp calls the register functions in the order `--help` lists them.
//
// A subcommand's run function returns the exit code: 0 success, 1 failed (a test that did
// not pass, a tracker that never answered), 2 bad usage or input. It throws
// pourlab::InputError for bad input; main turns that into one line on stderr and exit 2.
#include <CLI/CLI.hpp>

#include <functional>

namespace pourlab::app {

using Runner = std::function<int()>;

/// Where a subcommand stores the function main runs once the command line is parsed.
struct Selected {
  Runner run;
};

// void register_NAME(CLI::App& app, Selected& selected); one per subcommand.

}  // namespace pourlab::app
