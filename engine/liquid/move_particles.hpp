#pragma once
// The move of the particle pass (particle_pass.cpp), one block at a time: position Verlet
// (1) in place in the particle arrays, the spread R(t), and the marks of the particles that
// need the catch test.
#include <cstddef>
#include <cstdint>

namespace pourlab::liquid {

/// Which heights make a particle a candidate for the catch test: a step from height y0 to
/// y1 that passes through the vessels' slab [lo, hi], or ends below `low` (the floor or the
/// kill height).
struct NearTest {
  float lo, hi, low;
};

/// P(t) = 2 P(t-dt) - P(t-2dt) + a, one axis, in place over [0, m): cur becomes the new
/// position and prev the old one.
void verlet_block(float* cur, float* prev, std::size_t m, float a);

/// Particles per block of the pass: the block's six float arrays (192 KB) stay in L2 between
/// its move and its catch tests. At 1e6 particles and 10 cups 8192 was 4-9 % faster than
/// 2048 (fewer restarts of the hardware prefetcher's streams per particle), 16384 no faster
/// (taskset -c 0 build/bin/liquid_bench --benchmark_filter='BM_WorldStep/1000000/(0|10)$').
constexpr std::size_t kPassBlock = 8192;

/// Words of marks for a block of m particles.
constexpr std::size_t mark_words(std::size_t m) { return (m + 63) / 64; }

/// Bit j % 64 of mask[j / 64] = 1 if the step prev[j] -> cur[j] is near (NearTest), else 0
/// (all mark_words(m) words are written): a superset of the particles that need the catch
/// test (none for most of a falling stream).
void mark_near(const float* prev, const float* cur, std::size_t m, const NearTest& near, std::uint64_t* mask);

/// Calls f(j) for each slot j of a block of m particles whose mark is set, ascending
/// (clearing the lowest bit, bits & (bits - 1), keeps the loop's chain to one instruction).
template <class F>
void for_each_mark(const std::uint64_t* mask, std::size_t m, F&& f) {
  for (std::size_t word = 0; word < mark_words(m); ++word)
    for (std::uint64_t bits = mask[word]; bits != 0; bits &= bits - 1)
      f(static_cast<std::uint32_t>(64 * word + static_cast<std::size_t>(__builtin_ctzll(bits))));
}

/// Lists in `candidate` the marked slots j of a block whose new height y[j] is below `low`
/// (the landings: with no vessel to test, the only marks that need a look), without a
/// branch, and returns how many.
inline std::size_t list_landings(const std::uint64_t* mask, std::size_t m, const float* y, float low,
                                 std::uint32_t* candidate) {
  std::size_t count = 0;
  for_each_mark(mask, m, [&](std::uint32_t j) {
    candidate[count] = j;
    count += y[j] < low;
  });
  return count;
}

/// verlet_block on the heights and mark_near of the result in one loop (no spread).
void verlet_mark_near(float* cur, float* prev, std::size_t m, float a, const NearTest& near, std::uint64_t* mask);

/// verlet_block on the heights with the marks of the landings alone (new height below
/// `low`): the columns' move (column_particles.cpp), which has no slab to test. Half the
/// operations of verlet_mark_near.
void verlet_mark_below(float* cur, float* prev, std::size_t m, float a, float low, std::uint64_t* mask);

/// R(t): adds a uniform offset in [-spread, spread]^3 to each particle of the block, from a
/// counter-based hash of (seed, step, slot) -- no generator state, the same on every
/// platform. `first` is the block's first slot.
void spread_block(float* x, float* y, float* z, std::size_t m, float spread, std::uint64_t seed,
                  std::uint64_t step, std::size_t first);

}  // namespace pourlab::liquid
