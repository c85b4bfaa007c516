#pragma once
// Small helpers shared by the liquid tests.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "liquid/broad_phase.hpp"
#include "liquid/liquid.hpp"
#include "liquid/random.hpp"

namespace pourlab::liquid::testing {

inline Pose at(double x, double y, double z, double theta = 0, double phi = 0) {
  Pose p;
  p.position = Vec3(x, y, z);
  p.orientation.theta = theta;
  p.orientation.phi = phi;
  return p;
}

/// The ledger balances exactly for every kind, and nothing is NaN.
inline void expect_exact_ledger(const World& w) {
  const Ledger l = w.ledger();
  for (std::size_t k = 0; k < l.kinds.size(); ++k) EXPECT_EQ(l.kinds[k].error(), 0) << "kind " << k;
  EXPECT_EQ(l.total.error(), 0);
  const ParticleView p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.z[i])) << i;
  }
  for (std::size_t v = 0; v < w.vessel_count(); ++v) {
    const VesselState s = w.vessel(w.vessel_id(v));
    EXPECT_TRUE(std::isfinite(s.level)) << s.name;
    EXPECT_GE(s.volume_cc, 0.0) << s.name;
  }
}

inline WorldDef audited(WorldDef d = default_world_def()) {
  d.audit_every_step = true;
  return d;
}

/// 1 to 12 boxes of cups' sizes scattered over 40 cm, some overlapping (broad phase tests).
inline std::vector<VesselBounds> scattered_boxes(Rng& rng) {
  std::vector<VesselBounds> bounds(1 + static_cast<std::size_t>(rng.uniform() * 12));
  for (VesselBounds& b : bounds) {
    const Vec3 c(rng.uniform(-20, 20), rng.uniform(0, 5), rng.uniform(-20, 20));
    const Vec3 half(rng.uniform(0.5, 4), rng.uniform(1, 5), rng.uniform(0.5, 4));
    b.lo = c - half;
    b.hi = c + half;
  }
  return bounds;
}

}  // namespace pourlab::liquid::testing
