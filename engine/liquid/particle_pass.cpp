// Stages "move" and "catch" as one streaming pass over the particles.
//
// Moving the particles (a bare Verlet loop over six float arrays) is the machine's limit;
// done as separate stages, catching and removing the ~2.5 % of particles that land each step
// cost several more passes over the same arrays. Here the arrays are walked once, a block of
// kBlock particles at a time: the block is moved in place (it is then in cache for what
// follows), the move of the heights also marks (a bit per particle, in vectors) the particles
// whose step passes through the vessels' slab of heights or ends below the floor, a
// branch-free filter four at a time keeps those that may touch a vessel's cell or land,
// and only those get the catch test: the other nine tenths of a falling stream cost
// nothing beyond the move.
//
// Removal is swap-remove (particles.hpp): the slot of a particle that leaves the flight
// takes the last live particle. The pass walks from the last slot down, blocks and the
// candidates within a block in descending order, so that last particle has always been
// moved and tested already (every slot above the one being tested has been), and each
// particle is moved and tested exactly once.
//
// This is the pass of the general flight. The columns, particles falling straight down
// beside every vessel, are the slots above it, with a pass of their own before it
// (column_particles.cpp): their heights alone move, and they need only the landing test.
#include <algorithm>
#include <array>
#include <cstdint>

#include "liquid/catch_particles.hpp"
#include "liquid/move_particles.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

constexpr std::size_t kBlock = kPassBlock;
// A candidate: its slot in the block, and whether the filter found a vessel it may touch.
constexpr std::uint32_t kSlot = 0x7fffffff, kTouch = 0x80000000;

/// One block's six arrays, from its first slot.
struct Block {
  const float *x, *y, *z, *px, *py, *pz;
};

/// The pass's first filter, branch-free: lists in `candidate` (kSlot | kTouch, ascending)
/// the marked slots of the block whose path may touch a vessel's cell or ends below the
/// floor, and returns how many. A branch per marked particle on whether it needs the test
/// mispredicted about one time in three. The marks are listed first (for_each_mark), then
/// filtered four at a time. `marked` has room for m + 4 slots.
std::size_t filter_marks(const BroadPhase& broad, const NearTest& near, const Block& b, std::size_t m,
                         const std::uint64_t* mask, std::uint32_t* marked, std::uint32_t* candidate) {
  if (!broad.has_cells()) return list_landings(mask, m, b.y, near.low, candidate);  // no vessel
  std::size_t count = 0, marked_count = 0;
  for_each_mark(mask, m, [&](std::uint32_t j) { marked[marked_count++] = j; });
  for (std::size_t k = marked_count; k % 4 != 0; ++k) marked[k] = marked[marked_count - 1];  // answers unused
  for (std::size_t g = 0; g < marked_count; g += 4) {
    const unsigned touch = broad.cell_may_touch4(b.px, b.py, b.pz, b.x, b.y, b.z, marked + g);
    for (std::size_t k = 0; k < 4 && g + k < marked_count; ++k) {
      const std::uint32_t j = marked[g + k], t = (touch >> k) & 1u;
      candidate[count] = j | t << 31;
      count += (b.y[j] < near.low) | t;
    }
  }
  return count;
}

}  // namespace

void move_and_catch(WorldData& w) {
  prepare_catch(w);
  sort_columns(w);
  // The columns first: a hole in the general flight then takes the general flight's top
  // particle, and that slot the (moved) top column.
  std::size_t end = move_columns(w);  // live slots are [0, end)
  Particles& p = w.particles;
  const std::size_t n = p.column_start;  // the general flight is [0, n)
  const Vec3 a = w.def.gravity * w.dt2;
  const float ax = static_cast<float>(a.x()), ay = static_cast<float>(a.y()), az = static_cast<float>(a.z());
  const float spread = static_cast<float>(w.def.spread);
  const NearTest near{w.broad.slab_min(), w.broad.slab_max(), w.catch_low};
  // About 65 KB of the stack for a block's marks and lists.
  std::array<std::uint64_t, mark_words(kBlock)> mask;
  std::array<std::uint32_t, kBlock + 4> marked;  // slots within the block, padded to fours
  std::array<std::uint32_t, kBlock> candidate;   // kSlot | kTouch
  std::size_t top = n;  // live general flight is [0, top)
  for (std::size_t e = n; e > 0;) {
    const std::size_t m = std::min(kBlock, e), s = e - m;  // the block is [s, s + m)
    e = s;
    float *const x = p.x.data() + s, *const y = p.y.data() + s, *const z = p.z.data() + s;
    float *const px = p.px.data() + s, *const py = p.py.data() + s, *const pz = p.pz.data() + s;
    verlet_block(x, px, m, ax);
    verlet_block(z, pz, m, az);
    if (spread > 0.0f) {
      verlet_block(y, py, m, ay);
      spread_block(x, y, z, m, spread, w.def.seed, w.steps, s);
      mark_near(py, y, m, near, mask.data());
    } else {
      verlet_mark_near(y, py, m, ay, near, mask.data());
    }
    const std::size_t count =
        filter_marks(w.broad, near, {x, y, z, px, py, pz}, m, mask.data(), marked.data(), candidate.data());
    // Then the catch test proper, descending (see the top of the file): the candidates
    // backwards. A candidate the filter cleared of every vessel is only below the floor or
    // the kill height: it needs no more than the removal (most of a rain's landings).
    for (std::size_t c = count; c-- > 0;) {
      const std::size_t i = s + (candidate[c] & kSlot);
      const ParticleRef one{p.x[i], p.y[i], p.z[i], p.px[i], p.py[i], p.pz[i], p.kind_of(i), p.quanta_of(i)};
      const bool gone = (candidate[c] & kTouch) != 0 ? catch_particle(w, one) : remove_below(w, one);
      if (!gone) continue;
      if (i != --top) p.copy(top, i);
      if (--end != top) p.copy_column(end, top);  // the columns start one slot lower
    }
  }
  p.column_start = top;
  p.truncate(end);
  w.classified = end;
}

}  // namespace pourlab::liquid
