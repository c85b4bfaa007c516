// The synthesiser (audio.hpp; the model and its numbers: docs/audio.md). Per sample:
//   out = sum over vessels of  resonator_v(noise) * level_v      (the filling resonance)
//       + bandpass_splash(grains(catch rate) * noise)            (impact on liquid)
//       + bandpass_floor(grains(landing rate) * noise)           (impact on the floor)
// Parameters change once per block of kBlock samples, gliding towards the frame's cues.
#include <algorithm>
#include <cmath>

#include "audio/audio.hpp"
#include "audio/biquad.hpp"
#include "audio/grains.hpp"
#include "core/angles.hpp"
#include "core/random.hpp"

namespace pourlab::audio {
namespace {

// Parameters are updated every kBlock samples (0.67 ms at 48 kHz): fine enough that a glide
// does not step audibly, coarse enough that filter coefficients cost nothing per sample.
constexpr std::size_t kBlock = 32;
// The catch rate at which a sound reaches its full level, and the levels (RMS): the
// resonance is the loudest part, the splash and the floor's patter sit below it (a listener
// hears the pitch first; the test of the pitch reads the loudest peak).
constexpr double kFullRateCcS = 20.0;
constexpr double kResonanceRms = 0.15;
constexpr double kSplashRms = 0.045;
constexpr double kFloorRms = 0.06;
// Glides: the pitch follows the level in 15 ms, the loudness the catch rate in 80 ms (a
// frame's catch is a handful of particles: 0.1 cc each at the default 10 per cc, so the
// rate read over one 1/60 s frame jumps by 6 cc/s; 80 ms averages about five frames).
constexpr double kPitchGlideS = 0.015;
constexpr double kLevelGlideS = 0.080;
// Grains per cc caught or landed, capped per second (a fast stream is a continuous hiss).
constexpr double kGrainsPerCc = 30.0;
constexpr double kMaxGrainRate = 900.0;

double glide_factor(double seconds, int sample_rate) {
  return 1.0 - std::exp(-static_cast<double>(kBlock) / (seconds * sample_rate));
}

// The loudness of a rate: sqrt, so power goes with the rate (independent impacts add in
// power), full at kFullRateCcS and no louder above.
double loudness(double rate_cc_s) { return std::sqrt(std::min(1.0, std::max(0.0, rate_cc_s) / kFullRateCcS)); }

struct Voice {
  bool sounding = false;  // has had a cue (its pitch starts at its first, without a glide)
  double pitch_target = 0, pitch = 0;
  double level_target = 0, level = 0;
  Biquad filter;
};

}  // namespace

struct Synth::State {
  SynthOptions options;
  Rng rng;
  std::vector<Voice> voices;  // by vessel index
  GrainStream splash, floor;
  double pitch_glide, level_glide;
  std::size_t phase = 0;      // samples into the current block
  explicit State(const SynthOptions& o)
      : options(o),
        rng(mix64(o.seed ^ 0xa0d10a0d10a0d1ULL)),
        splash(GrainShape{0.003, 1800.0, 1.2}, o.sample_rate),
        floor(GrainShape{0.0008, 900.0, 0.6}, o.sample_rate),
        pitch_glide(glide_factor(kPitchGlideS, o.sample_rate)),
        level_glide(glide_factor(kLevelGlideS, o.sample_rate)) {}

  // Uniform noise in [-1, 1): variance 1/3.
  float noise() { return static_cast<float>(static_cast<double>(rng.next() >> 11) * 0x1.0p-52 - 1.0); }

  void update_block() {
    const double fs = options.sample_rate;
    for (Voice& v : voices) {
      v.pitch += (v.pitch_target - v.pitch) * pitch_glide;
      v.level += (v.level_target - v.level) * level_glide;
      if (!v.sounding || v.level < 1e-5) continue;
      // A resonator of peak gain 1 passes white noise of variance 1/3 over its equivalent
      // noise bandwidth (pi/2) f/Q of the fs/2 band: variance pi f / (3 Q fs). Its input gain
      // divides that out, so the level is the output's RMS at any pitch.
      const double f = std::min(v.pitch, 0.45 * fs);
      v.filter.set_bandpass(f, options.resonance_q, fs);
      v.filter.gain = static_cast<float>(v.level * kResonanceRms / std::sqrt(kPi * f / (3.0 * options.resonance_q * fs)));
    }
    splash.update(pitch_glide, level_glide);
    floor.update(pitch_glide, level_glide);
  }
};

Synth::Synth(SynthOptions options) : s_(std::make_unique<State>(options)) {}
Synth::~Synth() = default;
Synth::Synth(Synth&&) noexcept = default;
Synth& Synth::operator=(Synth&&) noexcept = default;
int Synth::sample_rate() const { return s_->options.sample_rate; }

void Synth::set_cues(const FrameCues& cues) {
  for (Voice& v : s_->voices) v.level_target = 0;  // a vessel not heard this frame fades out
  double caught = 0;
  for (const VesselCue& c : cues.vessels) {
    if (c.vessel >= s_->voices.size()) s_->voices.resize(c.vessel + 1);
    Voice& v = s_->voices[c.vessel];
    v.pitch_target = resonance_hz(c.air_column_cm, c.mouth_radius_cm);
    if (!v.sounding) v.pitch = v.pitch_target;
    v.sounding = true;
    v.level_target = loudness(c.catch_rate_cc_s);
    caught += c.catch_rate_cc_s;
  }
  s_->splash.set_rate(std::min(kMaxGrainRate, caught * kGrainsPerCc), kSplashRms * loudness(caught));
  s_->floor.set_rate(std::min(kMaxGrainRate, cues.spill_rate_cc_s * kGrainsPerCc), kFloorRms * loudness(cues.spill_rate_cc_s));
}

void Synth::render(std::size_t n, std::vector<float>& out) {
  State& s = *s_;
  out.reserve(out.size() + n);
  for (std::size_t i = 0; i < n; ++i) {
    if (s.phase == 0) s.update_block();
    s.phase = (s.phase + 1) % kBlock;
    float x = 0;
    for (Voice& v : s.voices) {
      if (!v.sounding || v.level < 1e-5) continue;
      x += v.filter.process(s.noise() * v.filter.gain);
    }
    if (s.splash.audible()) x += s.splash.sample(s.rng, s.noise());
    if (s.floor.audible()) x += s.floor.sample(s.rng, s.noise());
    out.push_back(std::clamp(x, -1.0f, 1.0f));
  }
}

}  // namespace pourlab::audio
