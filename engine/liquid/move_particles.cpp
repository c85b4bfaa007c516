// Stage "move": position Verlet (1), P(t) = 2 P(t-dt) - P(t-dt2) + g dt^2 (+ R(t)).
// Six float arrays streamed once; nothing else is touched, so the compiler vectorises it and
// it runs as fast as the bare loop of the benchmark (tests/bench/liquid_bench.cpp).
#include "liquid/world_data.hpp"

namespace pourlab::liquid {

namespace {

void verlet(std::vector<float>& x, std::vector<float>& px, float a) {
  float* __restrict xs = x.data();
  float* __restrict ps = px.data();
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n; ++i) {
    const float cur = xs[i];
    xs[i] = 2.0f * cur - ps[i] + a;
    ps[i] = cur;
  }
}

}  // namespace

void move_particles(WorldData& w) {
  auto& p = w.particles;
  const Vec3 a = w.def.gravity * w.dt2;
  verlet(p.x, p.px, static_cast<float>(a.x()));
  verlet(p.y, p.py, static_cast<float>(a.y()));
  verlet(p.z, p.pz, static_cast<float>(a.z()));
  if (w.def.spread > 0.0) {
    // R(t): a counter-based hash of (seed, step, slot) instead of the sequential generator,
    // so the spread costs no state and is the same on every platform.
    const float r = static_cast<float>(w.def.spread);
    const std::uint64_t base = mix64(w.def.seed ^ (w.steps * 0x9e3779b97f4a7c15ULL));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::uint64_t h = mix64(base + i);
      p.x[i] += r * signed_unit(h);
      p.y[i] += r * signed_unit(h << 21);
      p.z[i] += r * signed_unit(h << 42);
    }
  }
}

}  // namespace pourlab::liquid
