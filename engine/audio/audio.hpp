#pragma once
// The public face of engine/audio: the sound of the liquid, synthesised (no recorded
// samples), pure and deterministic (docs/audio.md). Three sounds:
// * the filling resonance of each open vessel: the air column above the liquid is a
//   quarter-wave resonator, f = c / (4 (L + 0.61 r)), excited by the stream hitting the
//   surface (loudness from the vessel's catch rate);
// * the stream's impact on a liquid surface: grains of shaped noise at a rate and loudness
//   from the catch rate;
// * its impact on a hard surface (a spill onto the floor): shorter, darker grains at a rate
//   and loudness from the landing rate.
// A frame's cues (FrameCues) come from the liquid world through CueReader, which only reads
// it: nothing here changes a simulation result or a replay's hash. The synthesiser reads no
// clock and draws its noise from its own splitmix64 stream (core/random.hpp), so the same
// cues and seed give the same samples, bit for bit. No SDL here: the device is the game's.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::audio {

/// Speed of sound in air at about 20 C (cm/s), and the end correction of an open
/// (unflanged) pipe's mouth as a fraction of its radius (Levine and Schwinger, "On the
/// radiation of sound from an unflanged circular pipe", 1948: 0.6133).
inline constexpr double kSpeedOfSound = 34300.0;
inline constexpr double kEndCorrection = 0.61;
inline constexpr int kSampleRate = 48000;

/// The quarter-wave resonance of an air column L (cm) above the liquid under a mouth of
/// radius r (cm): c / (4 (L + 0.61 r)). L and r are clamped at 0.
double resonance_hz(double air_column_cm, double mouth_radius_cm);

/// One open vessel this frame.
struct VesselCue {
  std::uint32_t vessel = 0;        // the world's vessel index: a voice per vessel
  double air_column_cm = 0;        // L: liquid surface to the rim plane along the vessel's up
  double mouth_radius_cm = 0;      // r: of the circle with the mouth's area
  double catch_rate_cc_s = 0;      // what it caught this frame over the frame's time
};

/// What the synthesiser hears of one frame.
struct FrameCues {
  std::vector<VesselCue> vessels;  // the open vessels (mouth up), in index order
  double spill_rate_cc_s = 0;      // landing on the floor outside every vessel
};

/// Reads a world's cues each frame, read-only: the air column and mouth of every open
/// vessel, and the catch and landing rates from the world's cumulative flows (the ledger's
/// per-vessel `caught` and total `spilled`) differenced against the previous frame.
class CueReader {
 public:
  /// The cues since the last call (the first call: since the world's start).
  FrameCues read(const liquid::World& world);

 private:
  std::vector<liquid::Quanta> caught_;  // per vessel, at the last read
  liquid::Quanta spilled_ = 0;
  double time_ = 0;
  bool started_ = false;
};

/// The air column and mouth radius of a vessel as it stands (docs/audio.md, "Equivalents"):
/// r = sqrt(A / pi) for the mouth's area A (the rim polygon's), L along the vessel's up
/// axis from the liquid surface plane to the rim's plane. False when the mouth does not
/// face up (the vessel tilted more than 60 degrees): it is then no resonator we model.
bool air_column(const liquid::World& world, liquid::VesselId v, double* air_column_cm, double* mouth_radius_cm);

struct SynthOptions {
  int sample_rate = kSampleRate;
  std::uint64_t seed = 1;          // the noise stream's
  double resonance_q = 30;         // quality factor of a vessel's air column
};

/// The synthesiser: set the frame's cues, then render that frame's samples. Rates and
/// pitches glide between frames (a few milliseconds), so frame-sized steps do not click.
class Synth {
 public:
  explicit Synth(SynthOptions options = {});
  ~Synth();
  Synth(Synth&&) noexcept;
  Synth& operator=(Synth&&) noexcept;

  void set_cues(const FrameCues& cues);
  /// Appends n samples in [-1, 1] to out (a limiter keeps them there).
  void render(std::size_t n, std::vector<float>& out);
  int sample_rate() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// 16-bit PCM with rounding and clipping, as WAV writes it.
std::int16_t to_pcm16(float x);
/// A mono 16-bit PCM RIFF/WAVE file's bytes.
std::string encode_wav(std::span<const std::int16_t> samples, int sample_rate);
/// Throws InputError (exit 2) when `path` cannot take a file: a missing folder, a directory,
/// a FIFO, a symlink (core/file_io.hpp's rules), before anything is played.
void check_wav_path(const std::filesystem::path& path, const std::string& option);

/// A lock-free single-producer / single-consumer ring of samples: the game loop pushes each
/// frame's samples, the audio callback pops. Neither side ever waits: a full ring drops
/// what does not fit (the producer is ahead: dropping keeps the latency bounded by the
/// capacity), an empty one gives silence (an underrun).
class SampleRing {
 public:
  /// Capacity rounded up to a power of two.
  explicit SampleRing(std::size_t capacity);
  std::size_t capacity() const { return mask_ + 1; }
  /// Producer: pushes what fits; returns how many.
  std::size_t push(std::span<const std::int16_t> samples);
  /// Consumer: fills out, zeros where the ring ran dry; returns how many were real.
  std::size_t pop(std::span<std::int16_t> out);
  /// Either side: samples waiting (a snapshot).
  std::size_t size() const;

 private:
  std::vector<std::int16_t> buffer_;
  std::size_t mask_;
  alignas(64) std::atomic<std::size_t> head_{0};  // written by the producer only
  alignas(64) std::atomic<std::size_t> tail_{0};  // written by the consumer only
};

}  // namespace pourlab::audio
