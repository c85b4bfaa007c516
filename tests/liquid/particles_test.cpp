// The particle arrays (particles.hpp): the `odd` bits that let a removal skip the kind and
// quanta of a usual particle always agree with the arrays, whatever the copies, swaps,
// appends and truncations, and the arrays always hold each slot's true kind and quanta.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "liquid/liquid.hpp"
#include "liquid/particles.hpp"
#include "liquid/random.hpp"

namespace pourlab::liquid {
namespace {

/// What a slot holds, kept beside the arrays without any shortcut.
struct Slot {
  float x, y, z, px, py, pz;
  KindId kind;
  Quanta quanta;
};

Slot read(const Particles& p, std::size_t i) {
  return {p.x[i], p.y[i], p.z[i], p.px[i], p.py[i], p.pz[i], p.kind[i], p.quanta[i]};
}

TEST(Particles, OddBitsAgreeWithTheArraysThroughEveryOperation) {
  constexpr Quanta kUsual = 100000000;
  Rng rng(11);
  Particles p;
  p.usual_quanta = kUsual;
  std::vector<Slot> model;
  std::size_t odd_seen = 0, usual_seen = 0;
  const auto fresh = [&] {
    const double r = rng.uniform();
    // Mostly usual; some of another kind, some of a smaller quanta (a flushed pour), some
    // of both.
    const KindId k = r < 0.85 ? 0 : r < 0.9 ? 2 : r < 0.95 ? 0 : 1;
    const Quanta q = r < 0.9 ? kUsual : r < 0.95 ? 12345 : 777;
    const auto f = [&] { return static_cast<float>(rng.uniform(-10, 10)); };
    return Slot{f(), f(), f(), f(), f(), f(), k, q};
  };
  for (int op = 0; op < 20000; ++op) {
    const double r = rng.uniform();
    const std::size_t n = model.size();
    const auto pick = [&] { return static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)); };
    if (r < 0.15 || n < 2) {  // append one
      const Slot s = fresh();
      p.push(Vec3(s.x, s.y, s.z), Vec3(s.px, s.py, s.pz), s.kind, s.quanta);
      model.push_back(s);
    } else if (r < 0.3) {  // several at once as a tap does, with one kind and quanta
      const std::size_t k = 1 + static_cast<std::size_t>(rng.uniform() * 150);
      const std::size_t first = p.grow(k);
      const Slot payload = fresh();
      for (std::size_t i = 0; i < k; ++i) {
        Slot s = fresh();
        p.set(first + i, Vec3(s.x, s.y, s.z), Vec3(s.px, s.py, s.pz), s.kind, s.quanta);
        s.kind = payload.kind;
        s.quanta = payload.quanta;
        model.push_back(s);
      }
      p.set_payload(first, k, payload.kind, payload.quanta);
    } else if (r < 0.5) {  // swap-remove, as the general pass does
      const std::size_t i = pick();
      if (i != n - 1) p.copy(n - 1, i);
      p.truncate(n - 1);
      model[i] = model[n - 1];
      model.pop_back();
    } else if (r < 0.65) {  // a column's move into a hole: px and pz are not copied
      const std::size_t from = pick(), to = pick();
      p.copy_column(from, to);
      const Slot keep = model[to];
      model[to] = model[from];
      model[to].px = keep.px;
      model[to].pz = keep.pz;
    } else if (r < 0.9) {
      const std::size_t i = pick(), j = pick();
      p.swap(i, j);
      std::swap(model[i], model[j]);
    } else {
      const std::size_t keep = n - static_cast<std::size_t>(rng.uniform() * static_cast<double>(n / 4));
      p.truncate(keep);
      model.resize(keep);
    }
    ASSERT_EQ(p.size(), model.size());
    // Spot checks every step, everything now and then.
    const std::size_t first = op % 50 == 0 ? 0 : (model.empty() ? 0 : pick() % model.size());
    const std::size_t last = op % 50 == 0 ? model.size() : std::min(model.size(), first + 3);
    for (std::size_t i = first; i < last; ++i) {
      const Slot got = read(p, i), want = model[i];
      ASSERT_EQ(got.x, want.x) << "op " << op << " slot " << i;
      ASSERT_EQ(got.pz, want.pz) << "op " << op << " slot " << i;
      ASSERT_EQ(got.kind, want.kind) << "op " << op << " slot " << i;
      ASSERT_EQ(got.quanta, want.quanta) << "op " << op << " slot " << i;
      ASSERT_EQ(p.kind_of(i), want.kind) << "op " << op << " slot " << i;
      ASSERT_EQ(p.quanta_of(i), want.quanta) << "op " << op << " slot " << i;
      const bool odd = want.kind != 0 || want.quanta != kUsual;
      ASSERT_EQ(p.is_odd(i), odd) << "op " << op << " slot " << i;
      (odd ? odd_seen : usual_seen)++;
    }
  }
  EXPECT_GT(odd_seen, 1000u);  // both cases were exercised
  EXPECT_GT(usual_seen, 10000u);
}

}  // namespace
}  // namespace pourlab::liquid
