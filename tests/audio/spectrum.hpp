#pragma once
// The tests' ear: the dominant frequency of a stretch of samples, by Welch's method (Hann
// windows of n samples, half overlapping, their periodograms averaged: a noise-excited
// resonance gives a smooth peak, not one noisy bin) over a radix-2 FFT written here, and a
// parabola through the peak bin and its neighbours (log power) for the fraction of a bin.
#include <cmath>
#include <complex>
#include <span>
#include <stdexcept>
#include <vector>

namespace pourlab::audio_test {

inline void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit reversal
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * 3.14159265358979323846 / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1.0);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const auto u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

/// Welch power spectrum, bins 0..n/2.
inline std::vector<double> welch(std::span<const float> x, std::size_t n) {
  if (x.size() < n) throw std::invalid_argument("welch: fewer samples than one window");
  std::vector<double> power(n / 2 + 1, 0.0);
  std::vector<std::complex<double>> buf(n);
  int segments = 0;
  for (std::size_t start = 0; start + n <= x.size(); start += n / 2, ++segments) {
    for (std::size_t i = 0; i < n; ++i) {
      const double hann = 0.5 - 0.5 * std::cos(2.0 * 3.14159265358979323846 * static_cast<double>(i) / static_cast<double>(n));
      buf[i] = x[start + i] * hann;
    }
    fft(buf);
    for (std::size_t k = 0; k <= n / 2; ++k) power[k] += std::norm(buf[k]);
  }
  for (double& p : power) p /= segments;
  return power;
}

/// The frequency (Hz) of the strongest bin between lo and hi Hz, interpolated.
inline double dominant_hz(std::span<const float> x, int sample_rate, double lo, double hi, std::size_t n = 4096) {
  const auto p = welch(x, n);
  const double bin = static_cast<double>(sample_rate) / static_cast<double>(n);
  std::size_t best = 0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const double f = static_cast<double>(k) * bin;
    if (f < lo || f > hi) continue;
    if (best == 0 || p[k] > p[best]) best = k;
  }
  if (best == 0) return 0;
  const double a = std::log(p[best - 1] + 1e-30), b = std::log(p[best] + 1e-30), c = std::log(p[best + 1] + 1e-30);
  const double denom = a - 2 * b + c;
  const double shift = denom != 0 ? 0.5 * (a - c) / denom : 0.0;
  return (static_cast<double>(best) + shift) * bin;
}

}  // namespace pourlab::audio_test
