#pragma once
// Falling particles in structure-of-arrays storage: the move streams six float arrays and
// nothing else, so it runs at the machine's memory bandwidth (docs/liquid.md).
//
// The live particles are the slots [head, end) of the arrays, oldest first (taps and pours
// append). The oldest land first, so the particle pass (particle_pass.cpp) compacts the
// survivors towards the end and moves only the slots before the last removal; the freed
// front is given back by a rebase once it is as large as the live part (each slot moved once
// per removal on average).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::liquid {

struct Particles {
  // Position at t (x, y, z) and at t - dt (px, py, pz): position Verlet needs no velocity.
  std::vector<float> x, y, z, px, py, pz;
  std::vector<KindId> kind;
  std::vector<Quanta> quanta;
  std::size_t head = 0;  // first live slot

  std::size_t size() const { return x.size() - head; }
  void push(const Vec3& p, const Vec3& prev, KindId k, Quanta q) {
    x.push_back(static_cast<float>(p.x()));
    y.push_back(static_cast<float>(p.y()));
    z.push_back(static_cast<float>(p.z()));
    px.push_back(static_cast<float>(prev.x()));
    py.push_back(static_cast<float>(prev.y()));
    pz.push_back(static_cast<float>(prev.z()));
    kind.push_back(k);
    quanta.push_back(q);
  }
  /// Appends `k` slots (zeroed) and returns the first: a tap's births of one step are
  /// written into them with set(), one resize per array instead of eight push_backs each.
  std::size_t grow(std::size_t k) {
    const std::size_t first = x.size();
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->resize(first + k);
    kind.resize(first + k);
    quanta.resize(first + k);
    return first;
  }
  /// Writes slot `i` (from grow()) as push() would have.
  void set(std::size_t i, const Vec3& p, const Vec3& prev, KindId k, Quanta q) {
    x[i] = static_cast<float>(p.x());
    y[i] = static_cast<float>(p.y());
    z[i] = static_cast<float>(p.z());
    px[i] = static_cast<float>(prev.x());
    py[i] = static_cast<float>(prev.y());
    pz[i] = static_cast<float>(prev.z());
    kind[i] = k;
    quanta[i] = q;
  }
  /// The live particles now start at slot `new_head` (the ones before it left the flight).
  void set_head(std::size_t new_head) {
    head = new_head;
    if (head < 4096 || head < size()) return;
    const auto rebase = [this](auto& a) {
      std::memmove(a.data(), a.data() + head, (a.size() - head) * sizeof(a[0]));
      a.resize(a.size() - head);
    };
    rebase(x); rebase(y); rebase(z);
    rebase(px); rebase(py); rebase(pz);
    rebase(kind); rebase(quanta);
    head = 0;
  }
  void reserve(std::size_t n) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->reserve(head + n);
    kind.reserve(head + n);
    quanta.reserve(head + n);
  }
};

}  // namespace pourlab::liquid
