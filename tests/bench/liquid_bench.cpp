// Speed against error of the liquid world (issue 3; docs/liquid.md reads these numbers).
//
// Speed: ns per particle-step of the whole step (the `rain` scene: particles falling over
// cups) against a bare position-Verlet loop over the same six float arrays -- the machine's
// limit for moving particles at all. Sizes 1e3..1e6 particles (1e7 with
// POURLAB_BENCH_LARGE=1), 1, 10 and 100 vessels.
//
// Error against cost (each a benchmark whose counters are the result):
//  * CatchError/dt/N: fraction of a slanted stream caught by a cup whose mouth cuts the
//    stream, against the same fraction from the stream's analytic parabolas.
//  * FastCup/speed/swept: a cup swept through a stream; particles found inside its body
//    after a step (the wall let them through) and volume caught, swept vs point test.
//  * Ledger: relative error of the ledger after many steps of a busy scene.
//  * DipSolver/tolerance and PaperIteration/ratio: evaluations to converge.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/dip_solver.hpp"
#include "liquid/liquid.hpp"
#include "liquid/move_particles.hpp"
#include "scenes/scene.hpp"

namespace {

using namespace pourlab;
using liquid::Vec3;

// --- speed --------------------------------------------------------------------------------

/// n particles at rest 50 cm up on a 1000-wide grid, in the six arrays of position Verlet.
struct FallingArrays {
  explicit FallingArrays(std::size_t n) : x(n), y(n), z(n), px(n), py(n), pz(n) {
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = px[i] = static_cast<float>(i % 1000) * 0.1f;
      y[i] = py[i] = 50.0f;
      z[i] = pz[i] = static_cast<float>(i / 1000) * 0.1f;
    }
  }
  std::vector<float> x, y, z, px, py, pz;
  static constexpr float ay = static_cast<float>(-981.0 / 120.0 / 120.0);
};

/// The counter every speed row reports: ns per particle-step over the run.
benchmark::Counter per_particle_step(double particle_steps) {
  return benchmark::Counter(particle_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                            benchmark::Counter::kIs1000);
}

void BM_BareVerlet(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  FallingArrays f(n);
  const auto verlet = [n](float* __restrict c, float* __restrict p, float a) {
    for (std::size_t i = 0; i < n; ++i) {
      const float cur = c[i];
      c[i] = 2.0f * cur - p[i] + a;
      p[i] = cur;
    }
  };
  for (auto _ : state) {
    verlet(f.x.data(), f.px.data(), 0.0f);
    verlet(f.y.data(), f.py.data(), FallingArrays::ay);
    verlet(f.z.data(), f.pz.data(), 0.0f);
    benchmark::DoNotOptimize(f.y.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle_step"] = per_particle_step(static_cast<double>(n) * static_cast<double>(state.iterations()));
}

/// The particle pass's move alone (particle_pass.cpp's loop without the catch tests): the
/// three axes a block (kPassBlock) at a time from the top, the heights with their marks. Against
/// BM_BareVerlet it is the price of the marks and the blocks.
void BM_PassMove(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  FallingArrays f(n);
  constexpr std::size_t kBlock = liquid::kPassBlock;
  std::vector<std::uint64_t> mask(liquid::mark_words(kBlock));
  const liquid::NearTest near{0.0f, 6.0f, 0.0f};
  std::uint64_t marked = 0;
  for (auto _ : state) {
    for (std::size_t e = n; e > 0;) {
      const std::size_t m = std::min(kBlock, e), s = e - m;
      e = s;
      liquid::verlet_block(f.x.data() + s, f.px.data() + s, m, 0.0f);
      liquid::verlet_block(f.z.data() + s, f.pz.data() + s, m, 0.0f);
      liquid::verlet_mark_near(f.y.data() + s, f.py.data() + s, m, FallingArrays::ay, near, mask.data());
      marked += mask[0];
    }
    benchmark::DoNotOptimize(marked);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle_step"] = per_particle_step(static_cast<double>(n) * static_cast<double>(state.iterations()));
}

/// The rain scene's step; `columns` 0 sends every particle through the general pass (the
/// same motion without the columns' shortcut, BM_WorldStepGeneral), `sleep` 0 makes every
/// stage visit every vessel (BM_WorldStepAwake). The measured steps are always steps 31 to
/// 1030 of the scene (a snapshot is restored every 1000 steps, outside the timing): run for
/// longer, the cups filled and overflowed, so a row's number depended on how many
/// iterations the library chose. Events are taken every step, as the game does.
void world_step(benchmark::State& state, const char* columns, const char* sleep = "1") {
  const long particles = state.range(0), vessels = state.range(1);
  scenes::SceneOptions o("rain", 1, {{"particles", std::to_string(particles)}, {"vessels", std::to_string(vessels)},
                                     {"columns", columns}, {"sleep", sleep}});
  auto scene = scenes::make_scene("rain", o);
  liquid::World& w = scene->world();
  for (int i = 0; i < 30; ++i) w.step();  // into the steady state
  const liquid::World start = w;
  constexpr int kSpan = 1000;
  int since_start = 0;
  double particle_steps = 0, candidates = 0, removed = 0, caught = 0, ran_off = 0;
  for (auto _ : state) {
    if (since_start == kSpan) {
      state.PauseTiming();
      w = start;
      since_start = 0;
      state.ResumeTiming();
    }
    ++since_start;
    particle_steps += static_cast<double>(w.particles().size());
    w.step();
    benchmark::DoNotOptimize(w.take_events());
    const liquid::StepStats& s = w.last_step_stats();
    candidates += static_cast<double>(s.broad_candidates);
    removed += static_cast<double>(s.removed);
    caught += static_cast<double>(s.caught);
    ran_off += static_cast<double>(s.ran_off);
  }
  // What the workload is, per particle-step: pairs given the detailed test, particles
  // leaving the flight (caught or landed), caught, run off a wall.
  state.counters["candidates"] = candidates / particle_steps;
  state.counters["removed"] = removed / particle_steps;
  state.counters["caught"] = caught / particle_steps;
  state.counters["ran_off"] = ran_off / particle_steps;
  state.counters["ns_per_particle_step"] = per_particle_step(particle_steps);
  state.counters["particles"] = static_cast<double>(w.particles().size());
  state.counters["columns"] = static_cast<double>(w.last_step_stats().columns) / static_cast<double>(w.particles().size());
}

void BM_WorldStep(benchmark::State& state) { world_step(state, "1"); }
void BM_WorldStepGeneral(benchmark::State& state) { world_step(state, "0"); }
void BM_WorldStepAwake(benchmark::State& state) { world_step(state, "1", "0"); }

/// A scene's whole default schedule from its start per iteration, stepped as `pourlab sim`
/// steps it; counter us_per_step.
void scene_steps(benchmark::State& state, const std::string& name,
                 std::vector<std::pair<std::string, std::string>> set) {
  scenes::SceneOptions o(name, 1, std::move(set));
  auto scene = scenes::make_scene(name, o);
  const liquid::World start = scene->world();
  double steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    scene->world() = start;
    state.ResumeTiming();
    liquid::World& w = scene->world();
    for (std::uint64_t i = 0; i < scene->default_steps(); ++i) {
      scene->before_step(w.time() + w.def().dt);  // as `pourlab sim` does
      w.step();
      benchmark::DoNotOptimize(w.take_events());
    }
    steps += static_cast<double>(scene->default_steps());
  }
  state.counters["us_per_step"] = benchmark::Counter(steps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// The `bench` scene (issue 24) whole, 720 steps from its start a run: `still` glasses
/// standing by, sleep on or off. Against BM_BenchScene/0/1 (only the vessels touched) it
/// measures what the still ones cost.
void BM_BenchScene(benchmark::State& state) {
  scene_steps(state, "bench", {{"still", std::to_string(state.range(0))}, {"sleep", std::to_string(state.range(1))}});
}
BENCHMARK(BM_BenchScene)->Args({0, 1})->Args({36, 1})->Args({36, 0})->Args({400, 1})->Unit(benchmark::kMillisecond);

/// What the sloshing surface costs (docs/slosh.md): the whole schedule of scene paper (0),
/// bench (1) or pour (2) with `--set slosh=` 0 or 1.
void BM_Slosh(benchmark::State& state) {
  const char* const names[] = {"paper", "bench", "pour"};
  scene_steps(state, names[state.range(0)], {{"slosh", std::to_string(state.range(1))}});
}
BENCHMARK(BM_Slosh)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

/// A flowing body's step (issue 19; docs/flow.md, "Cost"): an n x n basin of 1 cm cells,
/// 5 cm of water over one half and 1 cm over the other released at once (a dam break that
/// keeps sloshing), 60 steps of warm-up, one core. Counters: the step's and the sub-step's
/// time, and the sub-steps a step takes (its stability condition).
void BM_FlowBody(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  liquid::World w;
  liquid::BodyDef d;
  d.nx = d.nz = n;
  d.cell = 1.0;
  d.contents.push_back({{0.0, 0.5 * n, 0.0, 1.0 * n}, 5.0, 0});
  d.contents.push_back({{0.5 * n, 1.0 * n, 0.0, 1.0 * n}, 1.0, 0});
  const liquid::BodyId b = w.add_body(d);
  for (int i = 0; i < 60; ++i) w.step();
  double steps = 0, substeps = 0;
  for (auto _ : state) {
    w.step();
    steps += 1;
    substeps += w.body(b).substeps;
  }
  state.counters["us_per_step"] = benchmark::Counter(steps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["us_per_substep"] = benchmark::Counter(substeps * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["substeps"] = substeps / std::max(1.0, steps);
}
BENCHMARK(BM_FlowBody)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

/// The speed rows, size by size: the bare loop, the pass's move and the steps of one size
/// run one after another, so the ratios the report reads come from the same minute (the
/// host's speed drifts by up to 2x within minutes; grouped by benchmark, the bare loop of
/// 1e6 and its step ran a minute apart). Registered at start-up like BENCHMARK(), in this
/// order.
const bool kSpeedRegistered = [] {
  std::vector<long> sizes = {1000, 10000, 100000, 1000000};
  if (std::getenv("POURLAB_BENCH_LARGE")) sizes.push_back(10000000);
  for (long n : sizes) {
    benchmark::RegisterBenchmark("BM_BareVerlet", BM_BareVerlet)->Args({n})->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_PassMove", BM_PassMove)->Args({n})->Unit(benchmark::kMillisecond);
    for (long v : {0L, 1L, 10L, 100L})
      benchmark::RegisterBenchmark("BM_WorldStep", BM_WorldStep)->Args({n, v})->Unit(benchmark::kMillisecond);
    // Many still cups (issue 24): the fixed per-vessel work a bench of glassware costs.
    if (n <= 100000) {
      benchmark::RegisterBenchmark("BM_WorldStep", BM_WorldStep)->Args({n, 1000})->Unit(benchmark::kMillisecond);
      for (long v : {100L, 1000L})
        benchmark::RegisterBenchmark("BM_WorldStepAwake", BM_WorldStepAwake)->Args({n, v})->Unit(benchmark::kMillisecond);
    }
    if (n == 100000 || n == 1000000)
      for (long v : {0L, 10L})
        benchmark::RegisterBenchmark("BM_WorldStepGeneral", BM_WorldStepGeneral)
            ->Args({n, v})
            ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

// --- error against cost -------------------------------------------------------------------

/// The slanted stream: tap at (0, 30, 0) aimed down and along +x at 45 degrees, 150 cm/s,
/// radius 1; a hemisphere r = 5 whose mouth (y = 10) is centred 5 cm beyond where the
/// stream's axis crosses y = 10, so its rim cuts the stream through the axis and catches
/// about half of it: a stream that lands off its true parabola by d cm changes the caught
/// fraction by about 0.6 d.
struct Stream {
  Vec3 tap{0, 30, 0};
  Vec3 dir = Vec3(1, -1, 0).normalized();
  double speed = 150, radius = 1, g = 981, mouth_y = 10, mouth_r = 5;
  double axis_x() const {
    // 30 + vy t - g t^2 / 2 = mouth_y with vy = -speed / sqrt 2.
    const double vy = speed * dir.y(), vx = speed * dir.x();
    const double t = (vy + std::sqrt(vy * vy + 2 * g * (tap.y() - mouth_y))) / g;
    return tap.x() + vx * t;
  }
  double cup_x() const { return axis_x() + 5.0; }
  /// The analytic fraction caught: each point of the nozzle disc flies a parabola; the
  /// fraction of the disc (uniform) whose parabola crosses the mouth plane inside the mouth.
  double analytic_fraction() const {
    const Vec3 helper = Vec3::UnitX();
    const Vec3 u = dir.cross(helper).normalized(), v = dir.cross(u);
    const int m = 1000;
    long in = 0, total = 0;
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < m; ++k) {
        const double a = 2.0 * (i + 0.5) / m - 1.0, b = 2.0 * (k + 0.5) / m - 1.0;
        if (a * a + b * b > 1.0) continue;
        ++total;
        const Vec3 p = tap + radius * (a * u + b * v);
        const double vy = speed * dir.y(), vx = speed * dir.x();
        const double t = (vy + std::sqrt(vy * vy + 2 * g * (p.y() - mouth_y))) / g;
        const double x = p.x() + vx * t - cup_x(), z = p.z();
        if (x * x + z * z < mouth_r * mouth_r) ++in;
      }
    return static_cast<double>(in) / static_cast<double>(total);
  }
};

void BM_CatchError(benchmark::State& state) {
  const double dt = 1.0 / static_cast<double>(state.range(0));
  const double n = static_cast<double>(state.range(1));
  const Stream st;
  static const double analytic = Stream{}.analytic_fraction();
  double fraction = 0, particles = 0;
  for (auto _ : state) {
    liquid::WorldDef d;
    d.dt = dt;
    d.particles_per_cc = n;
    d.has_floor = true;
    d.floor_height = 0;
    liquid::World w(d);
    liquid::VesselDef cup;
    cup.shape = geometry::parse_shape("hemisphere:r=5");
    cup.pose.position = Vec3(st.cup_x(), st.mouth_y, 0);
    w.add_vessel(cup);
    liquid::TapDef tap;
    tap.position = st.tap;
    tap.direction = st.dir;
    tap.speed = st.speed;
    tap.radius = st.radius;
    tap.rate_cc_s = 100;
    const liquid::TapId t = w.add_tap(tap);
    const auto steps = static_cast<long>(std::lround(1.0 / dt));
    for (long i = 0; i < steps; ++i) w.step();
    w.set_tap(t, false);
    // Everything ends caught or on the floor; the cap only keeps a regression from hanging.
    for (long i = 0; i < 100 * steps && w.particles().size() > 0; ++i) w.step();
    const liquid::Ledger l = w.ledger();
    fraction = static_cast<double>(l.total.in_vessels) / static_cast<double>(l.total.emitted);
    particles = static_cast<double>(l.total.emitted / w.quanta_per_particle());
    if (w.particles().size() > 0) state.SkipWithError("particles still in flight");
  }
  state.counters["particles"] = particles;
  state.counters["caught_fraction"] = fraction;
  state.counters["analytic_fraction"] = analytic;
  state.counters["abs_error"] = std::abs(fraction - analytic);
}
BENCHMARK(BM_CatchError)
    ->ArgsProduct({{30, 60, 120, 240, 480}, {1, 10, 100}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_FastCup(benchmark::State& state) {
  const double speed = static_cast<double>(state.range(0));  // cm/s
  const bool swept = state.range(1) != 0;
  long inside = 0;
  double caught = 0;
  for (auto _ : state) {
    liquid::WorldDef d;
    d.swept_catch = swept;
    d.has_floor = true;
    d.floor_height = -20;
    liquid::World w(d);
    liquid::VesselDef cup;
    cup.shape = geometry::parse_shape("cylinder:r=2.5,h=12,wall=0.3");
    cup.pose.position = Vec3(-60, 0, 0);
    const liquid::VesselId id = w.add_vessel(cup);
    liquid::TapDef tap;
    tap.position = Vec3(0, 40, 0);
    tap.radius = 0.5;
    tap.rate_cc_s = 120;
    w.add_tap(tap);
    for (int i = 0; i < 60; ++i) w.step();
    inside = 0;
    const int steps = static_cast<int>(std::ceil(120.0 / speed / d.dt));
    for (int i = 1; i <= steps; ++i) {
      geometry::Pose pose;
      pose.position = Vec3(-60 + speed * d.dt * i, 0, 0);
      w.set_pose(id, pose);
      w.step();
      const liquid::ParticleView p = w.particles();
      for (std::size_t k = 0; k < p.size(); ++k)
        if (w.shape(id).inside_outer(Vec3(p.x[k], p.y[k], p.z[k]) - pose.position)) ++inside;
    }
    caught = w.vessel(id).volume_cc;
  }
  state.counters["inside_body"] = static_cast<double>(inside);
  state.counters["caught_cc"] = caught;
}
BENCHMARK(BM_FastCup)->ArgsProduct({{100, 300, 1000, 3000}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Ledger(benchmark::State& state) {
  const long steps = state.range(0);
  double rel = 0;
  for (auto _ : state) {
    scenes::SceneOptions o("paper", 1, {});
    auto scene = scenes::make_scene("paper", o);
    liquid::World& w = scene->world();
    for (long i = 0; i < steps; ++i) {
      scene->before_step(std::fmod(w.time() + w.def().dt, 18.0));  // the paper's script, looped
      w.step();
    }
    rel = w.ledger().total.relative_error();
  }
  state.counters["relative_error"] = rel;
}
BENCHMARK(BM_Ledger)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

/// A cup in a pot, both boxes: the dipped box is `ratio` as wide (area ratio ratio^2).
liquid::DipProblem dip_problem(double ratio, std::vector<std::shared_ptr<const geometry::Shape>>& keep) {
  keep.push_back(geometry::parse_shape("box:w=20,h=40,d=20"));
  keep.push_back(geometry::parse_shape("box:w=" + std::to_string(20 * ratio) + ",h=10,d=" + std::to_string(20 * ratio)));
  liquid::DipProblem p;
  p.pot = keep[keep.size() - 2].get();
  p.volume = 400.0 * 8.0 - 400.0 * ratio * ratio * 5.0;  // settles at depth 8, cup bottom at 3
  p.dipped.push_back({keep.back().get(), {}, 20.0 - (3.0 + 5.0)});
  return p;
}

void BM_DipSolver(benchmark::State& state) {
  const double tol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const double ratio = static_cast<double>(state.range(1)) / 10000.0;
  std::vector<std::shared_ptr<const geometry::Shape>> keep;
  const liquid::DipProblem p = dip_problem(ratio, keep);
  int evals = 0;
  for (auto _ : state) evals = liquid::solve_dip(p, tol).evaluations;
  state.counters["evaluations"] = evals;
  const liquid::PaperIterationResult r = liquid::paper_iteration(p, tol, 100000);
  state.counters["paper_iterations"] = r.converged ? r.iterations : -1;
}
BENCHMARK(BM_DipSolver)->ArgsProduct({{3, 6, 9, 12}, {5000, 9000, 9900, 9990}});

}  // namespace

BENCHMARK_MAIN();
