#pragma once
// A second-order section (a biquad) in direct form I, and the band-pass of constant 0 dB
// peak gain from R. Bristow-Johnson's "Cookbook formulae for audio EQ biquad filter
// coefficients": w0 = 2 pi f / fs, alpha = sin(w0) / (2 Q),
//   b = (alpha, 0, -alpha) / (1 + alpha),  a = (1, -2 cos w0, 1 - alpha) / (1 + alpha).
// Floats: coefficients change per block, and a Q of 30 at 600 Hz (poles 0.9987 from the unit
// circle) is well within a float's reach in direct form I.
#include <cmath>

namespace pourlab::audio {

struct Biquad {
  float b0 = 0, b2 = 0, a1 = 0, a2 = 0;  // b1 = 0 for the band-pass
  float x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  float gain = 1;                        // the caller's input gain (not applied here)

  void set_bandpass(double f, double q, double fs) {
    const double w0 = 2.0 * 3.14159265358979323846 * f / fs;
    const double alpha = std::sin(w0) / (2.0 * q);
    const double a0 = 1.0 + alpha;
    b0 = static_cast<float>(alpha / a0);
    b2 = static_cast<float>(-alpha / a0);
    a1 = static_cast<float>(-2.0 * std::cos(w0) / a0);
    a2 = static_cast<float>((1.0 - alpha) / a0);
  }
  float process(float x) {
    const float y = b0 * x + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    return y;
  }
};

}  // namespace pourlab::audio
