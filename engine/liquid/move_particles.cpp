// The move of the particle pass: position Verlet (1), P(t) = 2 P(t-dt) - P(t-dt2) + g dt^2
// (+ R(t)). Each call updates two float arrays of one block in place (and writes the marks)
// and nothing else, so it runs close to the bare loop of the benchmark
// (tests/bench/liquid_bench.cpp: BM_PassMove is 1.3-1.4x BM_BareVerlet, the marks' price).
//
// The loops run from the block's end down, as the pass walks its blocks, so the whole pass
// is one descending stream through each array. The marks are made with vectors (AVX in an
// x86-64-v3 build, else SSE2, which every x86-64 has): the compiler does not vectorise a
// float compare into a bit mask, and a scalar loop of compares and flag stores cost four
// times the move itself. The arithmetic is the same IEEE operations in the same order as
// the scalar fallback, so all give the same bits.
#include "liquid/move_particles.hpp"

#include <algorithm>

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "liquid/random.hpp"

namespace pourlab::liquid {

namespace {

/// The mark of one step y0 -> y1, without branches.
inline std::uint64_t near_bit(float y0, float y1, const NearTest& n) {
  const float top = y0 > y1 ? y0 : y1, bottom = y0 < y1 ? y0 : y1;
  return static_cast<std::uint64_t>(((bottom <= n.hi) & (top >= n.lo)) | (y1 < n.low));
}

#if defined(__AVX__) || defined(__SSE2__)
#define POURLAB_LANES 1
/// The vector the kernels work in: eight floats with AVX (an x86-64-v3 build,
/// cmake/x86_64_level.cmake), four with SSE2 (every x86-64). The same IEEE operations lane
/// by lane either way, so the same bits as the scalar loops.
struct Lanes {
#if defined(__AVX__)
  using V = __m256;
  static constexpr std::size_t n = 8;
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static V set1(float a) { return _mm256_set1_ps(a); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V min(V a, V b) { return _mm256_min_ps(a, b); }
  static V max(V a, V b) { return _mm256_max_ps(a, b); }
  static V le(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static V ge(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
  static V lt(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static V both(V a, V b) { return _mm256_and_ps(a, b); }
  static V either(V a, V b) { return _mm256_or_ps(a, b); }
  static unsigned bits(V v) { return static_cast<unsigned>(_mm256_movemask_ps(v)); }
#else
  using V = __m128;
  static constexpr std::size_t n = 4;
  static V load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, V v) { _mm_storeu_ps(p, v); }
  static V set1(float a) { return _mm_set1_ps(a); }
  static V add(V a, V b) { return _mm_add_ps(a, b); }
  static V sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V min(V a, V b) { return _mm_min_ps(a, b); }
  static V max(V a, V b) { return _mm_max_ps(a, b); }
  static V le(V a, V b) { return _mm_cmple_ps(a, b); }
  static V ge(V a, V b) { return _mm_cmpge_ps(a, b); }
  static V lt(V a, V b) { return _mm_cmplt_ps(a, b); }
  static V both(V a, V b) { return _mm_and_ps(a, b); }
  static V either(V a, V b) { return _mm_or_ps(a, b); }
  static unsigned bits(V v) { return static_cast<unsigned>(_mm_movemask_ps(v)); }
#endif
  /// 2 c - p + a, in the scalar loop's order (2 c is exact, so c + c is the same).
  static V verlet(V c, V p, V a) { return add(sub(add(c, c), p), a); }
};

/// The marks of Lanes::n steps y0 -> y1 as the low bits.
inline unsigned near_bits(Lanes::V y0, Lanes::V y1, Lanes::V lo, Lanes::V hi, Lanes::V low) {
  using L = Lanes;
  const L::V in_slab = L::both(L::le(L::min(y0, y1), hi), L::ge(L::max(y0, y1), lo));
  return L::bits(L::either(in_slab, L::lt(y1, low)));
}
#endif

/// The loop of the mark functions: a word (64 particles) at a time from the top, the word
/// built in a register (or-ing each group's bits into memory made every group wait for the
/// last one's store). group(i) marks particles i..i+Lanes::n-1 as that many bits, one(i) one
/// particle (a partial word, or no vectors).
template <class Group, class One>
void mark_by_words(std::size_t m, std::uint64_t* mask, Group group, One one) {
  for (std::size_t word = mark_words(m); word-- > 0;) {
    const std::size_t first = 64 * word, last = std::min(m, first + 64);
    std::uint64_t bits = 0;
#if defined(POURLAB_LANES)
    if (last - first == 64) {
      for (std::size_t i = last; i > first;) {
        i -= Lanes::n;
        bits = bits << Lanes::n | group(i);
      }
      mask[word] = bits;
      continue;
    }
#else
    (void)group;
#endif
    for (std::size_t i = last; i-- > first;) bits |= one(i) << (i - first);
    mask[word] = bits;
  }
}

/// verlet_block on one array with the marks of each step c -> next, a vector at a time by
/// group(c, next) (low bits) or one at a time by one(c, next).
template <class Group, class One>
void verlet_and_mark(float* __restrict cur, float* __restrict prev, std::size_t m, float a,
                     std::uint64_t* __restrict mask, Group group, One one) {
#if defined(POURLAB_LANES)
  const Lanes::V av = Lanes::set1(a);
  const auto moved = [&](std::size_t i) {
    const Lanes::V c = Lanes::load(cur + i);
    const Lanes::V next = Lanes::verlet(c, Lanes::load(prev + i), av);
    Lanes::store(cur + i, next);
    Lanes::store(prev + i, c);
    return static_cast<std::uint64_t>(group(c, next));
  };
#else
  (void)group;
  const auto moved = [](std::size_t) { return std::uint64_t{0}; };
#endif
  mark_by_words(m, mask, moved, [&](std::size_t i) {
    const float c = cur[i];
    const float next = 2.0f * c - prev[i] + a;
    cur[i] = next;
    prev[i] = c;
    return static_cast<std::uint64_t>(one(c, next));
  });
}

}  // namespace

void verlet_block(float* __restrict cur, float* __restrict prev, std::size_t m, float a) {
  std::size_t i = m;
  const auto one = [&](std::size_t j) {
    const float c = cur[j];
    cur[j] = 2.0f * c - prev[j] + a;
    prev[j] = c;
  };
#if defined(POURLAB_LANES)
  // By hand: GCC vectorises the descending loop with two shuffles per vector to reverse
  // the lanes, which an element-wise loop does not need (they cost half the bare loop).
  for (; i % Lanes::n != 0;) one(--i);
  const Lanes::V av = Lanes::set1(a);
  while (i > 0) {
    i -= Lanes::n;
    const Lanes::V c = Lanes::load(cur + i);
    Lanes::store(cur + i, Lanes::verlet(c, Lanes::load(prev + i), av));
    Lanes::store(prev + i, c);
  }
#else
  while (i > 0) one(--i);
#endif
}

void mark_near(const float* __restrict prev, const float* __restrict cur, std::size_t m, const NearTest& near,
               std::uint64_t* __restrict mask) {
  const NearTest n = near;
#if defined(POURLAB_LANES)
  const Lanes::V lo = Lanes::set1(n.lo), hi = Lanes::set1(n.hi), low = Lanes::set1(n.low);
  const auto group = [&](std::size_t i) {
    return static_cast<std::uint64_t>(near_bits(Lanes::load(prev + i), Lanes::load(cur + i), lo, hi, low));
  };
#else
  const auto group = [](std::size_t) { return std::uint64_t{0}; };
#endif
  mark_by_words(m, mask, group, [&](std::size_t i) { return near_bit(prev[i], cur[i], n); });
}

void verlet_mark_near(float* __restrict cur, float* __restrict prev, std::size_t m, float a, const NearTest& near,
                      std::uint64_t* __restrict mask) {
  const NearTest n = near;
#if defined(POURLAB_LANES)
  const Lanes::V lo = Lanes::set1(n.lo), hi = Lanes::set1(n.hi), low = Lanes::set1(n.low);
  const auto group = [&](Lanes::V c, Lanes::V next) { return near_bits(c, next, lo, hi, low); };
#else
  const int group = 0;
#endif
  verlet_and_mark(cur, prev, m, a, mask, group, [&](float c, float next) { return near_bit(c, next, n); });
}

void verlet_mark_below(float* __restrict cur, float* __restrict prev, std::size_t m, float a, float low,
                       std::uint64_t* __restrict mask) {
#if defined(POURLAB_LANES)
  const Lanes::V lowv = Lanes::set1(low);
  const auto group = [&](Lanes::V, Lanes::V next) { return Lanes::bits(Lanes::lt(next, lowv)); };
#else
  const int group = 0;
#endif
  verlet_and_mark(cur, prev, m, a, mask, group, [&](float, float next) { return static_cast<std::uint64_t>(next < low); });
}

void spread_block(float* x, float* y, float* z, std::size_t m, float spread, std::uint64_t seed,
                  std::uint64_t step, std::size_t first) {
  const std::uint64_t base = mix64(seed ^ (step * 0x9e3779b97f4a7c15ULL));
  for (std::size_t i = 0; i < m; ++i) {
    const std::uint64_t h = mix64(base + first + i);
    x[i] += spread * signed_unit(h);
    y[i] += spread * signed_unit(h << 21);
    z[i] += spread * signed_unit(h << 42);
  }
}

}  // namespace pourlab::liquid
