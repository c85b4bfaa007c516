#pragma once
// Private to engine/tracker: a single-writer seqlock, the hand-off from the reader thread
// to the simulation. The writer never waits; a reader never waits on the writer's I/O,
// only retries while a copy of sizeof(T) bytes is in progress. The payload lives in
// relaxed atomic words so that the overlapping copy a retry discards is not a data race
// (Boehm, "Can seqlocks get along with programming language memory models?", 2012).
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <optional>
#include <type_traits>

namespace pourlab::tracker {

template <class T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>);
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  /// Only one thread may store.
  void store(const T& value) {
    std::uint64_t words[kWords] = {};
    std::memcpy(words, &value, sizeof(T));
    const std::uint64_t s = sequence_.load(std::memory_order_relaxed);
    sequence_.store(s + 1, std::memory_order_relaxed);  // odd: a copy is in progress
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(words[i], std::memory_order_relaxed);
    sequence_.store(s + 2, std::memory_order_release);
  }

  /// The last value stored, or nothing before the first store.
  std::optional<T> load() const {
    while (true) {
      const std::uint64_t s0 = sequence_.load(std::memory_order_acquire);
      if (s0 == 0) return std::nullopt;
      if (s0 & 1) continue;
      std::uint64_t words[kWords];
      for (std::size_t i = 0; i < kWords; ++i) words[i] = words_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (sequence_.load(std::memory_order_relaxed) == s0) {
        T value;
        std::memcpy(&value, words, sizeof(T));
        return value;
      }
    }
  }

 private:
  std::atomic<std::uint64_t> sequence_{0};  // even = stable; 0 = never stored
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

}  // namespace pourlab::tracker
