// Piping frames to ffmpeg (video_writer.hpp).
#include "view/video_writer.hpp"

#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "core/errors.hpp"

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

namespace {
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) {
    throw InputError("--video " + path + ": ffmpeg is not installed (apt-get install ffmpeg), "
                     "or use --frames-dir DIR for a PNG sequence");
  }
  // yuv420p needs even sides; the scale filter rounds them down.
  const std::string cmd = quoted(ffmpeg) + " -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " +
                          std::to_string(fps) +
                          " -i - -vf scale=trunc(iw/2)*2:trunc(ih/2)*2 -pix_fmt yuv420p " +
                          quoted(path);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) throw InputError("--video " + path + ": cannot start ffmpeg");
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) pclose(pipe_);
}

void VideoWriter::write(const render::Image& f) {
  if (pipe_ == nullptr || f.width != width_ || f.height != height_) return;
  std::fwrite(f.rgba.data(), 1, f.rgba.size(), pipe_);
}

void VideoWriter::finish() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) throw InputError("--video " + path_ + ": ffmpeg failed (status " + std::to_string(status) + ")");
}

}  // namespace pourlab::view
