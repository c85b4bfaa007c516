#pragma once
// The move of the particle pass (particle_pass.cpp), one block at a time: position Verlet
// (1) in place in the particle arrays, then the spread R(t).
#include <cstddef>
#include <cstdint>

namespace pourlab::liquid {

/// P(t) = 2 P(t-dt) - P(t-2dt) + a, one axis, in place over [0, m): cur becomes the new
/// position and prev the old one.
void verlet_block(float* cur, float* prev, std::size_t m, float a);

/// How many of the block's particles go from height prev[j] to cur[j] through [lo, hi] or
/// end below `low`: a superset of those that need the catch test (zero for most blocks of a
/// falling stream, which then skip it). Branch-free, so it vectorises.
std::size_t count_near(const float* prev, const float* cur, std::size_t m, float lo, float hi, float low);

/// R(t): adds a uniform offset in [-spread, spread]^3 to each particle of the block, from a
/// counter-based hash of (seed, step, slot) -- no generator state, the same on every
/// platform. `first` is the block's first slot in the step's numbering.
void spread_block(float* x, float* y, float* z, std::size_t m, float spread, std::uint64_t seed,
                  std::uint64_t step, std::size_t first);

}  // namespace pourlab::liquid
