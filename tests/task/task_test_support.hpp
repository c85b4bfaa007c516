#pragma once
// Helpers of the task tests: write a task file into a fresh temporary folder, build a
// session from it, and catch the ScriptError a bad task raises.
#include <filesystem>
#include <optional>
#include <string>

#include "task/session.hpp"

namespace pourlab::task::testing {

/// The repository's scripts/ folder (scoring and poses are required from its lib/).
std::filesystem::path scripts_dir();
/// Writes `source` to a new file NAME.lua in a temporary folder; returns its path.
std::filesystem::path write_task(const std::string& name, const std::string& source);
/// The session of a task source (demo input when it has a demo).
std::unique_ptr<Session> make_session(const std::string& name, const std::string& source);
/// Runs the task for up to `seconds` and scores it; returns the ScriptError's what(), or
/// nullopt when nothing went wrong.
std::optional<std::string> error_of(const std::string& name, const std::string& source, double seconds = 0.5);

/// A small scene in which the events fire within half a second: a fast tap over a small
/// cup (caught, overflowed, poured), a tap over the floor (spilled) and a ladle in a pot
/// (dipped, inflow). Lua source of a setup function's body.
extern const char* const kBusySetup;

}  // namespace pourlab::task::testing
