#pragma once
// --video FILE.mp4: raw RGBA frames piped to ffmpeg, which encodes H.264. Private.
#include <sys/types.h>

#include <cstdio>
#include <string>

#include "render/render.hpp"

namespace pourlab::view {

/// The ffmpeg on PATH, or empty.
std::string find_ffmpeg();

/// One ffmpeg process reading frames from us. Its stdin is one end of a socket pair rather
/// than a pipe: we write with send(MSG_NOSIGNAL), so an ffmpeg that exits early (a bad
/// path, a full disk, an unknown container) gives us EPIPE, not a SIGPIPE that would kill
/// the game -- without touching the process's signal dispositions. ffmpeg's stderr goes to
/// an unlinked temporary file, so its own error line can name what went wrong.
class VideoWriter {
 public:
  /// Starts `ffmpeg` (an executable path; empty = the one on PATH); throws InputError when
  /// it is not installed or cannot be started.
  VideoWriter(const std::string& path, int width, int height, int fps,
              const std::string& ffmpeg = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  /// Appends a frame; throws InputError when it is not width x height or ffmpeg has quit.
  void write(const render::Image& frame);
  /// Ends the stream and waits for ffmpeg; throws InputError (with ffmpeg's message) when
  /// it failed. Idempotent.
  void finish();
  /// Frames written so far.
  long frames() const { return frames_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  int wait_for_ffmpeg();
  std::string ffmpeg_said() const;

  std::string path_;
  int width_, height_;
  int socket_ = -1;             // our end of ffmpeg's stdin
  pid_t child_ = -1;
  std::FILE* log_ = nullptr;    // ffmpeg's stderr
  long frames_ = 0;
};

}  // namespace pourlab::view
