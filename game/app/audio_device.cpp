// SDL2 audio for the window (audio_device.hpp).
#include "app/audio_device.hpp"

#include <SDL.h>

#include <iostream>

namespace pourlab::app {

std::unique_ptr<AudioDevice> AudioDevice::open(int sample_rate) {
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
