#pragma once
// The world's random numbers: splitmix64 (Steele, Lea, Flood 2014), integer arithmetic only,
// so every platform draws the same sequence. Doubles come from the top 53 bits, which is
// exact in IEEE 754. No std distributions: their output differs between standard libraries.
#include <cstdint>

namespace pourlab::liquid {

/// One splitmix64 scramble: also a good counter-based hash (hash(seed ^ counter)).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

/// Seed of the task script's stream (Lua's math.random) for a world seeded with `seed`: a
/// second splitmix64 stream, apart from the particles', so a script drawing numbers never
/// moves the liquid, and the same seed always gives the script the same numbers.
inline std::uint64_t script_stream_seed(std::uint64_t seed) { return mix64(seed ^ 0x5c1e7a3b9d2f4c61ULL); }

/// Seed of the taps' nozzle points (run_taps.cpp) for a world seeded with `seed`: a stream
/// apart from the particles' so a tap's k-th point does not depend on what else drew.
inline std::uint64_t disc_stream_seed(std::uint64_t seed) { return mix64(seed ^ 0xd15c5eed0f7a9b31ULL); }

/// Uniform in [-1, 1) from a 64-bit hash, using 24 bits (a float's precision).
inline float signed_unit(std::uint64_t h) {
  return static_cast<float>(static_cast<std::int32_t>(h >> 40) - (1 << 23)) * (1.0f / (1 << 23));
}

}  // namespace pourlab::liquid
