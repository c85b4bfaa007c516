#pragma once
// Small helpers shared by the liquid tests.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geometry/geometry.hpp"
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

/// A VesselDef with these fields and every other one at its default (held, pour and
/// discharge_coefficient: set them on the result where a test needs them).
inline VesselDef vessel_def(std::shared_ptr<const geometry::Shape> shape, const Pose& pose,
                            std::string name = VesselDef{}.name, std::vector<double> contents_cc = {}) {
  VesselDef v;
  v.name = std::move(name);
  v.shape = std::move(shape);
  v.pose = pose;
  v.contents_cc = std::move(contents_cc);
  return v;
}
inline VesselDef vessel_def(std::string_view shape_spec, const Pose& pose, std::string name = VesselDef{}.name,
                            std::vector<double> contents_cc = {}) {
  return vessel_def(geometry::parse_shape(shape_spec), pose, std::move(name), std::move(contents_cc));
}

/// w.add_vessel(vessel_def(...)).
inline VesselId add_vessel(World& w, std::shared_ptr<const geometry::Shape> shape, const Pose& pose,
                           std::string name = VesselDef{}.name, std::vector<double> contents_cc = {}) {
  return w.add_vessel(vessel_def(std::move(shape), pose, std::move(name), std::move(contents_cc)));
}
inline VesselId add_vessel(World& w, std::string_view shape_spec, const Pose& pose, std::string name = VesselDef{}.name,
                           std::vector<double> contents_cc = {}) {
  return w.add_vessel(vessel_def(shape_spec, pose, std::move(name), std::move(contents_cc)));
}

/// A TapDef with these fields and every other one at its default (name "tap", pointing
/// down, speed 0, on: set them on the result where a test needs them).
inline TapDef tap_def(const Vec3& position, double rate_cc_s, double radius = TapDef{}.radius,
                      KindId kind = TapDef{}.kind) {
  TapDef t;
  t.position = position;
  t.radius = radius;
  t.rate_cc_s = rate_cc_s;
  t.kind = kind;
  return t;
}

/// w.add_tap(tap_def(...)).
inline TapId add_tap(World& w, const Vec3& position, double rate_cc_s, double radius = TapDef{}.radius,
                     KindId kind = TapDef{}.kind) {
  return w.add_tap(tap_def(position, rate_cc_s, radius, kind));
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
