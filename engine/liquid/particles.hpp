#pragma once
// Falling particles in structure-of-arrays storage: the move loop streams six float arrays
// and nothing else, so it runs at the machine's memory bandwidth (docs/liquid.md).
#include <cstddef>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::liquid {

struct Particles {
  // Position at t (x, y, z) and at t - dt (px, py, pz): position Verlet needs no velocity.
  std::vector<float> x, y, z, px, py, pz;
  std::vector<KindId> kind;
  std::vector<Quanta> quanta;

  std::size_t size() const { return x.size(); }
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
  /// Removes particle i by moving the last one into its place (order changes, but the same
  /// way on every run: deterministic).
  void swap_remove(std::size_t i) {
    const std::size_t last = size() - 1;
    x[i] = x[last]; y[i] = y[last]; z[i] = z[last];
    px[i] = px[last]; py[i] = py[last]; pz[i] = pz[last];
    kind[i] = kind[last]; quanta[i] = quanta[last];
    x.pop_back(); y.pop_back(); z.pop_back();
    px.pop_back(); py.pop_back(); pz.pop_back();
    kind.pop_back(); quanta.pop_back();
  }
  void reserve(std::size_t n) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->reserve(n);
    kind.reserve(n);
    quanta.reserve(n);
  }
};

}  // namespace pourlab::liquid
