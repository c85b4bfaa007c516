// The sloshing surface (issue 17, docs/slosh.md): the mode against the closed forms, the
// liquid orientation, a free decay in the world, a shake that spills, bounds at any drive,
// and a still vessel exactly as without the slosh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <numbers>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/slosh.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using testing::at;

constexpr double kG = 981.0;
constexpr double kPiD = std::numbers::pi;
const double kWaterNu = kinematic_viscosity(LiquidKind{});

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(SloshMode, CylinderMatchesTheClosedFormAtThreeFills) {
  const auto cup = geometry::parse_shape("cylinder:r=4,h=10");
  for (double depth : {2.0, 5.0, 9.0}) {
    SCOPED_TRACE(depth);
    const SloshMode m = slosh_mode(*cup, {}, kPiD * 16.0 * depth, kG, kWaterNu);
    ASSERT_TRUE(m.valid);
    const double closed = cylinder_slosh_frequency(4.0, depth, kG);
    EXPECT_LT(rel(m.omega[0], closed), 0.02);
    EXPECT_LT(rel(m.omega[1], closed), 0.02);
    EXPECT_LT(rel(m.depth, depth), 0.02);
  }
  // The closed form itself: w^2 = (g k / R) tanh(k h / R).
  EXPECT_NEAR(cylinder_slosh_frequency(4.0, 5.0, kG), std::sqrt(kG * 1.8412 / 4.0 * std::tanh(1.8412 * 5.0 / 4.0)), 1e-12);
}

TEST(SloshMode, BoxMatchesTheClosedFormAlongEachSideAtThreeFills) {
  const auto box = geometry::parse_shape("box:w=8,h=10,d=6");
  for (double spin : {0.0, 0.3}) {
    for (double depth : {2.0, 5.0, 9.0}) {
      SCOPED_TRACE(::testing::Message() << "depth " << depth << " spin " << spin);
      geometry::Orientation o;
      o.psi = spin;
      const SloshMode m = slosh_mode(*box, o, 48.0 * depth, kG, kWaterNu);
      ASSERT_TRUE(m.valid);
      EXPECT_LT(rel(m.omega[0], box_slosh_frequency(8.0, depth, kG)), 0.02);
      EXPECT_LT(rel(m.omega[1], box_slosh_frequency(6.0, depth, kG)), 0.02);
      // The axes follow the box's sides (its x axis laid flat).
      EXPECT_NEAR(std::abs(m.axis[0].dot(geometry::rotation(o).col(0))), 1.0, 1e-9);
    }
  }
  EXPECT_NEAR(box_slosh_frequency(8.0, 5.0, kG), std::sqrt(kG * kPiD / 8.0 * std::tanh(kPiD * 5.0 / 8.0)), 1e-12);
}

TEST(SloshMode, AFullHemisphereIsWithinTwoPercentOfTheHalfFullSphere) {
  // Budiansky (1960): the first mode of a half-full sphere has w^2 R / g = 1.5602. Neither a
  // cylinder nor a box: the equivalent tank's depth V / A = 2R/3 stands for the curved bottom.
  const auto bowl = geometry::parse_shape("hemisphere:r=5");
  const SloshMode m = slosh_mode(*bowl, {}, bowl->capacity({}) * (1 - 1e-9), kG, kWaterNu);
  ASSERT_TRUE(m.valid);
  EXPECT_LT(rel(m.omega[0] * m.omega[0] * 5.0 / kG, 1.5602), 0.02);
}

TEST(SloshMode, DampingGrowsWithViscosityAndStaysBounded) {
  double last = 0;
  for (double nu : {0.0, 0.01, 1.0, 100.0, 1e6}) {
    const double z = slosh_damping_ratio(nu, 4.0, 5.0, kG);
    EXPECT_GE(z, last);
    EXPECT_GE(z, kSurfaceDamping);
    EXPECT_LE(z, 2.0);
    last = z;
  }
  // Water in a 4 cm cup, deep: delta = 4.98 nu^0.5 R^-0.75 g^-0.25 (1 + small), z = delta / 2 pi.
  const double deep = 4.98 * std::sqrt(0.01) * std::pow(4.0, -0.75) * std::pow(kG, -0.25) / (2 * kPiD);
  EXPECT_NEAR(slosh_damping_ratio(0.01, 4.0, 40.0, kG), deep + kSurfaceDamping, 1e-6);
  for (double depth : {0.0, 1e-9, 1e-3, 1e9}) EXPECT_TRUE(std::isfinite(slosh_damping_ratio(0.01, 4.0, depth, kG)));
}

TEST(SloshMode, NeverNaNAndNoModeWithoutLiquid) {
  const auto cup = geometry::parse_shape("frustum:r0=3,r1=4.5,h=10");
  EXPECT_FALSE(slosh_mode(*cup, {}, 0.0, kG, kWaterNu).valid);
  std::uint64_t r = 7;
  const auto uniform = [&r] {
    r = r * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(r >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 300; ++i) {
    const geometry::Orientation o{(uniform() - 0.5) * 2 * kPiD, (uniform() - 0.5) * 2 * kPiD, uniform() * 6.0};
    const double v = uniform() * 500.0;
    const SloshMode m = slosh_mode(*cup, o, v, kG, kWaterNu);
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(std::isfinite(m.omega[k]) && m.omega[k] >= 0);
      EXPECT_TRUE(std::isfinite(m.zeta[k]));
    }
  }
}

/// The surface polygon as slosh_mode derived it before it skipped triangles (every edge of
/// every triangle, both ends' heights computed at each edge): widths along the mode's axes
/// and the mean of the crossings.
struct EdgeLoop {
  double width[2];
  geometry::Vec3 centre;
};
EdgeLoop every_edge(const geometry::Shape& shape, const geometry::Orientation& o, double volume, const SloshMode& m) {
  const geometry::Mat3 rot = geometry::rotation(o);
  const geometry::Vec3 u = rot.transpose() * geometry::Vec3::UnitY();
  const geometry::Vec3 a0 = rot.transpose() * m.axis[0], a1 = rot.transpose() * m.axis[1];
  const double level = shape.level_up(u, volume);
  const geometry::Mesh& mesh = shape.cavity_mesh();
  double lo0 = 1e300, hi0 = -1e300, lo1 = 1e300, hi1 = -1e300;
  geometry::Vec3 sum = geometry::Vec3::Zero();
  int count = 0;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const geometry::Vec3& p = mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])];
      const geometry::Vec3& q = mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>((i + 1) % 3)])];
      const double dp = u.dot(p) - level, dq = u.dot(q) - level;
      if ((dp < 0) == (dq < 0)) continue;
      const geometry::Vec3 x = p + (dp / (dp - dq)) * (q - p);
      lo0 = std::min(lo0, a0.dot(x));
      hi0 = std::max(hi0, a0.dot(x));
      lo1 = std::min(lo1, a1.dot(x));
      hi1 = std::max(hi1, a1.dot(x));
      sum += x;
      ++count;
    }
  return {{hi0 - lo0, hi1 - lo1}, sum / static_cast<double>(count)};
}

// The mode's mesh pass computes each vertex's height once and skips triangles wholly on one
// side of the plane (docs/slosh.md, "Cost"): the same crossings in the same order, so the
// widths and the centre are bit for bit those of the loop over every edge.
TEST(SloshMode, TheSurfacePolygonIsTheEveryEdgeLoopsBitForBit) {
  std::uint64_t seed = 17;
  auto next = [&] {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  int compared = 0;
  for (const char* text : {"hemisphere:r=5", "cylinder:r=4,h=10", "box:w=8,h=10,d=6", "frustum:r0=3,r1=4.5,h=10"}) {
    const auto shape = geometry::parse_shape(text);
    for (int i = 0; i < 40; ++i) {
      const geometry::Orientation o{(next() - 0.5) * 1.2, (next() - 0.5) * 1.2, next() * 6.0};
      const double volume = shape->capacity(o) * (0.05 + 0.9 * next());
      const SloshMode m = slosh_mode(*shape, o, volume, kG, kWaterNu);
      if (!m.valid) continue;
      SCOPED_TRACE(std::string(text) + " case " + std::to_string(i));
      const EdgeLoop ref = every_edge(*shape, o, volume, m);
      EXPECT_EQ(m.width[0], ref.width[0]);
      EXPECT_EQ(m.width[1], ref.width[1]);
      EXPECT_EQ(m.centre_local, ref.centre);
      ++compared;
    }
  }
  EXPECT_GT(compared, 120);
}

TEST(SloshOrientation, TheAnglesOfARotationGiveItBack) {
  for (double theta : {-2.0, 0.0, 0.7, 3.0})
    for (double phi : {-kPiD / 2, -1.0, 0.0, 0.4, kPiD / 2, 2.5})
      for (double psi : {0.0, 1.2, -2.9}) {
        const geometry::Mat3 r = geometry::rotation({theta, phi, psi});
        EXPECT_LT((geometry::rotation(orientation_of(r)) - r).norm(), 1e-12) << theta << " " << phi << " " << psi;
      }
}

TEST(SloshOrientation, ALevelSurfaceIsTheVesselsOwnAndATiltedOneTurnsIt) {
  const geometry::Orientation o{0.3, -0.2, 0.5};
  const geometry::Mat3 r = geometry::rotation(o);
  EXPECT_LT((geometry::rotation(liquid_orientation(r, Vec3::UnitY())) - r).norm(), 1e-12);
  // A surface sloping down towards +x (normal towards +x) is, to the liquid, the vessel
  // turned the other way: an upright cup's up axis leans towards -x.
  const Vec3 n = Vec3(0.2, 1.0, 0.0).normalized();
  const Vec3 axis = geometry::rotation(liquid_orientation(geometry::Mat3::Identity(), n)).col(1);
  EXPECT_NEAR(axis.x(), -n.x(), 1e-12);
  EXPECT_NEAR(axis.y(), n.y(), 1e-12);
}

/// A cylinder cup (r = 4, h = 10) with `cc`, at rest at x = 0, y = 20.
World cup_world(double cc, VesselId& id, bool slosh = true) {
  WorldDef d = testing::audited();
  d.slosh = slosh;
  d.has_floor = true;
  World w(d);
  VesselDef cup = testing::vessel_def("cylinder:r=4,h=10", at(0, 20, 0), "cup", {cc});
  cup.pour = PourModel::weir;
  cup.discharge_coefficient = kLipDischargeCoefficient;
  id = w.add_vessel(cup);
  return w;
}

/// x of a smooth move by `dist` cm over `dur` s from t0 (zero velocity at both ends).
double ease_x(double t, double t0, double dur, double dist) {
  const double f = std::clamp((t - t0) / dur, 0.0, 1.0);
  return dist * (f - std::sin(2 * kPiD * f) / (2 * kPiD));
}

TEST(SloshWorld, AFreeDecayHasTheModesPeriodAndDamping) {
  VesselId id;
  World w = cup_world(200.0, id);
  const double depth = 200.0 / (16 * kPiD);
  const double omega = cylinder_slosh_frequency(4.0, depth, kG);
  const double zeta = slosh_damping_ratio(kWaterNu, 4.0, depth, kG);
  // A short move, then still: the surface rocks freely about x.
  std::vector<double> t, s;
  for (int i = 0; i < 120 * 4; ++i) {
    const double time = w.time() + w.def().dt;
    w.set_pose(id, at(ease_x(time, 0.0, 0.15, 2.0), 20, 0));
    w.step();
    if (time > 0.2) {
      const VesselState v = w.vessel(id);
      t.push_back(time);
      s.push_back(v.surface_normal.x() / v.surface_normal.y());
    }
  }
  // Upward zero crossings, interpolated.
  std::vector<double> up;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s[i - 1] < 0 && s[i] >= 0) up.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-s[i - 1]) / (s[i] - s[i - 1]));
  ASSERT_GE(up.size(), 6u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  const double expected = 2 * kPiD / (omega * std::sqrt(1 - zeta * zeta));
  EXPECT_LT(rel(period, expected), 0.02) << period << " against " << expected;
  // The amplitude decays as exp(-zeta omega t): the peaks of the first and last cycles.
  const auto peak = [&](double from, double to) {
    double m = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (t[i] >= from && t[i] < to) m = std::max(m, std::abs(s[i]));
    return m;
  };
  const double a0 = peak(up[0], up[1]), a1 = peak(up[up.size() - 2], up.back());
  const double measured = std::log(a0 / a1) / (up[up.size() - 2] - up[0]);
  EXPECT_LT(rel(measured, zeta * omega), 0.1) << measured << " against " << zeta * omega;
  testing::expect_exact_ledger(w);
}

TEST(SloshWorld, AStillVesselIsExactlyAsWithoutTheSlosh) {
  // A tilted cup pouring at rest by the weir law, a cup under a tap, a full box: nothing
  // accelerates, so every hash and event is what it is without the slosh.
  World a(testing::audited()), b = [] {
    WorldDef d = testing::audited();
    d.slosh = false;
    return World(d);
  }();
  for (World* w : {&a, &b}) {
    VesselDef tilted = testing::vessel_def("cylinder:r=4,h=10", at(0, 20, 0, 0.9), "tilted", {400.0});
    tilted.pour = PourModel::weir;
    w->add_vessel(tilted);
    testing::add_vessel(*w, "cylinder:r=3,h=6", at(30, 5, 0), "under", {10.0});
    testing::add_vessel(*w, "box:w=8,h=10,d=8", at(-30, 5, 0), "box", {640.0});
    w->add_tap(testing::tap_def(Vec3(30, 30, 0), 20.0));
  }
  for (int i = 0; i < 600; ++i) {
    a.step();
    b.step();
    ASSERT_EQ(a.state_hash(), b.state_hash()) << "step " << i;
  }
  EXPECT_GT(a.ledger().vessels[0].poured_out, 0);
  for (std::size_t i = 0; i < a.vessel_count(); ++i) EXPECT_EQ(a.vessel(a.vessel_id(i)).slosh_angle, 0.0);
}

TEST(SloshWorld, AShakeWithoutTiltSpillsAndALevelSurfaceDoesNot) {
  // 2 cc under the brim, shaken sideways at the mode's frequency by 3 mm.
  double spilled[2] = {0, 0};
  for (bool slosh : {false, true}) {
    VesselId id;
    const double cap = 16 * kPiD * 10;
    World w = cup_world(cap - 2.0, id, slosh);
    const double omega = cylinder_slosh_frequency(4.0, 10.0, kG);
    for (int i = 0; i < 240; ++i) {
      const double time = w.time() + w.def().dt;
      w.set_pose(id, at(0.3 * std::sin(omega * time), 20, 0));
      w.step();
    }
    spilled[slosh ? 1 : 0] = cap - 2.0 - w.vessel(id).volume_cc;
    testing::expect_exact_ledger(w);
  }
  EXPECT_LT(spilled[0], 1e-6);  // the cc of the quanta, not a drop
  EXPECT_GT(spilled[1], 1.0);
}

TEST(SloshWorld, TwentyRadPerSecondAndRandomPosesStayBoundedAndFinite) {
  for (double cc : {0.0, 1.0, 150.0, 502.0}) {
    SCOPED_TRACE(cc);
    VesselId id;
    World w = cup_world(cc, id);
    std::uint64_t r = 11;
    const auto uniform = [&r] {
      r = r * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(r >> 11) * 0x1.0p-53;
    };
    for (int i = 0; i < 120 * 3; ++i) {
      const double time = w.time() + w.def().dt;
      Pose p;
      if (i < 120) {
        // Swung as a pendulum 15 cm below a hand, +-60 degrees at 20 rad/s.
        const double a = 1.05 * std::sin(20.0 * time);
        p.orientation.theta = a;
        p.position = Vec3(15 * std::sin(a), 40 - 15 * std::cos(a), 0);
      } else if (i < 240) {
        p.orientation.phi = 20.0 * time;  // spun over and over at 20 rad/s
        p.position = Vec3(0, 30, 0);
      } else {
        p = at((uniform() - 0.5) * 40, 20 + uniform() * 20, (uniform() - 0.5) * 40, (uniform() - 0.5) * 6, (uniform() - 0.5) * 6);
      }
      w.set_pose(id, p);
      w.step();
      const VesselState v = w.vessel(id);
      ASSERT_TRUE(std::isfinite(v.level) && std::isfinite(v.volume_cc) && std::isfinite(v.slosh_angle)) << i;
      ASSERT_TRUE(std::isfinite(v.surface_normal.x()) && std::isfinite(v.surface_normal.z())) << i;
      ASSERT_LE(v.slosh_angle, std::atan(kMaxSloshSlope) + 1e-12) << i;
    }
    testing::expect_exact_ledger(w);
  }
}

TEST(SloshWorld, ASettledSurfaceIsExactlyLevelAgain) {
  VesselId id;
  World w = cup_world(200.0, id);
  for (int i = 0; i < 120 * 60; ++i) {
    const double time = w.time() + w.def().dt;
    w.set_pose(id, at(ease_x(time, 0.0, 0.3, 5.0), 20, 0));
    w.step();
  }
  const VesselState v = w.vessel(id);
  EXPECT_EQ(v.slosh_angle, 0.0);
  EXPECT_EQ(v.surface_normal, Vec3::UnitY());
}

}  // namespace
}  // namespace pourlab::liquid
