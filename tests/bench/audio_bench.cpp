// The cost of the sound (issue 18: at most 5 % of one core during a pour; docs/audio.md carries
// the numbers and this command):
//   build/bin/audio_bench
// Each iteration is one second of audio made as the game makes it, 60 frames of 800 samples;
// `core_%` is the share of one core that second costs (100 x seconds per iteration).
// * BM_SynthPour/V: the synthesiser alone during a pour into V vessels (each catching
//   20 cc/s, and 5 cc/s landing on the floor);
// * BM_SoundOfAPour: the whole frame's work: the cues read from a world with a tap filling a
//   cylinder (its ledger recounted every frame), the synthesis and the 16-bit conversion;
//   the world's steps are not timed;
// * BM_CueRead/N: the cues alone with N particles in flight (the ledger's recount is a pass
//   over them: what the sound costs a frame at the liquid's large counts).
#include <benchmark/benchmark.h>

#include <vector>

#include "audio/audio.hpp"

using namespace pourlab;

namespace {

constexpr int kFrames = 60, kFrameSamples = audio::kSampleRate / kFrames;

void report_core_share(benchmark::State& state) {
  state.counters["core_%"] = benchmark::Counter(static_cast<double>(state.iterations()) / 100.0,
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(state.iterations() * audio::kSampleRate);
}

void BM_SynthPour(benchmark::State& state) {
  audio::Synth synth;
  audio::FrameCues cues;
  for (int v = 0; v < state.range(0); ++v)
    cues.vessels.push_back({static_cast<std::uint32_t>(v), 4.0 + 2.0 * v, 3.0, 20.0});
  cues.spill_rate_cc_s = 5;
  std::vector<float> out;
  for (auto _ : state) {
    for (int f = 0; f < kFrames; ++f) {
      out.clear();
      synth.set_cues(cues);
      synth.render(kFrameSamples, out);
    }
    benchmark::DoNotOptimize(out.data());
  }
  report_core_share(state);
}
BENCHMARK(BM_SynthPour)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_SoundOfAPour(benchmark::State& state) {
  liquid::World world;
  liquid::VesselDef v = liquid::default_vessel_def();
  v.shape = geometry::parse_shape("cylinder:r=4,h=14");
  world.add_vessel(v);
  liquid::TapDef t = liquid::default_tap_def();
  t.rate_cc_s = 25;
  world.add_tap(t);
  for (int i = 0; i < 120; ++i) world.step();  // the stream has reached the cup
  audio::CueReader reader;
  audio::Synth synth;
  std::vector<float> out;
  std::vector<std::int16_t> pcm(kFrameSamples);
  for (auto _ : state) {
    for (int f = 0; f < kFrames; ++f) {
      state.PauseTiming();
      world.step();
      world.step();
      state.ResumeTiming();
      out.clear();
      synth.set_cues(reader.read(world));
      synth.render(kFrameSamples, out);
      for (int i = 0; i < kFrameSamples; ++i) pcm[static_cast<std::size_t>(i)] = audio::to_pcm16(out[static_cast<std::size_t>(i)]);
    }
    benchmark::DoNotOptimize(pcm.data());
    // A cup full after a few seconds would go quiet: empty it by making the world again.
    state.PauseTiming();
    if (world.vessel(world.vessel_id(0)).volume_cc > 500) {
      world = liquid::World();
      world.add_vessel(v);
      world.add_tap(t);
      for (int i = 0; i < 120; ++i) world.step();
      reader = audio::CueReader{};
    }
    state.ResumeTiming();
  }
  report_core_share(state);
}
BENCHMARK(BM_SoundOfAPour)->Unit(benchmark::kMillisecond);

void BM_CueRead(benchmark::State& state) {
  liquid::WorldDef def = liquid::default_world_def();
  def.kill_height = -1e6;  // nothing leaves while the benchmark reads
  liquid::World world(def);
  liquid::VesselDef v = liquid::default_vessel_def();
  v.shape = geometry::parse_shape("cylinder:r=4,h=14");
  world.add_vessel(v);
  for (std::int64_t i = 0; i < state.range(0); ++i)
    world.emit_particle({static_cast<double>(i % 300) * 0.1 + 20.0, 500.0, static_cast<double>(i / 300) * 0.1}, {0, 0, 0});
  world.step();
  audio::CueReader reader;
  for (auto _ : state) benchmark::DoNotOptimize(reader.read(world));
  state.counters["particles"] = static_cast<double>(world.particles().size());
}
BENCHMARK(BM_CueRead)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
