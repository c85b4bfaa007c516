#pragma once
// Helpers of the records tests: a fresh temporary folder, a made-up attempt, file bytes.
#include <filesystem>
#include <string>

#include "records/attempt.hpp"

namespace pourlab::testing {

/// A new empty folder under the system's temporary folder (left for inspection).
std::filesystem::path fresh_dir(const std::string& name);
/// An attempt with every field set (the id random), for `trainee` on `task`.
records::Attempt sample_attempt(const std::string& trainee, const std::string& task = "scripts/tasks/catch.lua",
                                double score = 75.0);
/// Runs SQL on a database file directly (a test's way to edit or damage it); throws
/// std::runtime_error (a failed test) when SQLite refuses it.
void sql(const std::filesystem::path& file, const std::string& text);
/// A file's bytes (empty when missing).
std::string file_bytes(const std::filesystem::path& path);

}  // namespace pourlab::testing
