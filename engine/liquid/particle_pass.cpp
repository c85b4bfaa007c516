// Stages "move" and "catch" as one streaming pass over the particles.
//
// Moving the particles (a bare Verlet loop over six float arrays) is the machine's limit;
// done as separate stages, catching and removing the ~2.5 % of particles that land each step
// cost several more passes over the same arrays (a filter over the heights, then an ordered
// compaction of eight arrays from the first removed slot on). Here the arrays are walked
// once, a block of kBlock particles at a time: the block is moved in place (it is then in
// cache for what follows), a vectorised compare says whether any of it is near a vessel or
// the floor, the few that are get the catch test, and only blocks with a removal at or
// after them move.
// (Moving into L1 buffers and copying them back cost about 7 % more at 1e6 particles.)
//
// Removal. Particles are stored oldest first and the oldest land first, so the pass walks
// from the youngest end and compacts the survivors towards it: blocks after the last
// removal stay where they are and only the slots before it move (in the `rain` benchmark at
// 1e6 particles and 10 cups about 63 %: the pours' particles that land a few steps after
// birth put the youngest removal there). The live range then starts later
// (Particles::set_head). Order is kept, so the particles stay sorted by age, and every
// particle sees the same operations as in separate stages: the result is the same bit for
// bit, and so is the spread's hash of each particle's slot (numbered from the oldest).
#include <algorithm>
#include <array>
#include <cstring>

#include "liquid/catch_particles.hpp"
#include "liquid/move_particles.hpp"
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

// Blocks of 8192 (six floats of 32 KB each, inside L2), looked at in
// chunks of 64: long enough runs for the prefetcher and few per-block overheads (at 1e6
// particles and 10 cups, 8192 took 12 % less time per step than 2048; 16384 and 32768 no
// less than 8192), short chunks so the particles near a vessel (the oldest, landing, and a
// pour's, which are born together and so sit together) flag few of them.
constexpr std::size_t kBlock = 8192, kChunk = 64;

}  // namespace

void move_and_catch(WorldData& w) {
  prepare_catch(w);
  Particles& p = w.particles;
  const std::size_t n = p.size(), base = p.head;
  const Vec3 a = w.def.gravity * w.dt2;
  const float ax = static_cast<float>(a.x()), ay = static_cast<float>(a.y()), az = static_cast<float>(a.z());
  const float spread = static_cast<float>(w.def.spread);
  const float slab_lo = w.broad.slab_min(), slab_hi = w.broad.slab_max(), low = w.catch_low;
  std::array<unsigned char, kBlock> gone;  // 1: the slot leaves the flight (if any_gone)
  std::size_t write = base + n;  // survivors so far occupy [write, base + n)
  for (std::size_t e = n; e > 0;) {
    const std::size_t m = std::min(kBlock, e), b = e - m;
    e = b;
    const std::size_t s = base + b;  // the block's first slot
    float *const x = p.x.data() + s, *const y = p.y.data() + s, *const z = p.z.data() + s;
    float *const px = p.px.data() + s, *const py = p.py.data() + s, *const pz = p.pz.data() + s;
    verlet_block(x, px, m, ax);
    verlet_block(y, py, m, ay);
    verlet_block(z, pz, m, az);
    if (spread > 0.0f) spread_block(x, y, z, m, spread, w.def.seed, w.steps, b);
    // Is any of the block inside the vessels' slab of heights or below the floor? One
    // vectorised count; most blocks of a falling stream are not.
    bool any_gone = false, cleared = false;
    for (std::size_t c = 0; c < m; c += kChunk) {
      const std::size_t ce = std::min(m, c + kChunk);
      if (count_near(py + c, y + c, ce - c, slab_lo, slab_hi, low) == 0) continue;
      if (!cleared) std::memset(gone.data(), 0, m);
      cleared = true;
      for (std::size_t j = c; j < ce; ++j) {
        const ParticleRef one{x[j], y[j], z[j], px[j], py[j], pz[j], p.kind[s + j], p.quanta[s + j]};
        if (needs_catch_test(w, one) && catch_particle(w, one)) {
          gone[j] = 1;
          any_gone = true;
        }
      }
    }
    if (!any_gone && write == s + m) {
      // Nothing removed from this block on: it is already where it belongs.
      write = s;
      continue;
    }
    // Survivors to just before the write cursor, a run at a time from the young end. For
    // the run [r, j), write >= s + j, so after `write -= len` the target starts at or after
    // s + r: the unread slots [s, s + r) are never overwritten (memmove: the run and its
    // target may overlap).
    const auto shift = [&](auto& a, std::size_t r, std::size_t len) {
      std::memmove(a.data() + write, a.data() + s + r, len * sizeof(a[0]));
    };
    for (std::size_t j = m; j > 0;) {
      if (any_gone && gone[j - 1]) {
        --j;
        continue;
      }
      // The run is [r, j): r is just after the last removal before j, found by memrchr (a
      // vectorised scan; a byte at a time it cost about 5 % of the step at 1e6 particles).
      std::size_t r = 0;
      if (any_gone) {
        const void* last = memrchr(gone.data(), 1, j);
        if (last != nullptr) r = static_cast<std::size_t>(static_cast<const unsigned char*>(last) - gone.data()) + 1;
      }
      const std::size_t len = j - r;
      write -= len;
      if (write != s + r) {
        shift(p.x, r, len); shift(p.y, r, len); shift(p.z, r, len);
        shift(p.px, r, len); shift(p.py, r, len); shift(p.pz, r, len);
        shift(p.kind, r, len); shift(p.quanta, r, len);
      }
      j = r;
    }
  }
  p.set_head(write);
}

}  // namespace pourlab::liquid
