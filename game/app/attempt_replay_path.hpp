#pragma once
// Where `pourlab play --record PATH` writes an attempt's replay. PATH is a folder when it is
// an existing directory or ends in '/': then every attempt of the session (each restart, each
// exercise played from the menu) gets its own file DIR/20261218T180412Z-catch.replay, named by
// the attempt's start (UTC, to the second) and the task file's stem, with -2, -3, ... added
// when two attempts start in the same second. Otherwise PATH is one file, as before (issue 7):
// the session's one attempt (a window session overwrites it with each attempt).
#include <chrono>
#include <filesystem>
#include <string>

namespace pourlab::app {

/// Whether --record names a folder of replays (see above).
bool is_record_folder(const std::string& record);

/// "20261218T180412Z": `t` in UTC, to the second (ISO 8601's basic format).
std::string compact_utc(std::chrono::system_clock::time_point t);

/// The replay file for an attempt at `task` started at `started`, in `folder` (created when
/// missing): the first name of the pattern above that no file holds yet.
std::filesystem::path attempt_replay_path(const std::filesystem::path& folder, const std::filesystem::path& task,
                                          std::chrono::system_clock::time_point started);

}  // namespace pourlab::app
