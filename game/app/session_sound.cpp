// The sound of a play (session_sound.hpp).
#include "app/session_sound.hpp"

#include <cmath>

#include <CLI/CLI.hpp>

#include "app/audio_device.hpp"
#include "core/file_io.hpp"

namespace pourlab::app {

void add_sound_options(CLI::App& command, std::string& audio_out, bool& mute) {
  command.add_option("--audio-out", audio_out,
                     "Write the session's sound to FILE.wav (16-bit PCM, 48 kHz, mono; the same inputs give the same "
                     "bytes; docs/audio.md)");
  command.add_flag("--mute", mute, "In a window: no sound device is opened (--audio-out still writes its file)");
}

std::unique_ptr<SessionSound> session_sound_for(const std::string& wav_path, bool window, bool mute,
                                                std::uint64_t seed) {
  if (wav_path.empty() && !(window && !mute)) return nullptr;
  return std::make_unique<SessionSound>(SoundOptions{wav_path, window && !mute, seed});
}

SessionSound::SessionSound(SoundOptions options)
    : options_(std::move(options)), synth_(audio::SynthOptions{audio::kSampleRate, options_.seed, 30}) {
  if (!options_.wav_path.empty()) audio::check_wav_path(options_.wav_path, "--audio-out");
  if (options_.device) device_ = AudioDevice::open(audio::kSampleRate);
}

SessionSound::~SessionSound() = default;

void SessionSound::start() {
  reader_ = audio::CueReader{};
  session_samples_ = 0;
}

void SessionSound::frame(const liquid::World& world) {
  if (options_.wav_path.empty() && !device_) return;  // muted, or no device opened: nobody listens
  // The samples due by the simulation's clock: round(t fs) in all since the session began,
  // so no frame's rounding accumulates and the count depends on the world's steps alone.
  const auto due = static_cast<std::int64_t>(std::llround(world.time() * audio::kSampleRate));
  const std::int64_t n = due - session_samples_;
  synth_.set_cues(reader_.read(world));
  if (n <= 0) return;
  scratch_.clear();
  synth_.render(static_cast<std::size_t>(n), scratch_);
  session_samples_ = due;
  pcm_.resize(scratch_.size());
  for (std::size_t i = 0; i < scratch_.size(); ++i) pcm_[i] = audio::to_pcm16(scratch_[i]);
  if (!options_.wav_path.empty()) wav_.insert(wav_.end(), pcm_.begin(), pcm_.end());
  if (device_) device_->push(pcm_);
}

void SessionSound::finish() {
  if (options_.wav_path.empty()) return;
  write_file_atomically(options_.wav_path, audio::encode_wav(wav_, audio::kSampleRate), "--audio-out");
}

}  // namespace pourlab::app
