#pragma once
// Impacts as grains: a Poisson stream of exponentially decaying bursts of noise, band-passed.
// Each sample starts a grain with probability rate / fs (one uniform draw), whose amplitude
// is uniform in [0.5, 1) times the stream's; the envelope then decays with time constant
// tau. Shot noise of rate lambda, amplitude A (mean square 7/12 A^2 over [0.5, 1)) and decay
// tau has mean square lambda tau / 2 * 7/12 A^2 * E[noise^2] (1/3), which set_rate divides
// out, so `rms` is the stream's loudness before the band-pass at any rate.
#include <algorithm>
#include <cmath>

#include "audio/biquad.hpp"
#include "core/random.hpp"

namespace pourlab::audio {

struct GrainShape {
  double decay_s;    // tau of a grain's envelope
  double centre_hz;  // the band-pass's centre
  double q;          // and its Q (wide: an impact is a broad noise)
};

class GrainStream {
 public:
  GrainStream(GrainShape shape, int sample_rate)
      : fs_(sample_rate), tau_(shape.decay_s), decay_(static_cast<float>(std::exp(-1.0 / (shape.decay_s * sample_rate)))) {
    filter_.set_bandpass(shape.centre_hz, shape.q, sample_rate);
  }
  void set_rate(double grains_per_s, double rms) {
    rate_target_ = grains_per_s;
    rms_target_ = grains_per_s > 0 ? rms : 0.0;
  }
  /// Once per block: glide the rate and the loudness.
  void update(double rate_glide, double level_glide) {
    rate_ += (rate_target_ - rate_) * rate_glide;
    rms_ += (rms_target_ - rms_) * level_glide;
    const double mean_square = rate_ * tau_ / 2.0 * (7.0 / 12.0) / 3.0;
    amplitude_ = mean_square > 1e-12 ? static_cast<float>(rms_ / std::sqrt(mean_square)) : 0.0f;
    // The probability is compared with 53 random bits as an integer (no double per sample).
    threshold_ = static_cast<std::uint64_t>(std::min(1.0, rate_ / fs_) * 0x1.0p53);
  }
  bool audible() const { return amplitude_ > 0 || envelope_ > 1e-6f; }
  float sample(Rng& rng, float noise) {
    const std::uint64_t draw = rng.next();
    if ((draw >> 11) < threshold_) envelope_ += amplitude_ * (0.5f + static_cast<float>(draw & 0x3ff) * (0.5f / 1024.0f));
    envelope_ *= decay_;
    return filter_.process(envelope_ * noise);
  }

 private:
  double fs_, tau_;
  float decay_;
  Biquad filter_;
  double rate_target_ = 0, rate_ = 0, rms_target_ = 0, rms_ = 0;
  float amplitude_ = 0, envelope_ = 0;
  std::uint64_t threshold_ = 0;
};

}  // namespace pourlab::audio
