// SDL2 audio for the window (audio_device.hpp).
#include "app/audio_device.hpp"

#include <SDL.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace pourlab::app {

namespace {
// Whether anything could play sound: a sound card (/dev/snd), a sound server's socket
// (PulseAudio, PipeWire) or a driver the user chose (SDL_AUDIODRIVER). Without one (a CI
// runner, a headless box under Xvfb) SDL's ALSA backend would print its own lines before
// failing; we say it once and go on silent.
bool sound_system_present() {
  auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0';
  };
  if (set("SDL_AUDIODRIVER") || set("PULSE_SERVER")) return true;
  std::error_code ec;
  if (std::filesystem::exists("/dev/snd", ec)) return true;
  if (const char* run = std::getenv("XDG_RUNTIME_DIR"); run != nullptr && *run != '\0') {
    const std::filesystem::path dir(run);
    if (std::filesystem::exists(dir / "pulse" / "native", ec) || std::filesystem::exists(dir / "pipewire-0", ec)) return true;
  }
  return false;
}
}  // namespace

std::unique_ptr<AudioDevice> AudioDevice::open(int sample_rate) {
  if (!sound_system_present()) {
    std::cerr << "pourlab: no sound card or sound server: playing on silent\n";
    return nullptr;
  }
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    std::cerr << "pourlab: no audio (" << SDL_GetError() << "): playing on silent\n";
    return nullptr;
  }
  std::unique_ptr<AudioDevice> d(new AudioDevice());
  SDL_AudioSpec want{};
  want.freq = sample_rate;
  want.format = AUDIO_S16SYS;
  want.channels = 1;
  want.samples = kDeviceSamples;
  want.callback = &AudioDevice::callback;
  want.userdata = d.get();
  SDL_AudioSpec have{};
  // No changes allowed: SDL converts to what the device takes, so the ring's samples are
  // always 48 kHz mono 16-bit and the callback asks for kDeviceSamples at a time.
  d->id_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
  if (d->id_ == 0) {
    std::cerr << "pourlab: no audio device (" << SDL_GetError() << "): playing on silent\n";
    SDL_QuitSubSystem(SDL_INIT_AUDIO);
    return nullptr;
  }
  SDL_PauseAudioDevice(d->id_, 0);
  return d;
}

AudioDevice::~AudioDevice() {
  SDL_CloseAudioDevice(id_);  // waits for a running callback, which then cannot touch ring_
  SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

// SDL's audio thread: pops what the loop queued, zeros for the rest (an underrun is silence).
void AudioDevice::callback(void* self, std::uint8_t* stream, int bytes) {
  auto* d = static_cast<AudioDevice*>(self);
  d->ring_.pop(std::span<std::int16_t>(reinterpret_cast<std::int16_t*>(stream), static_cast<std::size_t>(bytes) / 2));
}

}  // namespace pourlab::app
