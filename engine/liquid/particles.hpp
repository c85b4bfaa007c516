#pragma once
// Falling particles in structure-of-arrays storage: the move streams six float arrays and
// nothing else, so it runs at the machine's memory bandwidth (docs/liquid.md).
//
// The live particles are the slots [0, size()), densely, in no particular order: taps and
// pours append, and the particle pass (particle_pass.cpp) fills the slot of a particle that
// leaves the flight with the last live one (swap-remove). A removal then costs one copy of
// one particle instead of a shift of every slot behind it (an ordered compaction moved
// about 60 % of all slots each step in the `rain` benchmark), and the arrays never grow
// past the particles in flight.
//
// The slots from `column_start` up are the columns: particles falling straight down clear of
// every vessel, which the pass moves by their heights alone (column_particles.cpp); the
// slots below are the general flight. A column's px and pz are not kept up to date (they
// are its x and z; see copy_column) until it leaves the columns. Appends go on top, among
// the columns, which is where a tap's stream mostly belongs; the pass sorts them (swapping
// a particle across the boundary) before it moves them.
//
// Almost every particle carries kind 0 and a tap's whole particle (`usual_quanta`, the
// world's quanta per particle). A bit per slot (`odd`, 125 KB at a million particles, so
// it stays in L2) says which do not, and kind_of / quanta_of read the two arrays only for
// those. A removal then need not fetch the hole's kind and quanta lines, and a copy
// between two usual slots need not write them: the hole's lines of x and z are the only
// cold ones left (four misses were most of a landing's cost in `rain`). The arrays still
// hold every slot's true kind and quanta (the view, the hash and the audit read them).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::liquid {

struct Particles {
  // Position at t (x, y, z) and at t - dt (px, py, pz): position Verlet needs no velocity.
  std::vector<float> x, y, z, px, py, pz;
  std::vector<KindId> kind;
  std::vector<Quanta> quanta;
  std::size_t column_start = 0;  // slots [column_start, size()) are columns
  std::vector<std::uint64_t> odd;  // bit i % 64 of word i / 64: slot i is not (0, usual_quanta)
  Quanta usual_quanta = 0;

  bool is_odd(std::size_t i) const { return ((odd[i / 64] >> (i % 64)) & 1u) != 0; }
  KindId kind_of(std::size_t i) const { return is_odd(i) ? kind[i] : KindId{0}; }
  Quanta quanta_of(std::size_t i) const { return is_odd(i) ? quanta[i] : usual_quanta; }

  std::size_t size() const { return x.size(); }
  void push(const Vec3& p, const Vec3& prev, KindId k, Quanta q) {
    const std::size_t i = grow(1);
    set(i, p, prev, k, q);
  }
  /// Appends `k` slots and returns the first: a tap's births of one step are written into
  /// them with set() (which each needs), one resize per array instead of eight push_backs.
  std::size_t grow(std::size_t k) {
    const std::size_t first = x.size();
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->resize(first + k);
    kind.resize(first + k);
    quanta.resize(first + k);
    odd.resize(words(first + k));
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
    set_payload(i, 1, k, q);
  }
  /// Writes the kind and quanta of the `count` slots from `first` (a tap's births): a word
  /// of odd bits at a time.
  void set_payload(std::size_t first, std::size_t count, KindId k, Quanta q) {
    std::fill_n(kind.begin() + static_cast<std::ptrdiff_t>(first), count, k);
    std::fill_n(quanta.begin() + static_cast<std::ptrdiff_t>(first), count, q);
    const bool v = k != 0 || q != usual_quanta;
    for (std::size_t i = first, end = first + count; i < end;) {
      const std::size_t bit = i % 64, n = std::min<std::size_t>(64 - bit, end - i);
      const std::uint64_t bits = (n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1) << bit;
      odd[i / 64] = v ? odd[i / 64] | bits : odd[i / 64] & ~bits;
      i += n;
    }
  }
  /// Slot `to` takes the particle in slot `from` (the pass's swap-remove).
  void copy(std::size_t from, std::size_t to) {
    x[to] = x[from]; y[to] = y[from]; z[to] = z[from];
    px[to] = px[from]; py[to] = py[from]; pz[to] = pz[from];
    copy_payload(from, to);
  }
  /// Slot `to` takes the column in slot `from`: a column's previous x and z are its x and
  /// z, so they are not kept (a removal among the columns then writes four of the six float
  /// arrays at its hole, not six).
  void copy_column(std::size_t from, std::size_t to) {
    x[to] = x[from]; y[to] = y[from]; z[to] = z[from];
    py[to] = py[from];
    copy_payload(from, to);
  }
  /// Slots `i` and `j` trade particles.
  void swap(std::size_t i, std::size_t j) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) std::swap((*a)[i], (*a)[j]);
    if (!(is_odd(i) | is_odd(j))) return;  // both usual: the same kind and quanta
    std::swap(kind[i], kind[j]);
    std::swap(quanta[i], quanta[j]);
    const bool odd_i = is_odd(i);
    set_odd(i, is_odd(j));
    set_odd(j, odd_i);
  }
  /// Keeps the first `n` slots (n >= column_start).
  void truncate(std::size_t n) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->resize(n);
    kind.resize(n);
    quanta.resize(n);
    odd.resize(words(n));  // (the bits of slots past n are written again by set())
  }
  void reserve(std::size_t n) {
    for (auto* a : {&x, &y, &z, &px, &py, &pz}) a->reserve(n);
    kind.reserve(n);
    quanta.reserve(n);
    odd.reserve(words(n));
  }

 private:
  static std::size_t words(std::size_t n) { return (n + 63) / 64; }
  void set_odd(std::size_t i, bool v) {
    const std::uint64_t bit = std::uint64_t{1} << (i % 64);
    odd[i / 64] = v ? odd[i / 64] | bit : odd[i / 64] & ~bit;
  }
  /// Slot `to` takes the kind and quanta of slot `from`: nothing to write when both are
  /// usual.
  void copy_payload(std::size_t from, std::size_t to) {
    if (!(is_odd(from) | is_odd(to))) return;
    kind[to] = kind[from];
    quanta[to] = quanta[from];
    set_odd(to, is_odd(from));
  }
};

}  // namespace pourlab::liquid
