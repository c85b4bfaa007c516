// The columns of the particle pass: particles falling straight down beside every vessel.
//
// A particle whose x and z did not change last step (x == px, z == pz), under vertical
// gravity and without the spread R, keeps them exactly: Verlet gives 2x - x + 0 = x, bit for
// bit for any x != 0 (2x is exact, and 2x - x is exact by Sterbenz's lemma). If its (x, z)
// also lies outside the box around its grid cell's vessels (BroadPhase::column_clear), the
// catch test can never find a vessel for it, at any height, while the grid stands: all it
// needs is its height moved and the landing test. A stream from a tap falls like that
// beside the cups, which was most of the `rain` benchmark's particles: moved by y alone
// they cost two float arrays a step instead of six, and no catch filter. They are the top
// slots of the particle arrays (particles.hpp), and their px and pz are not kept (they are
// their x and z), so a removal among them writes four of the hole's six float arrays, and
// of those only x and z are cold (the move has just touched y and py; a usual particle's
// kind and quanta are not written, particles.hpp).
//
// The motion is the general pass's, bit for bit (tests/liquid/column_particles_test.cpp
// steps worlds with WorldDef::vertical_columns on and off side by side): only the slots
// differ. The columns are sorted before each pass against that step's grid: what was
// appended since the last pass (taps, pours, emit_particle), and everything when the grid
// changed (a vessel moved, came or went), so a cup carried under a stream takes its
// particles back into the general flight before it can reach them.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "liquid/catch_particles.hpp"
#include "liquid/move_particles.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

/// Can the world have columns at all: the shortcut on, no spread, and gravity that moves
/// no particle sideways (its x and z terms of the move are +0 in float).
bool columns_allowed(const WorldData& w) {
  const Vec3 a = w.def.gravity * w.dt2;
  return w.def.vertical_columns && w.def.spread == 0.0 && static_cast<float>(a.x()) == 0.0f &&
         static_cast<float>(a.z()) == 0.0f;
}

/// Is a particle at (x, z) that does not move sideways a column against the current grid?
/// (x != 0 and z != 0: for a zero, 2x - x + 0 can turn -0 into +0, so the general pass
/// could change its bits.)
inline bool clear_column(const WorldData& w, float x, float z) {
  return (x != 0.0f) & (z != 0.0f) & w.broad.column_clear(x, z);
}

/// Does general slot i qualify as a column: it did not move sideways, and is clear?
inline bool qualifies(const WorldData& w, std::size_t i) {
  const Particles& p = w.particles;
  return (p.x[i] == p.px[i]) & (p.z[i] == p.pz[i]) & clear_column(w, p.x[i], p.z[i]);
}

/// The answer for slot i: qualifies if it is `fresh` (appended since the last pass),
/// clear_column for a column (which has not moved sideways).
inline bool answer_of(const WorldData& w, std::size_t i, bool fresh) {
  return fresh ? qualifies(w, i) : clear_column(w, w.particles.x[i], w.particles.z[i]);
}

/// answer_of for the four slots [i, i + 4) as the low four bits: the same compares lane
/// by lane with SSE2.
inline unsigned answers4(const WorldData& w, std::size_t i, bool fresh) {
#if defined(__SSE2__)
  const Particles& p = w.particles;
  const __m128 x = _mm_loadu_ps(p.x.data() + i), z = _mm_loadu_ps(p.z.data() + i), zero = _mm_setzero_ps();
  __m128 ok = _mm_and_ps(_mm_cmpneq_ps(x, zero), _mm_cmpneq_ps(z, zero));
  if (fresh)
    ok = _mm_and_ps(ok, _mm_and_ps(_mm_cmpeq_ps(x, _mm_loadu_ps(p.px.data() + i)),
                                   _mm_cmpeq_ps(z, _mm_loadu_ps(p.pz.data() + i))));
  return static_cast<unsigned>(_mm_movemask_ps(ok)) & w.broad.column_clear4(p.x.data() + i, p.z.data() + i);
#else
  unsigned bits = 0;
  for (std::size_t k = 0; k < 4; ++k) bits |= static_cast<unsigned>(answer_of(w, i + k, fresh)) << k;
  return bits;
#endif
}

/// answer[i - from] for the slots [from, to), four at a time.
void ask(const WorldData& w, std::size_t from, std::size_t to, bool fresh, std::uint8_t* answer) {
  std::size_t i = from;
  for (; i + 4 <= to; i += 4) {
    const unsigned bits = answers4(w, i, fresh);
    for (std::size_t k = 0; k < 4; ++k) answer[i - from + k] = static_cast<std::uint8_t>(bits >> k & 1u);
  }
  for (; i < to; ++i) answer[i - from] = answer_of(w, i, fresh);
}

}  // namespace

void sort_columns(WorldData& w) {
  Particles& p = w.particles;
  const std::size_t n = p.size();
  // Slots from `appended` up came since the last pass (their px and pz are real); below it
  // down to column_start are the columns (whose px and pz are not kept).
  const std::size_t appended = std::max(w.classified, p.column_start);
  const auto leave_columns = [&p](std::size_t i) {  // i is a column becoming general
    p.px[i] = p.x[i];
    p.pz[i] = p.z[i];
  };
  if (!columns_allowed(w)) {
    for (std::size_t i = p.column_start; i < appended; ++i) leave_columns(i);
    p.column_start = n;  // every slot is general flight now
    w.columns_grid = ~std::uint64_t{0};
    w.classified = n;
    return;
  }
  std::size_t first = appended;
  if (w.columns_grid != w.broad.generation()) {
    // A new grid: a general particle may now be beside every vessel, a column over one's
    // cell. Descending, so the slot swapped in from the general flight's top was already
    // found not to qualify; then every column is looked at again below.
    for (std::size_t i = p.column_start; i-- > 0;)
      if (qualifies(w, i)) p.swap(i, --p.column_start);
    w.columns_grid = w.broad.generation();
    first = p.column_start;
  }
  // The answers first, without a branch, so that one particle's cell lookup need not wait
  // for the last one's (asked and acted on one at a time, this was a tenth of the step in
  // `rain`). Then ascending, so the slot swapped in from the columns' bottom was already
  // found to qualify; a swap leaves the slots above it, and their answers, as they were.
  // (Most of a tap's stream qualifies and stays where it was appended.) A column looked
  // at again is asked only where it is: it has not moved sideways.
  std::vector<std::uint8_t>& answer = w.scratch_answers;
  answer.resize(n - first);
  ask(w, first, appended, false, answer.data());
  ask(w, appended, n, true, answer.data() + (appended - first));
  for (std::size_t i = first; i < n; ++i) {
    if (answer[i - first] != 0) continue;
    const std::size_t to = p.column_start++;
    p.swap(i, to);
    if (i < appended) leave_columns(to);
  }
  w.classified = n;
}

std::size_t move_columns(WorldData& w) {
  Particles& p = w.particles;
  constexpr std::size_t kBlock = kPassBlock;
  const float ay = static_cast<float>(w.def.gravity.y() * w.dt2);
  const float low = w.catch_low;  // a column can only land
  std::array<std::uint64_t, mark_words(kBlock)> mask;
  std::array<std::uint32_t, kBlock> candidate;
  const std::size_t first = p.column_start;
  std::size_t end = p.size();  // live columns are [first, end)
  w.stats.columns = end - first;
  for (std::size_t e = end; e > first;) {
    const std::size_t m = std::min(kBlock, e - first), s = e - m;  // the block is [s, s + m)
    e = s;
    float *const y = p.y.data() + s;
    verlet_mark_below(y, p.py.data() + s, m, ay, low, mask.data());
    std::size_t count = 0;  // the marks are the landings
    for_each_mark(mask.data(), m, [&](std::uint32_t j) { candidate[count++] = j; });
    // A removal refills x and z at the hole, which the move did not touch (and, for the
    // rare odd particle, its kind and quanta): ask for those lines together.
    for (std::size_t c = 0; c < count; ++c) {
      const std::size_t i = s + candidate[c];
      __builtin_prefetch(p.x.data() + i, 1);
      __builtin_prefetch(p.z.data() + i, 1);
    }
    // Descending, as the general pass: the top column, which fills a hole, has been moved
    // already.
    for (std::size_t c = count; c-- > 0;) {
      const std::size_t i = s + candidate[c];
      // (A column's previous x and z are its x and z; remove_below reads neither.)
      const ParticleRef one{p.x[i], p.y[i], p.z[i], p.x[i], p.py[i], p.z[i], p.kind_of(i), p.quanta_of(i)};
      if (remove_below(w, one) && i != --end) p.copy_column(end, i);
    }
  }
  return end;
}

}  // namespace pourlab::liquid
