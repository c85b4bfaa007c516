#pragma once
// Small helpers shared by the liquid tests.
#include <gtest/gtest.h>

#include <cmath>

#include "liquid/liquid.hpp"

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

}  // namespace pourlab::liquid::testing
