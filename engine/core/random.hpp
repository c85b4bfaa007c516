#pragma once
// Random numbers that are the same on every platform: splitmix64 (Steele, Lea, Flood,
// "Fast splittable pseudorandom number generators", OOPSLA 2014), integer arithmetic only.
// Doubles come from the top 53 bits, which is exact in IEEE 754. No std distributions:
// their output differs between standard libraries.
#include <cstdint>

namespace pourlab {

/// One splitmix64 scramble: also a good counter-based hash (hash(seed ^ counter)).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// A splitmix64 stream: the state advances by the golden-ratio increment, each draw is the
/// scramble of the new state.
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

}  // namespace pourlab
