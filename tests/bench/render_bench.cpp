// Frames per second offscreen (OSMesa/llvmpipe) at 1280x720 with 1e3, 1e4 and 1e5 falling
// particles, in the catch scene of the rendering tests, and where the time goes:
// geometry (CPU: clipping, meshes, uploads), gpu (GL until glFinish) and readback
// (glReadPixels, paid only for --snapshot/--frames-dir/--video). Target: 60 frames/s at 1e4
// particles on the 2-core CI machine (docs/rendering.md has the numbers and the command).
// BM_FrameLab and BM_FrameKitchen: the same scene in each scene set. Every frame in the
// default liquid look (fluid); BM_FrameBeads (and BM_FrameAnaglyphBeads) in the beads look,
// for the ratio of the two.
#include <benchmark/benchmark.h>

#include <ctime>

#include "../render/test_scenes.hpp"
#include "render/render.hpp"

namespace {

using namespace pourlab::render;

// CPU time of the whole process (all of llvmpipe's threads), in ms: what a frame costs the
// machine, which unlike wall time does not grow when other work competes for the cores.
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

void frame(benchmark::State& state, bool readback, int samples = 1, SetKind set = SetKind::none,
           StereoMode stereo = StereoMode::off, LiquidLook look = LiquidLook::fluid) {
  const int particles = static_cast<int>(state.range(0));
  testing::Shapes shapes;
  Scene scene = set == SetKind::none ? testing::catch_scene(shapes, particles) : testing::set_scene(shapes, set, particles);
  scene.stereo.mode = stereo;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.set_samples(samples);
  r.set_liquid_look(look);
  r.draw(scene, 1280, 720);  // warm up: framebuffer, shader variants
  double geometry = 0, gpu = 0, read = 0;
  Image picture;
  const double cpu0 = process_cpu_ms();
  for (auto _ : state) {
    r.draw(scene, 1280, 720);
    geometry += r.stats().geometry_ms;
    gpu += r.stats().gpu_ms;
    if (readback) {
      r.read(picture);  // one Image for all frames, as a video or frame sequence keeps
      benchmark::DoNotOptimize(picture.rgba.data());
      read += r.stats().readback_ms;
    }
  }
  const double cpu = process_cpu_ms() - cpu0;
  const double n = static_cast<double>(state.iterations());
  state.counters["process_cpu_ms"] = cpu / n;
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["geometry_ms"] = geometry / n;
  state.counters["gpu_ms"] = gpu / n;
  state.counters["readback_ms"] = read / n;
  state.SetLabel(ctx->name() + (r.samples() > 1 ? " MSAA x" + std::to_string(r.samples()) : "") +
                 (look == LiquidLook::beads ? " beads" : " fluid"));
}

void BM_Frame(benchmark::State& state) { frame(state, false); }
void BM_FrameWithReadback(benchmark::State& state) { frame(state, true); }
// The beads look (--liquid-look beads): the fluid look's cost is BM_Frame against this.
void BM_FrameBeads(benchmark::State& state) { frame(state, false, 1, SetKind::none, StereoMode::off, LiquidLook::beads); }
// Multisample antialiasing (Renderer::set_samples(4)), the option docs/rendering.md weighs.
void BM_FrameMsaa4(benchmark::State& state) { frame(state, false, 4); }
// The same scene in each scene set (docs/rendering.md, "Scene sets"): what the set's boxes,
// steel taps and computed textures cost against BM_Frame.
void BM_FrameLab(benchmark::State& state) { frame(state, false, 1, SetKind::lab); }
void BM_FrameKitchen(benchmark::State& state) { frame(state, false, 1, SetKind::kitchen); }
// Stereo (docs/rendering.md, "Stereo"): both eyes and their composition against BM_Frame
// (the budget: an anaglyph frame at most 2.1 times a mono one).
void BM_FrameAnaglyph(benchmark::State& state) { frame(state, false, 1, SetKind::none, StereoMode::anaglyph); }
void BM_FrameSideBySide(benchmark::State& state) { frame(state, false, 1, SetKind::none, StereoMode::side_by_side); }
// Both eyes in the beads look, against BM_FrameBeads: what the fluid look adds per eye.
void BM_FrameAnaglyphBeads(benchmark::State& state) {
  frame(state, false, 1, SetKind::none, StereoMode::anaglyph, LiquidLook::beads);
}

BENCHMARK(BM_Frame)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameBeads)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameWithReadback)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameMsaa4)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameLab)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameKitchen)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameAnaglyph)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameSideBySide)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FrameAnaglyphBeads)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
