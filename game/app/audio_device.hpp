#pragma once
// The window's sound: an SDL2 audio device whose callback pops the game loop's samples from a
// lock-free ring (audio::SampleRing). The loop never waits on it and it never waits on the
// loop: a full ring drops the newest samples, an empty one plays silence. Latency is bounded
// by what can be buffered: the ring's kRingSamples plus the device's kDeviceSamples,
// 1024 + 256 samples = 26.7 ms at 48 kHz (docs/audio.md, "Latency").
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "audio/audio.hpp"

namespace pourlab::app {

inline constexpr std::size_t kRingSamples = 1024;
inline constexpr int kDeviceSamples = 256;

class AudioDevice {
 public:
  /// Null when no device opens (no sound card, SDL's dummy driver refused, headless CI),
  /// after saying so in one line on stderr.
  static std::unique_ptr<AudioDevice> open(int sample_rate);
  ~AudioDevice();
  AudioDevice(const AudioDevice&) = delete;
  AudioDevice& operator=(const AudioDevice&) = delete;

  /// The game loop: queue samples (what does not fit is dropped).
  void push(std::span<const std::int16_t> samples) { ring_.push(samples); }

 private:
  AudioDevice() : ring_(kRingSamples) {}
  static void callback(void* self, std::uint8_t* stream, int bytes);
  audio::SampleRing ring_;
  std::uint32_t id_ = 0;
};

}  // namespace pourlab::app
