#pragma once
// Reading and writing files that a person named, safely (docs/conventions.md, "Files"):
// * read_file refuses what is not a regular file (a FIFO would block open() forever, a
//   device such as /dev/zero never ends, a directory is not text) and anything larger than
//   the caller's cap, before reading a byte of it;
// * write_file_atomically writes a temporary file beside the target and renames it over the
//   target only when the target is missing or a regular file; a FIFO, block device,
//   directory or symlink is refused. A character device (/dev/null, /dev/stdout, a terminal,
//   /dev/full) is written in place, never replaced. Every write and the close are checked,
//   so a full disk (or /dev/full) is an error, never a silent empty file.
// Both throw InputError naming the path (quoted: control characters escaped); a write, flush,
// close or rename that fails on an acceptable target throws its subclass WriteError (exit 1).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace pourlab {

/// Caps for the files Pourlab reads (bytes). Documented in docs/conventions.md.
inline constexpr std::size_t kMaxTaskFileBytes = 1u << 20;        // a Lua task or library: 1 MiB
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;      // an OBJ mesh: 256 MiB
inline constexpr std::size_t kMaxReplayFileBytes = 256u << 20;    // a replay: 256 MiB
inline constexpr std::size_t kMaxSmallFileBytes = 1u << 20;       // JSON settings, calibration: 1 MiB

/// The whole of the regular file at `path`, at most `max_bytes`. `what` names the file's role
/// in messages ("task file", "mesh"): "mesh 'x.obj': is a FIFO, not a regular file".
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what);

/// Whether `path` names something that exists and is not a regular file (after symlinks).
/// Empty when it is missing or regular; else what it is ("a FIFO", "a directory", ...).
std::string not_regular_reason(const std::filesystem::path& path);

/// Writes `contents` to `path` through PATH.tmp-XXXXXX and a rename (see above).
void write_file_atomically(const std::filesystem::path& path, std::string_view contents, const std::string& what);

/// A checked stream writer for long outputs (a trace, a report page): the same rules as
/// write_file_atomically, but fed piece by piece. commit() renames into place; a writer
/// destroyed without commit() removes its temporary file.
class AtomicFileWriter {
 public:
  AtomicFileWriter(std::filesystem::path path, std::string what);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view bytes);
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::string what_;
  int fd_ = -1;
};

}  // namespace pourlab
