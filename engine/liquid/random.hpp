#pragma once
// The world's random streams, all splitmix64 (core/random.hpp), so every platform draws the
// same sequence. The script's stream seed is public (liquid.hpp: script_stream_seed).
#include <cstdint>

#include "core/random.hpp"
#include "liquid/liquid.hpp"

namespace pourlab::liquid {

/// Seed of the taps' nozzle points (run_taps.cpp) for a world seeded with `seed`: a stream
/// apart from the particles' so a tap's k-th point does not depend on what else drew.
inline std::uint64_t disc_stream_seed(std::uint64_t seed) { return mix64(seed ^ 0xd15c5eed0f7a9b31ULL); }

/// Uniform in [-1, 1) from a 64-bit hash, using 24 bits (a float's precision).
inline float signed_unit(std::uint64_t h) {
  return static_cast<float>(static_cast<std::int32_t>(h >> 40) - (1 << 23)) * (1.0f / (1 << 23));
}

}  // namespace pourlab::liquid
