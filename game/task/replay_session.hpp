#pragma once
// A recording and a session, together: the header a recording of a session carries, where
// a replay finds its task, and running a session on a replay's samples to where the
// recording ended. (The format, the input and the recorder are in pourlab_replay; this file
// needs the session, so it lives in the task runtime.)
#include <filesystem>
#include <string>

#include "task/input_replay.hpp"
#include "task/replay_file.hpp"
#include "task/session.hpp"

namespace pourlab::task {

/// The header of a recording of `session` (engine version, task file and hash, seed, the
/// input's name, dt); its result is filled in when the session ends.
ReplayHeader replay_header(const Session& session);

/// The recorded task file: the name as recorded, relative to the working directory, else to
/// the source tree (recordings name tasks as "scripts/tasks/catch.lua"). Throws InputError
/// naming the replay and the task when neither exists.
std::filesystem::path locate_recorded_task(const ReplayHeader& header, const std::string& replay_name);

/// Runs `slots` more step slots of a replay, or fewer if the session finishes; then, once
/// the replay's samples are used up and the session still runs (it was stopped by --frames
/// or the window closed when recorded, or a revised task runs longer), ends it with
/// `end_reason`. Returns the slots run.
long run_replay_slots(Session& session, const ReplayInput& input, long slots, const std::string& end_reason);

}  // namespace pourlab::task
