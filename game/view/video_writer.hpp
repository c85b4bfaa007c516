#pragma once
// --video FILE.mp4: raw RGBA frames piped to ffmpeg, which encodes H.264. Private.
#include <cstdio>
#include <string>

#include "render/render.hpp"

namespace pourlab::view {

/// The ffmpeg on PATH, or empty.
std::string find_ffmpeg();

class VideoWriter {
 public:
  /// Starts ffmpeg; throws InputError when ffmpeg is not installed.
  VideoWriter(const std::string& path, int width, int height, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  /// Appends a frame (must be width x height).
  void write(const render::Image& frame);
  /// Waits for ffmpeg; throws InputError when it failed.
  void finish();

 private:
  std::string path_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
};

}  // namespace pourlab::view
