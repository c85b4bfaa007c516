#pragma once
// The replay file: a recorded session (docs/replay-format.md). A text file: a magic line with
// the format version, one line of JSON metadata (engine version, task file and content hash,
// seed, input, dt, the result the session ended with), then the input samples, one per line,
// in blocks of at most kReplayBlock lines each followed by a `check` line (sample count so far
// and an FNV-1a 64 checksum of the block's bytes) so corruption is detected and located.
//
// Poses are stored exactly: every double round-trips bit for bit (a shortest decimal, or a
// delta of its IEEE 754 bit pattern from the previous sample's, whichever is shorter), because
// replaying a session bit for bit needs the very doubles the world was given.
//
// Reading never trusts the file: anything wrong -- truncated, corrupt, a future version, a bad
// line -- throws pourlab::InputError naming the file and the line and byte offset.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "task/input.hpp"

namespace pourlab::task {

/// The format version this build writes and the newest it reads.
inline constexpr int kReplayFormat = 1;
/// Sample lines per checksummed block: a corrupt byte is located to within this many lines.
inline constexpr int kReplayBlock = 256;
/// The most samples a replay may hold: 23 hours at 120 steps a second, past any session
/// (the time limit is at most an hour). A header claiming more is refused before anything
/// is allocated, as is one claiming more samples than the file has lines.
inline constexpr long kMaxReplaySamples = 10'000'000;

/// Everything a replay knows besides the samples: enough to rebuild the session (task,
/// seed, dt) and to tell whether the replay reproduced it (result).
struct ReplayHeader {
  int format = kReplayFormat;
  std::string engine;          // pourlab version that recorded it (kVersion)
  std::string task_file;       // the task file as the session named it
  std::uint64_t task_hash = 0; // FNV-1a 64 of the task file's bytes (core/hash.hpp)
  std::uint64_t seed = 0;      // the world's seed
  std::string input;           // what was at the controls: "demo", "mouse", "tracker:..."
  double dt = 0;               // the fixed simulation step (s); > 0
  /// The task's controls, whose values follow the pose on every valid sample line, in this
  /// order. Empty: none (the header has no "controls" and lines carry the pose only).
  std::vector<ControlDecl> controls;
  /// What the session ended with: the object `pourlab play --json` prints (score, passed,
  /// ledger, state_hash, ...). Must be a JSON object.
  nlohmann::json result = nlohmann::json::object();
};

/// A pause (space in the window): the trainee stopped the session for `seconds` of wall-clock
/// time before sample `at_sample` (the session's time then: at_sample's steps * dt). No step
/// runs in a pause, so a replay reproduces the same result with or without it; it is kept so
/// whoever replays the attempt can see it (docs/replay-format.md, "Pauses").
struct ReplayPause {
  long at_sample = 0;  // sample lines before it (0 .. samples.size())
  double seconds = 0;  // > 0, finite
};

/// How old the pose on screen was (docs/replay-format.md, "Pose ages"): a frame of a live
/// pose input (tracker:PORT, opentrack) was swapped `ms` milliseconds after the record its
/// pose came from arrived (plus the record's time on the wire), after `at_sample` sample
/// lines. Not an input: a replay reproduces the same result with or without it.
struct ReplayPoseAge {
  long at_sample = 0;  // sample lines before it (0 .. samples.size())
  double ms = 0;       // >= 0, finite
};

/// A recorded session: the header and every sample the input gave, in order. Invalid samples
/// (tracker lost) are kept: the session paused on them, so a replay must pause there too.
struct Replay {
  ReplayHeader header;
  std::vector<InputSample> samples;
  /// The session's pauses, in order (at_sample not decreasing); none in files from before.
  std::vector<ReplayPause> pauses;
  /// The age of each frame's pose, in order (at_sample not decreasing); only a live pose
  /// input's window session has them.
  std::vector<ReplayPoseAge> pose_ages;
  /// The signature trailer (docs/replay-format.md, "Signature"): "hmac-sha256 KEYID HEX"
  /// as the file's last line gave it after "signature ", or empty for an unsigned file.
  /// task/signing.hpp tells whether it is right.
  std::string signature;

  /// The number of valid samples: the simulation steps the session ran.
  long steps() const;
};

/// The pose ages of a recording in figures: the median, the 95th percentile (nearest rank)
/// and the largest, ms; all 0 when frames == 0.
struct PoseAgeSummary {
  std::size_t frames = 0;
  double median = 0, p95 = 0, max = 0;
};
PoseAgeSummary summarize_pose_ages(const std::vector<ReplayPoseAge>& ages);

/// FNV-1a 64 of a file's bytes, as the header's task_hash stores it.
std::uint64_t content_hash(std::string_view bytes);
/// 16 lowercase hex digits.
std::string hex64(std::uint64_t value);

/// The file's text. Throws std::invalid_argument for what no session can produce (a
/// non-finite pose, dt <= 0, a result that is not an object): that is a bug in the caller.
std::string encode_replay(const Replay& replay);
/// Parses a replay's text; `name` is the file name used in messages. Throws InputError.
Replay decode_replay(std::string_view text, const std::string& name);

/// A replay's text split at its signature trailer: `content` is what the signature covers
/// (every byte before the trailer), `signature` the trailer's value (empty when unsigned).
struct SignedText {
  std::string_view content;
  std::string_view signature;
};
SignedText split_signature(std::string_view text);
/// The trailer line that signs a replay's text: "signature " + signature + "\n".
std::string signature_line(std::string_view signature);

/// A replay file's bytes: a regular file of at most kMaxReplayFileBytes (core/file_io.hpp),
/// so /dev/zero or a FIFO is refused at once. Throws InputError naming the path.
std::string read_replay_text(const std::string& path);
/// Reads and decodes a file. Throws InputError (missing, unreadable, or bad content).
Replay load_replay(const std::string& path);
/// Encodes and writes atomically (core/file_io.hpp: a temporary file renamed over a regular
/// file or a missing path only; a FIFO, directory or symlink is refused), so a reader never
/// sees half a replay. `sign` (when given) makes the signature trailer's value from the text.
/// Throws InputError when the file cannot be written.
void save_replay(const Replay& replay, const std::string& path,
                 const std::function<std::string(std::string_view)>& sign = {});

}  // namespace pourlab::task
