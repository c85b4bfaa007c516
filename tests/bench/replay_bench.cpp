// Replay speed: simulated seconds per wall second of replaying each exercise's demo
// session, headless (no pictures: what the replay suite and `pourlab replay` do) and with
// rendering (offscreen, a frame drawn every two steps as `pourlab replay --frames-dir` does,
// with one PNG written). The target: a 60 s session replays in under 1 s headless, i.e.
// sim_s_per_wall_s above 60 (wall_s_per_60s reports the same as seconds).
//
//   build/bin/replay_bench --benchmark_min_time=0.5   (rates per wall second: UseRealTime)
#include <benchmark/benchmark.h>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "liquid/liquid.hpp"
#include "task/input_replay.hpp"
#include "task/recorder.hpp"
#include "task/replay_outcome.hpp"
#include "task/replay_session.hpp"
#include "task/session.hpp"
#include "task/session_result.hpp"
#include "view/view.hpp"

namespace {

using namespace pourlab;

constexpr std::array<const char*, 5> kTasks{"catch", "pour_to_mark", "skim", "share_stock", "dilution"};

std::filesystem::path task_path(const std::string& name) {
  return std::filesystem::path(POURLAB_SOURCE_ROOT) / "scripts" / "tasks" / (name + ".lua");
}

// One demo session of the task, recorded the way `pourlab play --record` records it.
task::Replay record_demo(const std::string& name) {
  task::SessionOptions opts;
  opts.task = task_path(name);
  task::Session s(opts);
  s.set_input(s.demo_input());
  task::Recorder rec(task::replay_header(s));
  s.set_step_hook([&rec](long step, const task::InputSample& x) { rec.record(step, x); });
  while (!s.finished()) s.run_steps(600);
  const auto score = s.score();
  return rec.finish(task::recordable_result(task::session_json(s, score, 0)));
}

// Recorded once per task for the whole run (recording is not what is measured).
const task::Replay& recording(const std::string& name) {
  static std::map<std::string, task::Replay> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, record_demo(name)).first;
  return it->second;
}

void replay(benchmark::State& state, bool render) {
  const std::string name = kTasks.at(static_cast<std::size_t>(state.range(0)));
  const task::Replay& r = recording(name);
  const auto frames = std::filesystem::temp_directory_path() / "pourlab_replay_bench_frames";
  double simulated = 0;
  for (auto _ : state) {
    task::SessionOptions opts;
    opts.task = task_path(name);
    opts.seed = r.header.seed;
    task::Session s(opts);
    auto in = std::make_unique<task::ReplayInput>(r.samples, name);
    const task::ReplayInput& input = *in;
    s.set_input(std::move(in));
    std::unique_ptr<view::Display> display;
    if (render) {
      view::DisplayOptions d;
      d.mode = view::DisplayMode::offscreen;
      d.frames_dir = frames.string();
      d.every = 1 << 30;  // draw every frame, write only the first
      std::filesystem::create_directories(frames);
      display = view::Display::open(d);
    }
    while (!s.finished()) {
      task::run_replay_slots(s, input, render ? 2 : 600, "frames");
      if (display) display->present(s.world(), view::Overlay{});
    }
    if (s.world().state_hash() == 0) state.SkipWithError("no state");
    simulated += s.time();
  }
  std::filesystem::remove_all(frames);
  state.SetLabel(name + (render ? " rendered" : " headless"));
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["wall_s_per_60s"] =
      benchmark::Counter(simulated / 60.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReplayHeadless(benchmark::State& state) { replay(state, false); }
void BM_ReplayRendered(benchmark::State& state) { replay(state, true); }

// Encoding and decoding a ten-minute recording of the catch demo's motion (looped), and its
// size: the format's cost next to the simulation's.
void BM_FormatTenMinutes(benchmark::State& state) {
  const task::Replay& demo = recording("catch");
  task::Replay r = demo;
  r.samples.clear();
  while (r.samples.size() < 72000) r.samples.push_back(demo.samples[r.samples.size() % demo.samples.size()]);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = task::encode_replay(r);
    bytes = text.size();
    benchmark::DoNotOptimize(task::decode_replay(text, "bench"));
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["bytes_per_sample"] = static_cast<double>(bytes) / 72000.0;
}

}  // namespace

BENCHMARK(BM_ReplayHeadless)->DenseRange(0, kTasks.size() - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReplayRendered)->DenseRange(0, kTasks.size() - 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FormatTenMinutes)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
