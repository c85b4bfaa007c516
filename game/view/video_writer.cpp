// Frames to ffmpeg (video_writer.hpp).
#include "view/video_writer.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

extern char** environ;

namespace pourlab::view {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps,
                         const std::string& ffmpeg_path)
    : path_(path), width_(width), height_(height) {
  const std::string ffmpeg = ffmpeg_path.empty() ? find_ffmpeg() : ffmpeg_path;
  if (ffmpeg.empty()) {
    throw InputError("--video " + escaped(path, 200) + ": ffmpeg is not installed (apt-get install ffmpeg), "
                     "or use --frames-dir DIR for a PNG sequence");
  }
  if (width < 1 || height < 1) throw InputError("--video " + escaped(path, 200) + ": the picture size must be positive");
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw InputError("--video " + escaped(path, 200) + ": cannot make a socket for ffmpeg (" + std::strerror(errno) + ")");
  }
  socket_ = fds[0];
  log_ = std::tmpfile();
  if (log_ != nullptr) fcntl(fileno(log_), F_SETFD, FD_CLOEXEC);

  // yuv420p (what players expect of H.264) needs even sides: the scale filter rounds them
  // down. "file:" keeps a name that starts with '-' from reading as an option.
  const std::string output = !path.empty() && path[0] == '-' ? "file:" + path : path;
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgba",
                                   "-s", std::to_string(width) + "x" + std::to_string(height),
                                   "-r", std::to_string(fps), "-i", "pipe:0", "-an",
                                   "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
                                   "-pix_fmt", "yuv420p", output};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  if (log_ != nullptr) posix_spawn_file_actions_adddup2(&actions, fileno(log_), STDERR_FILENO);
  const int rc = posix_spawn(&child_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    child_ = -1;
    close(socket_);
    socket_ = -1;
    throw InputError("--video " + escaped(path, 200) + ": cannot start " + ffmpeg + " (" + std::strerror(rc) + ")");
  }
}

VideoWriter::~VideoWriter() {
  if (socket_ >= 0) close(socket_);
  if (child_ > 0) wait_for_ffmpeg();
  if (log_ != nullptr) std::fclose(log_);
}

void VideoWriter::write(const render::Image& f) {
  if (socket_ < 0) fail("the video is already finished");
  if (f.width != width_ || f.height != height_) {
    fail("frame " + std::to_string(frames_) + " is " + std::to_string(f.width) + "x" +
         std::to_string(f.height) + ", the video " + std::to_string(width_) + "x" +
         std::to_string(height_));
  }
  const std::uint8_t* p = f.rgba.data();
  std::size_t left = f.rgba.size();
  while (left > 0) {
    const ssize_t n = send(socket_, p, left, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      close(socket_);
      socket_ = -1;
      wait_for_ffmpeg();
      fail("ffmpeg stopped reading at frame " + std::to_string(frames_) + " (" + why + ")");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (socket_ < 0 && child_ <= 0) return;
  if (socket_ >= 0) close(socket_);  // end of input: ffmpeg writes the file and exits
  socket_ = -1;
  const int status = wait_for_ffmpeg();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFSIGNALED(status)) fail("ffmpeg was killed by signal " + std::to_string(WTERMSIG(status)));
  fail("ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")");
}

int VideoWriter::wait_for_ffmpeg() {
  int status = 0;
  if (child_ <= 0) return 0;
  while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  return status;
}

std::string VideoWriter::ffmpeg_said() const {
  // ffmpeg's error lines joined into one (the message is one line), each without the
  // "[NULL @ 0x...] " tag that names its internal context.
  if (log_ == nullptr) return {};
  std::fflush(log_);
  std::rewind(log_);
  std::string said;
  char buf[512];
  while (std::fgets(buf, sizeof buf, log_) != nullptr) {
    std::string line = buf;
    if (line.size() > 1 && line[0] == '[') {
      const auto close = line.find("] ");
      if (close != std::string::npos) line.erase(0, close + 2);
    }
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    said += (said.empty() ? "" : "; ") + line;
  }
  if (said.size() > 300) said = said.substr(0, 300) + "...";
  return said;
}

void VideoWriter::fail(const std::string& what) {
  const std::string said = ffmpeg_said();
  throw InputError("--video " + escaped(path_, 200) + ": " + what + (said.empty() ? "" : ": " + said));
}

}  // namespace pourlab::view
