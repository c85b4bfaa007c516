#pragma once
// Private to engine/tracker: what a device's reader thread shares with the simulation, the
// same for every PoseSource (the serial Tracker, OpentrackTracker). The newest record goes
// through a seqlock (the simulation never waits), every record optionally into a bounded
// queue (for `pourlab tracker`, the calibration), and the link's state and message sit
// under one short lock, the state also in an atomic for the simulation's every step.
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "tracker/seqlock.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

class SampleHandoff {
 public:
  /// The link's fields a reader thread updates (under the lock: update()).
  struct Link {
    LinkState state = LinkState::connecting;
    std::string message;
    bool port_opened = false;
    int connects = 0;
  };

  SampleHandoff(std::size_t queue_capacity, std::string first_message) : capacity_(queue_capacity) {
    link_.message = std::move(first_message);
  }

  /// The reader thread's: a valid record that arrived at `arrival`.
  void publish(const Record& r, Clock::time_point arrival) {
    Sample s{r, arrival, records_.load(std::memory_order_relaxed) + 1};
    newest_.store(s);
    records_.store(s.sequence, std::memory_order_release);
    if (capacity_ > 0) {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= capacity_) queue_.pop_front();
      queue_.push_back(s);
    }
  }
  /// Changes the link's fields under the lock: f(Link&).
  template <class F>
  void update(F&& f) {
    std::lock_guard lock(mutex_);
    f(link_);
    state_.store(link_.state);
  }
  void set(LinkState s, std::string message) {
    update([&](Link& l) {
      l.state = s;
      l.message = std::move(message);
    });
  }

  std::optional<Sample> latest() const { return newest_.load(); }
  std::size_t take_all(std::vector<Sample>& out) {
    std::lock_guard lock(mutex_);
    const std::size_t n = queue_.size();
    out.insert(out.end(), queue_.begin(), queue_.end());
    queue_.clear();
    return n;
  }
  LinkState state() const { return state_.load(); }
  /// The status with the counters only the device knows filled in by the caller.
  TrackerStatus status(std::uint64_t bytes, std::uint64_t rejected) const {
    TrackerStatus s;
    s.bytes = bytes;
    s.records = records_.load(std::memory_order_acquire);
    s.rejected = rejected;
    std::lock_guard lock(mutex_);
    s.state = link_.state;
    s.message = link_.message;
    s.port_opened = link_.port_opened;
    s.connects = link_.connects;
    return s;
  }

 private:
  std::size_t capacity_;
  SeqLock<Sample> newest_;
  std::atomic<std::uint64_t> records_{0};
  std::atomic<LinkState> state_{LinkState::connecting};
  mutable std::mutex mutex_;  // guards link_ and queue_
  Link link_;
  std::deque<Sample> queue_;
};

}  // namespace pourlab::tracker
