// The move of the particle pass: position Verlet (1), P(t) = 2 P(t-dt) - P(t-dt2) + g dt^2
// (+ R(t)). Each call updates two float arrays of one block in place and nothing
// else, so the compiler vectorises it and it runs as fast as the bare loop of the benchmark
// (tests/bench/liquid_bench.cpp).
#include "liquid/move_particles.hpp"

#include "liquid/random.hpp"

namespace pourlab::liquid {

void verlet_block(float* __restrict cur, float* __restrict prev, std::size_t m, float a) {
  for (std::size_t i = 0; i < m; ++i) {
    const float c = cur[i];
    cur[i] = 2.0f * c - prev[i] + a;
    prev[i] = c;
  }
}

std::size_t count_near(const float* __restrict prev, const float* __restrict cur, std::size_t m, float lo,
                       float hi, float low) {
  unsigned n = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const float y0 = prev[i], y1 = cur[i];
    const float top = y0 > y1 ? y0 : y1, bottom = y0 < y1 ? y0 : y1;
    n += static_cast<unsigned>((bottom <= hi) & (top >= lo)) | static_cast<unsigned>(y1 < low);
  }
  return n;
}

void spread_block(float* x, float* y, float* z, std::size_t m, float spread, std::uint64_t seed,
                  std::uint64_t step, std::size_t first) {
  const std::uint64_t base = mix64(seed ^ (step * 0x9e3779b97f4a7c15ULL));
  for (std::size_t i = 0; i < m; ++i) {
    const std::uint64_t h = mix64(base + first + i);
    x[i] += spread * signed_unit(h);
    y[i] += spread * signed_unit(h << 21);
    z[i] += spread * signed_unit(h << 42);
  }
}

}  // namespace pourlab::liquid
