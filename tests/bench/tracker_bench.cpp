// Speed of the tracker path (docs/tracker.md carries the numbers and this command):
//   build/bin/tracker_bench
// * parser throughput in records per second, clean and with line noise;
// * the hand-off: from the read that completed a record (its arrival stamp) to the
//   simulation thread seeing it through latest(), with the real driver reading the
//   simulator on a pseudo terminal; and what latest() costs the simulation per call while
//   the reader thread is writing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <thread>
#include <vector>

#include "tracker/fake_isotrak.hpp"
#include "tracker/record_encoder.hpp"
#include "tracker/seqlock.hpp"
#include "tracker/tracker.hpp"

using namespace pourlab::tracker;

namespace {

std::string stream_of(const RecordFormat& f, int n, double garbage) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string s;
  for (int i = 0; i < n; ++i) {
    if (u(rng) < garbage)
      for (int k = 0; k < 20; ++k) s += static_cast<char>(byte(rng));
    s += encode_record(f, 1, ' ', FakeIsotrak::built_in_motion(i, 60));
  }
  return s;
}

void parse(benchmark::State& state, const RecordFormat& f, double garbage) {
  const int n = 1000;
  const std::string bytes = stream_of(f, n, garbage);
  long records = 0;
  for (auto _ : state) {
    RecordParser p(f);
    // Feed in 64-byte reads, as a serial line delivers them.
    for (std::size_t i = 0; i < bytes.size(); i += 64) {
      p.push(reinterpret_cast<const std::uint8_t*>(bytes.data()) + i, std::min<std::size_t>(64, bytes.size() - i));
      while (auto r = p.next()) {
        benchmark::DoNotOptimize(*r);
        ++records;
      }
    }
  }
  state.SetItemsProcessed(records);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}

void BM_ParseAsciiEuler(benchmark::State& s) { parse(s, euler_ascii(), 0); }
void BM_ParseAsciiQuaternion(benchmark::State& s) { parse(s, quaternion_ascii(), 0); }
void BM_ParseBinary(benchmark::State& s) { parse(s, quaternion_binary(), 0); }
void BM_ParseAsciiWithGarbage(benchmark::State& s) { parse(s, quaternion_ascii(), 0.2); }
BENCHMARK(BM_ParseAsciiEuler);
BENCHMARK(BM_ParseAsciiQuaternion);
BENCHMARK(BM_ParseBinary);
BENCHMARK(BM_ParseAsciiWithGarbage);

// Reported time per iteration = hand-off latency of one record (manual time).
void BM_HandOffLatency(benchmark::State& state) {
  FakeIsotrakConfig dc;
  dc.rate_hz = 500;
  FakeIsotrak device(dc);
  TrackerConfig c;
  c.port = device.path();
  c.stop_wait = std::chrono::milliseconds(50);
  Tracker tracker(c);
  while (tracker.state() != LinkState::streaming) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::uint64_t seen = tracker.latest()->sequence;
  std::vector<double> latencies;
  for (auto _ : state) {
    std::optional<Sample> s;
    const auto give_up = Clock::now() + std::chrono::seconds(2);
    do {
      s = tracker.latest();
    } while (s->sequence == seen && Clock::now() < give_up);
    const double latency = std::chrono::duration<double>(Clock::now() - s->arrival).count();
    seen = s->sequence;
    latencies.push_back(latency);
    state.SetIterationTime(latency);
  }
  // The mean (the reported time) is at the mercy of the scheduler on a loaded machine;
  // the median is what a frame usually sees.
  std::sort(latencies.begin(), latencies.end());
  const auto at = [&](double q) { return latencies[static_cast<std::size_t>(q * static_cast<double>(latencies.size() - 1))] * 1e6; };
  state.counters["p50_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = latencies.back() * 1e6;
}
BENCHMARK(BM_HandOffLatency)->UseManualTime()->Iterations(1000)->Unit(benchmark::kMicrosecond);

// What the simulation pays per latest() while the reader stores as fast as it can.
void BM_LatestUnderWriter(benchmark::State& state) {
  SeqLock<Sample> lock;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    Sample s;
    while (!stop.load(std::memory_order_relaxed)) {
      ++s.sequence;
      lock.store(s);
    }
  });
  while (!lock.load()) {
  }
  for (auto _ : state) benchmark::DoNotOptimize(lock.load());
  stop.store(true);
  writer.join();
}
BENCHMARK(BM_LatestUnderWriter);

}  // namespace

BENCHMARK_MAIN();
