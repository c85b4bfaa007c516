#pragma once
// The sound of a play (issue 18, docs/audio.md): each frame, the world's cues (read only:
// audio/audio.hpp) go to the synthesiser, and the samples due by the simulation's clock go to
// a WAV file (--audio-out), to the window's audio device, or to both. The samples due are
// counted from the world's time, never the wall's, so a headless run and its WAV are the same
// bytes every time; nothing here touches the world.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "audio/audio.hpp"
#include "liquid/liquid.hpp"

namespace CLI {
class App;
}

namespace pourlab::app {

class AudioDevice;
class SessionSound;

/// The sound of a session without the game's screens (play TASK, replay): a WAV when
/// `wav_path` is given, and in a window the device too unless `mute`; null when neither.
std::unique_ptr<SessionSound> session_sound_for(const std::string& wav_path, bool window, bool mute,
                                                std::uint64_t seed);

/// Adds --audio-out FILE.wav and --mute to `command` (play and replay say the same).
void add_sound_options(CLI::App& command, std::string& audio_out, bool& mute);

struct SoundOptions {
  std::string wav_path;  // --audio-out: checked at construction (InputError, exit 2), written by finish()
  bool device = false;   // play through SDL2 audio (the window, without --mute)
  std::uint64_t seed = 1;
};

class SessionSound {
 public:
  /// Throws InputError for a wav_path that cannot take a file. A device that does not open
  /// (none, headless, CI) is one line on stderr; the sound then goes on silent.
  explicit SessionSound(SoundOptions options);
  ~SessionSound();
  SessionSound(const SessionSound&) = delete;
  SessionSound& operator=(const SessionSound&) = delete;

  /// A new session (a new world, its clock back at 0): the cues start again, the sound goes on.
  void start();
  /// After each frame: renders the samples due since the last frame by world.time().
  void frame(const liquid::World& world);
  /// Writes the WAV (when asked for one); a failed write is WriteError (exit 1).
  void finish();

 private:
  SoundOptions options_;
  audio::CueReader reader_;
  audio::Synth synth_;
  std::vector<std::int16_t> wav_;
  std::vector<float> scratch_;
  std::vector<std::int16_t> pcm_;
  std::int64_t session_samples_ = 0;  // rendered since start()
  std::unique_ptr<AudioDevice> device_;
};

}  // namespace pourlab::app
