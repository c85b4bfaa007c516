#pragma once
// Falling particles in structure-of-arrays storage: the move loop streams six float arrays
// and nothing else, so it runs at the machine's memory bandwidth (docs/liquid.md).
#include <cstddef>
#include <cstdint>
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
  /// Removes the particles at `gone` (ascending, unique) keeping the others in order: one
  /// streaming pass per array from the first removed slot. Kept in order, the particles stay
  /// sorted by age, so those that land together sit together in memory and the catch stage
  /// touches a few cache lines rather than one per array per particle (swap-remove would
  /// scatter them).
  void remove_sorted(const std::vector<std::uint32_t>& gone) {
    if (gone.empty()) return;
    const auto compact = [&gone](auto& a) {
      std::size_t write = gone[0], next = 0;
      for (std::size_t read = gone[0]; read < a.size(); ++read) {
        if (next < gone.size() && gone[next] == read) {
          ++next;
          continue;
        }
        a[write++] = a[read];
      }
      a.resize(write);
    };
    compact(x); compact(y); compact(z);
    compact(px); compact(py); compact(pz);
    compact(kind); compact(quanta);
  }
  void reserve(std::size_t n) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->reserve(n);
    kind.reserve(n);
    quanta.reserve(n);
  }
};

}  // namespace pourlab::liquid
