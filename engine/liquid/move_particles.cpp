// The move of the particle pass: position Verlet (1), P(t) = 2 P(t-dt) - P(t-dt2) + g dt^2
// (+ R(t)). Each call updates two float arrays of one block in place (and writes the marks)
// and nothing else, so it runs close to the bare loop of the benchmark
// (tests/bench/liquid_bench.cpp: BM_PassMove is 1.3-1.4x BM_BareVerlet, the marks' price).
//
// The loops run from the block's end down, as the pass walks its blocks, so the whole pass
// is one descending stream through each array. The marks are made with SSE2 (every x86-64
// has it): the compiler does not vectorise a float compare into a bit mask, and a scalar
// loop of compares and flag stores cost four times the move itself. The arithmetic is the
// same IEEE operations in the same order as the scalar fallback, so both give the same bits.
#include "liquid/move_particles.hpp"

#include <algorithm>

#if defined(__SSE2__)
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

#if defined(__SSE2__)
/// The marks of four steps y0 -> y1 as the low four bits.
inline unsigned near_bits4(__m128 y0, __m128 y1, __m128 lo, __m128 hi, __m128 low) {
  const __m128 top = _mm_max_ps(y0, y1), bottom = _mm_min_ps(y0, y1);
  const __m128 in_slab = _mm_and_ps(_mm_cmple_ps(bottom, hi), _mm_cmpge_ps(top, lo));
  return static_cast<unsigned>(_mm_movemask_ps(_mm_or_ps(in_slab, _mm_cmplt_ps(y1, low))));
}
#endif

/// The loop of both mark functions: a word (64 particles) at a time from the top, the word
/// built in a register (or-ing each group's bits into memory made every group wait for the
/// last one's store). four(i) marks particles i..i+3 as four bits (SSE2), one(i) one
/// particle (a partial word, or no SSE2).
template <class Four, class One>
void mark_by_words(std::size_t m, std::uint64_t* mask, Four four, One one) {
  for (std::size_t word = mark_words(m); word-- > 0;) {
    const std::size_t first = 64 * word, last = std::min(m, first + 64);
    std::uint64_t bits = 0;
#if defined(__SSE2__)
    if (last - first == 64) {
      for (std::size_t i = last; i > first;) {
        i -= 4;
        bits = bits << 4 | four(i);
      }
      mask[word] = bits;
      continue;
    }
#else
    (void)four;
#endif
    for (std::size_t i = last; i-- > first;) bits |= one(i) << (i - first);
    mask[word] = bits;
  }
}

/// verlet_block on one array with the marks of each step c -> next, four at a time by
/// four(c, next) (low four bits, SSE2) or one at a time by one(c, next).
template <class Four, class One>
void verlet_and_mark(float* __restrict cur, float* __restrict prev, std::size_t m, float a,
                     std::uint64_t* __restrict mask, Four four, One one) {
#if defined(__SSE2__)
  const __m128 av = _mm_set1_ps(a);
  const auto four_moved = [&](std::size_t i) {
    const __m128 c = _mm_loadu_ps(cur + i);
    // 2 c - p + a, in the scalar loop's order (2 c is exact, so c + c is the same).
    const __m128 next = _mm_add_ps(_mm_sub_ps(_mm_add_ps(c, c), _mm_loadu_ps(prev + i)), av);
    _mm_storeu_ps(cur + i, next);
    _mm_storeu_ps(prev + i, c);
    return static_cast<std::uint64_t>(four(c, next));
  };
#else
  (void)four;
  const auto four_moved = [](std::size_t) { return std::uint64_t{0}; };
#endif
  mark_by_words(m, mask, four_moved, [&](std::size_t i) {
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
  for (; i % 4 != 0;) one(--i);
#if defined(__SSE2__)
  // By hand: GCC vectorises the descending loop with two shuffles per vector to reverse
  // the lanes, which an element-wise loop does not need (they cost half the bare loop).
  const __m128 av = _mm_set1_ps(a);
  while (i > 0) {
    i -= 4;
    const __m128 c = _mm_loadu_ps(cur + i);
    _mm_storeu_ps(cur + i, _mm_add_ps(_mm_sub_ps(_mm_add_ps(c, c), _mm_loadu_ps(prev + i)), av));
    _mm_storeu_ps(prev + i, c);
  }
#else
  while (i > 0) one(--i);
#endif
}

void mark_near(const float* __restrict prev, const float* __restrict cur, std::size_t m, const NearTest& near,
               std::uint64_t* __restrict mask) {
  const NearTest n = near;
#if defined(__SSE2__)
  const __m128 lo = _mm_set1_ps(n.lo), hi = _mm_set1_ps(n.hi), low = _mm_set1_ps(n.low);
  const auto four = [&](std::size_t i) {
    return static_cast<std::uint64_t>(near_bits4(_mm_loadu_ps(prev + i), _mm_loadu_ps(cur + i), lo, hi, low));
  };
#else
  const auto four = [](std::size_t) { return std::uint64_t{0}; };
#endif
  mark_by_words(m, mask, four, [&](std::size_t i) { return near_bit(prev[i], cur[i], n); });
}

void verlet_mark_near(float* __restrict cur, float* __restrict prev, std::size_t m, float a, const NearTest& near,
                      std::uint64_t* __restrict mask) {
  const NearTest n = near;
#if defined(__SSE2__)
  const __m128 lo = _mm_set1_ps(n.lo), hi = _mm_set1_ps(n.hi), low = _mm_set1_ps(n.low);
  const auto four = [&](__m128 c, __m128 next) { return near_bits4(c, next, lo, hi, low); };
#else
  const int four = 0;
#endif
  verlet_and_mark(cur, prev, m, a, mask, four, [&](float c, float next) { return near_bit(c, next, n); });
}

void verlet_mark_below(float* __restrict cur, float* __restrict prev, std::size_t m, float a, float low,
                       std::uint64_t* __restrict mask) {
#if defined(__SSE2__)
  const __m128 lowv = _mm_set1_ps(low);
  const auto four = [&](__m128, __m128 next) { return static_cast<unsigned>(_mm_movemask_ps(_mm_cmplt_ps(next, lowv))); };
#else
  const int four = 0;
#endif
  verlet_and_mark(cur, prev, m, a, mask, four, [&](float, float next) { return static_cast<std::uint64_t>(next < low); });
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
