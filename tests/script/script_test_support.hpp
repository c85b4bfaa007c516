#pragma once
// Shared by the sandbox's tests: where the fixtures are, and running a fixture until it
// throws.
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "script/sandbox.hpp"

namespace pourlab::script::test {

inline std::filesystem::path data_dir() { return POURLAB_SCRIPT_TEST_DATA; }
inline std::filesystem::path scripts_dir() { return data_dir() / "scripts"; }
inline std::filesystem::path task(const std::string& name) {
  return scripts_dir() / "tasks" / (name + ".lua");
}

inline SandboxOptions test_options() {
  SandboxOptions o;
  o.scripts_dir = scripts_dir();
  return o;
}

/// Runs `code` as a chunk named `name`; returns the error it raised, if any.
inline std::optional<ScriptError> error_of(Sandbox& box, const std::string& code,
                                           const std::string& name = "test") {
  try {
    box.run_string(code, name, 0);
  } catch (const ScriptError& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace pourlab::script::test
