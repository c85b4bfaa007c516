// Geometry speed against error (docs/geometry.md has the table and the command):
// ns per h and v query, exact and tabled at several resolutions; for tables also the max
// and mean error against exact (fractions of the upright capacity), build time and memory.
// Targets: exact h for the 64-face cup <= 5 us; table h <= 50 ns with max error <= 1e-4 of
// capacity in <= 16 MB.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "../geometry/bowl_obj.hpp"
#include "geometry/geometry.hpp"

using namespace pourlab::geometry;

namespace {

const std::string kCup = std::string(POURLAB_SOURCE_ROOT) + "/assets/meshes/cup64.obj";
const std::string kFlask = std::string(POURLAB_SOURCE_ROOT) + "/assets/meshes/flask.obj";

struct Query {
  Orientation o;
  Vec3 u;
  double volume, level;
};

// Tilts up to 60 degrees (a held cup), random volume fractions and levels.
std::vector<Query> queries(const Shape& s) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> a(-0.75, 0.75), f(0.02, 0.98);
  std::vector<Query> q(256);
  for (Query& x : q) {
    x.o = {a(rng), a(rng), 3 * a(rng)};
    x.u = up_in_vessel(x.o);
    x.volume = f(rng) * s.capacity(x.o);
    const double lo = s.lowest(x.o), top = s.pour_point(x.o).y();
    x.level = lo + f(rng) * (top - lo);
  }
  return q;
}

void exact_level(benchmark::State& state, std::string spec) {
  const auto s = parse_shape(spec);
  const auto q = queries(*s);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& x = q[i++ & 255];
    benchmark::DoNotOptimize(s->level(x.o, x.volume));
  }
}
void exact_level_up(benchmark::State& state, std::string spec) {
  const auto s = parse_shape(spec);
  const auto q = queries(*s);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& x = q[i++ & 255];
    benchmark::DoNotOptimize(s->level_up(x.u, x.volume));
  }
}
void exact_volume(benchmark::State& state, std::string spec) {
  const auto s = parse_shape(spec);
  const auto q = queries(*s);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& x = q[i++ & 255];
    benchmark::DoNotOptimize(s->volume(x.o, x.level));
  }
}
void exact_capacity(benchmark::State& state, std::string spec) {
  const auto s = parse_shape(spec);
  const auto q = queries(*s);
  std::size_t i = 0;
  for (auto _ : state) {
    const Query& x = q[i++ & 255];
    benchmark::DoNotOptimize(s->capacity(x.o));
  }
}

// Tables: args = grid, levels; arg 2 = 0 for h, 1 for v; timed on the up-vector form (the
// orientation's six sines and cosines are the same for every method and shown above).
void table_query(benchmark::State& state, std::string spec) {
  const auto exact = parse_shape(spec);
  std::size_t bytes = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const auto t = tabled_at(exact, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), &bytes);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const TableError e = table_error(*t, *exact, 2000, 7);
  const auto q = queries(*exact);
  std::size_t i = 0;
  if (state.range(2) == 0) {
    for (auto _ : state) {
      const Query& x = q[i++ & 255];
      benchmark::DoNotOptimize(t->level_up(x.u, x.volume));
    }
  } else {
    for (auto _ : state) {
      const Query& x = q[i++ & 255];
      benchmark::DoNotOptimize(t->volume_up(x.u, x.level));
    }
  }
  state.counters["max_err"] = e.max;
  state.counters["mean_err"] = e.mean;
  state.counters["build_ms"] = build_ms;
  state.counters["MB"] = static_cast<double>(bytes) / (1 << 20);
}

void register_all() {
  const std::vector<std::pair<std::string, std::string>> shapes = {
      {"cup64", kCup}, {"box", "box:w=3,h=5,d=2"}, {"cylinder", "cylinder:r=4,h=12"},
      {"hemisphere", "hemisphere:r=5"}, {"frustum", "frustum:r0=3,r1=4,h=10"}, {"flask", kFlask}};
  for (const auto& [name, spec] : shapes) {
    benchmark::RegisterBenchmark(("exact_h/" + name).c_str(), exact_level, spec);
    benchmark::RegisterBenchmark(("exact_h_up/" + name).c_str(), exact_level_up, spec);
    benchmark::RegisterBenchmark(("exact_v/" + name).c_str(), exact_volume, spec);
    benchmark::RegisterBenchmark(("exact_capacity/" + name).c_str(), exact_capacity, spec);
  }
  for (const auto& [name, spec] : shapes) {
    if (name == "flask") continue;
    const bool round = name == "cylinder" || name == "hemisphere" || name == "frustum";
    auto* h = benchmark::RegisterBenchmark(("table_h/" + name).c_str(), table_query, spec);
    auto* v = benchmark::RegisterBenchmark(("table_v/" + name).c_str(), table_query, spec);
    const std::vector<std::pair<int, int>> res =
        round ? std::vector<std::pair<int, int>>{{64, 16}, {256, 32}, {1024, 64}, {2048, 96}}
              : std::vector<std::pair<int, int>>{{33, 64}, {65, 64}, {97, 64}, {121, 48}};
    for (auto [g, l] : res) {
      h->Args({g, l, 0});
      v->Args({g, l, 1});
    }
  }
}

// Loading an OBJ mesh (read, strict check, parse, planes, convexity, the vessel): the
// generated bowl (tests/geometry/bowl_obj.hpp), rings x segments, about 2 x rings x segments
// triangles; one iteration each (docs/geometry.md, "OBJ meshes").
void obj_load(benchmark::State& state) {
  const int rings = static_cast<int>(state.range(0)), segs = static_cast<int>(state.range(1));
  const auto path = std::filesystem::temp_directory_path() /
                    ("pourlab_bench_bowl_" + std::to_string(rings) + "x" + std::to_string(segs) + ".obj");
  {
    std::ofstream f(path, std::ios::binary);
    f << pourlab::geometry::testing::bowl_obj(rings, segs);
  }
  for (auto _ : state) benchmark::DoNotOptimize(parse_shape(path.string()));
  state.counters["faces"] = 2.0 * rings * segs - segs;
  std::filesystem::remove(path);
}
BENCHMARK(obj_load)->Args({75, 200})->Args({500, 1000})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
