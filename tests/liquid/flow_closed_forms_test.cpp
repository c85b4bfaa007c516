// Flowing bodies against closed forms (issue 19; docs/flow.md quotes the tables these print):
// the dam break on a dry bed against Ritter's solution, the first standing wave of a
// rectangular basin against shallow-water theory and the linear (dispersive) wave, and the
// steady discharge over a weir's crest to a free overfall against the broad-crested weir law,
// each at several grid sizes. Run them with
//   build/bin/liquid_tests --gtest_filter='FlowClosedForms.*'
// Each asserts the error bound docs/flow.md states for its finest grid and that refining
// the grid does not make it worse.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "liquid/flow_body.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

constexpr double kG = 981.0;

/// A one-cell-wide channel of n cells over `length` cm, each cell's surface at level(x).
template <class Level>
BodyDef channel(int n, double length, Level level) {
  BodyDef d;
  d.name = "channel";
  d.nx = n;
  d.nz = 1;
  d.cell = length / n;
  for (int i = 0; i < n; ++i) {
    const double x0 = i * d.cell, x1 = (i + 1) * d.cell;
    d.contents.push_back({{x0, x1, 0.0, d.cell}, level(0.5 * (x0 + x1)), 0});
  }
  return d;
}

// --- the dam break ------------------------------------------------------------------------

struct DamResult {
  double l1 = 0;          // mean |h - h_ritter| / h0 over the part Ritter wets and beyond
  double front = 0;       // where the depth first falls below 1% of h0, cm past the dam
  double front_ritter = 0;
  double tip = 0;         // the last wet cell (depth >= kBodyDryDepth), cm past the dam
};

/// 10 cm of water behind a dam at x = 100 cm of a 200 cm channel, dry beyond; at t = 0.2 s
/// (before either wave reaches a wall). Ritter (1892): with c0 = sqrt(g h0), for
/// -c0 t <= x <= 2 c0 t, h = (2 c0 - x / t)^2 / (9 g); the front runs at 2 c0.
DamResult dam_break(int n) {
  const double h0 = 10.0, dam = 100.0, length = 200.0, t = 0.2;
  World w(testing::audited());
  const BodyId b = w.add_body(channel(n, length, [&](double x) { return x < dam ? h0 : 0.0; }));
  const int steps = static_cast<int>(std::lround(t / w.def().dt));
  for (int i = 0; i < steps; ++i) w.step();
  const double c0 = std::sqrt(kG * h0), tt = w.time();
  const auto ritter = [&](double x) {
    const double s = x - dam;
    if (s <= -c0 * tt) return h0;
    if (s >= 2 * c0 * tt) return 0.0;
    const double r = 2 * c0 - s / tt;
    return r * r / (9 * kG);
  };
  DamResult r;
  const std::vector<double> h = w.body_depths(b);
  const double cell = length / n;
  double sum = 0;
  int cells = 0;
  bool front_found = false;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * cell;
    if (x - dam < -1.5 * c0 * tt) continue;  // the still water far behind is exact anyway
    sum += std::abs(h[i] - ritter(x)) / h0;
    ++cells;
    if (!front_found && x > dam && h[i] < 0.01 * h0) {
      r.front = x - dam;
      front_found = true;
    }
    if (h[i] >= kBodyDryDepth) r.tip = x - dam;
  }
  r.l1 = sum / cells;
  // Where Ritter's depth is 1% of h0: 2 c0 - s / t = 3 sqrt(0.01 g h0) = 0.3 c0.
  r.front_ritter = 1.7 * c0 * tt;
  return r;
}

TEST(FlowClosedForms, TheDamBreakFollowsRitter) {
  std::printf("dam break, h0 = 10 cm, t = 0.2 s: Ritter's front (2 c0 t) %.1f cm, its 1%% depth at %.1f cm\n",
              2 * std::sqrt(kG * 10.0) * 0.2, 1.7 * std::sqrt(kG * 10.0) * 0.2);
  std::printf("| cell (cm) | mean abs error / h0 | 1%% depth at (cm) | error | last wet cell (cm) |\n");
  double previous = 1e9;
  for (int n : {50, 100, 200, 400, 800}) {
    const DamResult r = dam_break(n);
    std::printf("| %.2f | %.4f | %.1f | %+.1f%% | %.1f |\n", 200.0 / n, r.l1, r.front,
                100.0 * (r.front - r.front_ritter) / r.front_ritter, r.tip);
    EXPECT_LE(r.l1, previous * 1.02) << n;
    previous = r.l1;
    if (n == 800) {
      EXPECT_LT(r.l1, 0.02);
      EXPECT_NEAR(r.front, r.front_ritter, 0.1 * r.front_ritter);
    }
  }
}

// --- the first standing wave ----------------------------------------------------------------

/// omega of the first mode of a basin L long and h deep, started as h + a cos(pi x / L):
/// from the surface at the first cell, the mean time between its first upward crossings of
/// the mean level over `periods` periods.
double standing_wave_omega(int n, double length, double h, int periods) {
  const double a = 0.01 * h;
  World w(testing::audited());
  const BodyId b = w.add_body(channel(n, length, [&](double x) { return h + a * std::cos(std::numbers::pi * x / length); }));
  const double sw = std::numbers::pi * std::sqrt(kG * h) / length;
  const int steps = static_cast<int>(std::ceil((periods + 0.75) * 2 * std::numbers::pi / sw / w.def().dt));
  std::vector<double> ups;
  double prev = w.body_depths(b)[0] - h;
  for (int i = 0; i < steps; ++i) {
    w.step();
    const double now = w.body_depths(b)[0] - h;
    if (prev < 0 && now >= 0) ups.push_back(w.time() - w.def().dt * now / (now - prev));
    prev = now;
  }
  if (ups.size() < 2) return 0;
  return 2 * std::numbers::pi * static_cast<double>(ups.size() - 1) / (ups.back() - ups.front());
}

TEST(FlowClosedForms, TheFirstStandingWaveFollowsShallowWaterTheory) {
  const double length = 100.0;
  std::printf("standing wave in a %.0f cm basin: omega against shallow-water theory pi sqrt(g h) / L and the linear wave"
              " w^2 = (g pi / L) tanh(pi h / L)\n", length);
  std::printf("| h (cm) | cells | omega (1/s) | against pi sqrt(g h)/L | against the linear wave |\n");
  for (double h : {2.0, 10.0, 25.0}) {
    const double sw = std::numbers::pi * std::sqrt(kG * h) / length;
    const double lin = std::sqrt(kG * std::numbers::pi / length * std::tanh(std::numbers::pi * h / length));
    double previous = 1e9;
    for (int n : {25, 50, 100, 200}) {
      const double om = standing_wave_omega(n, length, h, 3);
      std::printf("| %.0f | %d | %.4f | %+.2f%% | %+.2f%% |\n", h, n, om, 100 * (om - sw) / sw, 100 * (om - lin) / lin);
      const double err = std::abs(om - sw) / sw;
      EXPECT_LE(err, previous + 0.002) << h << " " << n;
      previous = err;
      if (n == 200) {
        EXPECT_LT(err, 0.01) << h;
      }
    }
  }
}

// --- the weir -------------------------------------------------------------------------------

struct WeirResult {
  double head = 0;        // steady surface over the crest's top, upstream (cm)
  double energy_head = 0; // with the approach velocity's head u^2 / (2 g)
  double outflow = 0;     // cc/s over the brink, per cm of width, the last second
};

/// A 100 cm channel whose bed rises smoothly (half a cosine) from x = 50 to 70 cm to a crest
/// p = 5 cm high, flat to the end, a free overfall (an abrupt step instead loses energy at
/// the step in any grid -- the hydrostatic reconstruction's momentum balance there -- and
/// the head over it came out 27-53 % above the law at every size); the channel is
/// fed q cm^2/s (per cm of width) at its upstream end, starting full to the crest's top;
/// 30 s to settle, measured over the last 2 s. The broad-crested weir law (ideal, critical depth on the crest):
/// q = (2/3)^(3/2) sqrt(g) H^(3/2), H the upstream energy head over the crest.
WeirResult weir(int n, double q) {
  const double length = 100.0, p = 5.0;
  BodyDef d = channel(n, length, [&](double) { return p; });
  d.bed.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * d.cell, f = std::clamp((x - 50.0) / 20.0, 0.0, 1.0);
    d.bed[i] = p * 0.5 * (1.0 - std::cos(std::numbers::pi * f));
  }
  d.inflows.push_back({"spring", {0.0, 5.0, 0.0, d.cell}, q * d.cell, 0, true});
  d.outflows.push_back({BodySide::x_max});
  World w(testing::audited());
  const BodyId b = w.add_body(d);
  const int settle = static_cast<int>(28.0 / w.def().dt), measure = static_cast<int>(2.0 / w.def().dt);
  for (int i = 0; i < settle; ++i) w.step();
  const Quanta before = w.ledger().bodies[0].outflow;
  for (int i = 0; i < measure; ++i) w.step();
  WeirResult r;
  r.outflow = to_cc(w.ledger().bodies[0].outflow - before) / (measure * w.def().dt) / d.cell;
  const BodySample s = w.sample_body(b, 30.0, 0.5 * d.cell);
  r.head = s.surface - p;
  r.energy_head = r.head + s.u * s.u / (2 * kG);
  return r;
}

TEST(FlowClosedForms, TheDischargeOverTheWeirFollowsTheBroadCrestedWeirLaw) {
  const double k = std::pow(2.0 / 3.0, 1.5) * std::sqrt(kG);
  std::printf("weir: q against (2/3)^(3/2) sqrt(g) H^(3/2), H the energy head over the crest\n");
  std::printf("| q (cm^2/s) | cell (cm) | outflow | H (cm) | law's q at H | error |\n");
  for (double q : {20.0, 50.0, 100.0}) {
    double previous = 1e9;
    for (int n : {50, 100, 200}) {
      const WeirResult r = weir(n, q);
      const double law = k * std::pow(r.energy_head, 1.5);
      const double err = (law - q) / q;
      std::printf("| %.0f | %.2f | %.2f | %.3f | %.2f | %+.2f%% |\n", q, 100.0 / n, r.outflow, r.energy_head, law, 100 * err);
      EXPECT_NEAR(r.outflow, q, 0.01 * q) << "not steady: " << q << " " << n;
      EXPECT_LE(std::abs(err), previous + 0.005);
      previous = std::abs(err);
      if (n == 200) {
        EXPECT_LT(std::abs(err), 0.05) << q;
      }
    }
  }
}

}  // namespace
}  // namespace pourlab::liquid
