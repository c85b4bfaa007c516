#pragma once
// A set of vessel indices: O(1) insertion and membership, and a walk in ascending index
// order. The stages of a step visit only the vessels in such sets (docs/liquid.md, "Still
// vessels"), in the order a pass over every vessel would have taken, so a vessel left out
// is one for which that pass did nothing and every result stays bit for bit the same.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace pourlab::liquid {

class VesselSet {
 public:
  /// Room for indices below n (new ones are out of the set).
  void resize(std::size_t n) { member_.resize(n, 0); }
  void add(std::size_t i) {
    if (member_[i]) return;
    member_[i] = 1;
    sorted_ = sorted_ && (list_.empty() || list_.back() < i);
    list_.push_back(static_cast<std::uint32_t>(i));
  }
  void add_all() {
    for (std::size_t i = 0; i < member_.size(); ++i) add(i);
  }
  void add_from(const VesselSet& other) {
    for (std::uint32_t i : other.list_) add(i);
  }
  bool contains(std::size_t i) const { return i < member_.size() && member_[i] != 0; }
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  /// The members, ascending.
  const std::vector<std::uint32_t>& sorted() {
    if (!sorted_) {
      // Many members of few vessels (the cups a rain fills, caught into in the order the
      // particles came): reading the flags in order is cheaper than sorting, and gives the
      // same list. (A sort of 60 cups' indices a step was 2.6 % of the rain step at 1e4 x 100.)
      if (list_.size() * 8 >= member_.size()) {
        list_.clear();
        for (std::size_t i = 0; i < member_.size(); ++i)
          if (member_[i]) list_.push_back(static_cast<std::uint32_t>(i));
      } else {
        std::sort(list_.begin(), list_.end());
      }
      sorted_ = true;
    }
    return list_;
  }
  /// Keeps the members for which keep(i) is true (in their order).
  template <class Keep>
  void keep_if(Keep&& keep) {
    std::size_t out = 0;
    for (std::uint32_t i : list_) {
      if (keep(i)) list_[out++] = i;
      else member_[i] = 0;
    }
    list_.resize(out);
  }
  void clear() {
    for (std::uint32_t i : list_) member_[i] = 0;
    list_.clear();
    sorted_ = true;
  }

 private:
  std::vector<std::uint8_t> member_;
  std::vector<std::uint32_t> list_;
  bool sorted_ = true;
};

}  // namespace pourlab::liquid
