// The lip flow model (engine/liquid/lip_flow.hpp): the head above the pour point, the weir
// law over the lip, and whole pours on several schedules and shapes, integrated here with a
// bare volume (V -= lip_outflow each step) so each property is the model's alone; the last
// tests run it inside the liquid world, where the ledger must stay exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "liquid/lip_flow.hpp"
#include "liquid/liquid.hpp"
#include "world_helpers.hpp"

namespace pourlab::liquid {
namespace {

using geometry::Orientation;
using geometry::parse_shape;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Orientation tilt(double degrees) {
  Orientation o;
  o.theta = degrees * kDeg;
  return o;
}

/// The closed cylinder (radius r, height l, centre C, axis y) below the world level H at tilt
/// a about z, by a fine quadrature across the disc: an independent check of LipHead.
double closed_cylinder_below(double r, double l, double a, double level) {
  const double s = std::sin(a), c = std::cos(a);
  const int n = 4000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * kPi / n;
    const double x = -r * std::cos(t);  // vessel x; the cup tips towards -x for theta > 0
    const double y_top = (level + x * s) / c;  // world y = -x sin a + y cos a
    sum += 2 * r * r * std::sin(t) * std::sin(t) * (kPi / n) * std::clamp(y_top + l / 2, 0.0, l);
  }
  return sum;
}

TEST(LipHead, MatchesTheClosedCylinderAboveThePourPoint) {
  const auto cup = parse_shape("cylinder:r=4,h=10");
  for (double deg : {30.0, 50.0, 70.0, 85.0}) {
    const Orientation o = tilt(deg);
    const LipHead head(*cup, o);
    const double fy = cup->pour_point(o).y();
    for (double dz : {0.2, 0.5, 1.0, 2.0}) {
      const double exact = closed_cylinder_below(4, 10, deg * kDeg, fy + dz) -
                           closed_cylinder_below(4, 10, deg * kDeg, fy);
      // The cavity mesh is a 64-gon: its area is 0.16 % short.
      EXPECT_NEAR(head.volume(dz), exact, 0.01 * exact + 1e-3) << deg << " deg, dz " << dz;
    }
  }
}

TEST(LipHead, HeadInvertsVolumeAndIsMonotone) {
  for (const char* spec : {"cylinder:r=4,h=10", "box:w=8,h=10,d=6", "frustum:r0=3,r1=4.5,h=9", "hemisphere:r=5"}) {
    const auto shape = parse_shape(spec);
    for (double deg : {0.0, 20.0, 60.0, 90.0, 120.0}) {
      const LipHead head(*shape, tilt(deg));
      double last = 0;
      for (double e : {0.01, 0.5, 3.0, 20.0, 100.0, 400.0, 2000.0}) {
        const double h = head.head(e);
        ASSERT_TRUE(std::isfinite(h)) << spec << " " << deg;
        EXPECT_GT(h, last) << spec << " " << deg << " deg, excess " << e;
        EXPECT_NEAR(head.volume(h), e, 1e-6 * e) << spec << " " << deg << " deg";
        last = h;
      }
      EXPECT_EQ(head.head(0.0), 0.0);
      EXPECT_EQ(head.head(-5.0), 0.0);
    }
  }
}

TEST(LipHead, AtNinetyDegreesTheCylinderHoldsACircularSegmentTimesItsLength) {
  // Mouth vertical, F its lowest point: the liquid above F is a horizontal cylinder's
  // segment of depth dz, r^2 acos(1 - dz/r) - (r - dz) sqrt(2 r dz - dz^2), over length 10.
  const auto cup = parse_shape("cylinder:r=4,h=10");
  const LipHead head(*cup, tilt(90));
  for (double dz : {0.5, 1.0, 1.7}) {
    const double seg = 16 * std::acos(1 - dz / 4) - (4 - dz) * std::sqrt(8 * dz - dz * dz);
    EXPECT_NEAR(head.volume(dz), 10 * seg, 0.01 * 10 * seg) << dz;
  }
}

TEST(Weir, RectangularLipIsTheTextbookLaw) {
  // A box tilted about z pours over its 6 cm edge: Q = Cd (2/3) b sqrt(2 g) h^1.5.
  const auto box = parse_shape("box:w=8,h=10,d=6");
  const LipFlowParams p;
  for (double h : {0.1, 0.5, 1.5}) {
    const double expect = p.discharge_coefficient * (2.0 / 3.0) * 6 * std::sqrt(2 * p.gravity) * std::pow(h, 1.5);
    EXPECT_NEAR(weir_discharge(*box, tilt(50), h, p), expect, 1e-6 * expect) << h;
  }
}

TEST(Weir, RoundLipAtSmallHeadGoesLikeHeadSquared) {
  // docs/model.md section 5: Q ~ Cd (pi/2) sqrt(g R) h^2 for a vertical circular mouth.
  const auto cup = parse_shape("cylinder:r=4,h=10");
  LipFlowParams p;
  p.discharge_coefficient = 0.6;
  const double h = 0.05;
  const double expect = 0.6 * (kPi / 2) * std::sqrt(981.0 * 4) * h * h;
  EXPECT_NEAR(weir_discharge(*cup, tilt(90), h, p), expect, 0.01 * expect);
  // R = 4 cm, h = 5 mm: "about 15 ml/s with Cd = 0.6".
  EXPECT_NEAR(weir_discharge(*cup, tilt(90), 0.5, p), 15.0, 1.0);
}

TEST(Weir, ZeroWithoutHeadAndIncreasingInHead) {
  for (const char* spec : {"cylinder:r=4,h=10", "box:w=8,h=10,d=6", "frustum:r0=3,r1=4.5,h=9", "hemisphere:r=5"}) {
    const auto shape = parse_shape(spec);
    for (double deg : {10.0, 45.0, 80.0, 90.0}) {
      EXPECT_EQ(weir_discharge(*shape, tilt(deg), 0.0, {}), 0.0);
      EXPECT_EQ(weir_discharge(*shape, tilt(deg), -1.0, {}), 0.0);
      double last = 0;
      for (double h = 0.01; h < 6; h *= 1.5) {
        const double q = weir_discharge(*shape, tilt(deg), h, {});
        EXPECT_GT(q, last) << spec << " " << deg << " deg, h " << h;
        last = q;
      }
    }
  }
}

TEST(LipOutflow, NothingBelowCapacityAndNeverMoreThanTheExcess) {
  const auto cup = parse_shape("cylinder:r=4,h=10");
  LipFlowStep s;
  s.shape = cup.get();
  s.orientation = tilt(60);
  for (double e : {-10.0, 0.0}) {
    s.excess_cc = e;
    EXPECT_EQ(lip_outflow(s).volume_cc, 0.0);
  }
  // Over many excesses, steps and tilts (with the previous orientation both ways).
  double last = 0;
  for (double e : {1e-6, 0.01, 1.0, 10.0, 100.0, 300.0}) {
    for (double dt : {1.0 / 480, 1.0 / 120, 1.0 / 30, 0.5}) {
      for (double prev : {55.0, 60.0, 65.0}) {
        s.excess_cc = e;
        s.dt = dt;
        s.previous_orientation = tilt(prev);
        const LipFlowResult r = lip_outflow(s);
        EXPECT_GE(r.volume_cc, 0.0);
        EXPECT_LE(r.volume_cc, e);
        EXPECT_TRUE(std::isfinite(r.head_cm) && std::isfinite(r.rate_cc_s));
      }
    }
    s.dt = 1.0 / 120;
    s.previous_orientation.reset();
    const double v = lip_outflow(s).volume_cc;
    EXPECT_GT(v, last) << "more excess pours more, " << e;
    last = v;
  }
}

/// A held vessel's volume under a tilt schedule (degrees at time t), the model alone.
struct Pour {
  std::vector<double> volume, capacity, rate;
};
template <class Schedule>
Pour pour(const geometry::Shape& shape, double fill, Schedule deg_at, double seconds, double dt,
          LipFlowParams params = {}) {
  Pour p;
  double v = fill;
  Orientation prev = tilt(deg_at(0.0));
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 1; i <= steps; ++i) {
    const Orientation o = tilt(deg_at(i * dt));
    LipFlowStep s;
    s.shape = &shape;
    s.orientation = o;
    s.previous_orientation = prev;
    s.excess_cc = v - shape.capacity(o);
    s.dt = dt;
    s.params = params;
    const double out = lip_outflow(s).volume_cc;
    v -= out;
    p.volume.push_back(v);
    p.capacity.push_back(shape.capacity(o));
    p.rate.push_back(out / dt);
    prev = o;
  }
  return p;
}

auto ramp(double start, double rate, double to) {
  return [=](double t) { return std::clamp((t - start) * rate, 0.0, to); };
}

TEST(LipPour, TheReferenceScheduleLagsTheCapacityAndHoldsLiquidAtNinety) {
  // docs/reference/pour_sph_A.csv: 300 cc, 30 deg/s from 0.5 s to 90 deg. The SPH cup still holds
  // 80.6 cc at 3.5 s and pours at most ~225 cc/s; the instant model holds 0 and pours in
  // lumps. Bounds here are generous: the model's whole curve is compared in the docs.
  const auto cup = parse_shape("cylinder:r=4,h=10");
  const double dt = 1.0 / 120;
  const Pour p = pour(*cup, 300, ramp(0.5, 30, 90), 5.5, dt);
  const auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t / dt)) - 1; };
  EXPECT_NEAR(p.volume[at(3.5)], 80.6, 10.0);
  EXPECT_GT(p.volume[at(2.1)], 299.0);  // 48 deg: capacity 279 but barely started
  EXPECT_LT(p.volume[at(5.5)], 10.0);
  const double peak = *std::max_element(p.rate.begin(), p.rate.end());
  EXPECT_GT(peak, 180.0);
  EXPECT_LT(peak, 270.0);
  for (std::size_t i = 0; i < p.volume.size(); ++i) {
    const double before = i > 0 ? p.volume[i - 1] : 300.0;
    EXPECT_GE(p.volume[i], std::min(before, p.capacity[i]) - 1e-9) << "never pours below capacity, step " << i;
    if (i > 0) {
      EXPECT_LE(p.volume[i], p.volume[i - 1]) << "a held pour never refills, step " << i;
    }
  }
}

TEST(LipPour, IndependentOfTheStep) {
  const auto cup = parse_shape("cylinder:r=4,h=10");
  // The world's step (1/120 s) against one four times finer: the same pour to 0.3 cc.
  const Pour coarse = pour(*cup, 300, ramp(0.5, 30, 90), 5.5, 1.0 / 120);
  const Pour fine = pour(*cup, 300, ramp(0.5, 30, 90), 5.5, 1.0 / 480);
  for (double t : {2.5, 3.0, 3.5, 4.5, 5.5}) {
    const double a = coarse.volume[static_cast<std::size_t>(std::lround(t * 120)) - 1];
    const double b = fine.volume[static_cast<std::size_t>(std::lround(t * 480)) - 1];
    EXPECT_NEAR(a, b, 0.3) << "t = " << t;
  }
}

TEST(LipPour, SlowTiltStoppingAtFortyFiveNeverSpills) {
  // Capacity at 45 deg is 301.6 cc: 300 cc stays in, however slowly or long it is held.
  const auto cup = parse_shape("cylinder:r=4,h=10");
  const Pour p = pour(*cup, 300, ramp(0.5, 5, 45), 20.0, 1.0 / 120);
  for (double v : p.volume) ASSERT_EQ(v, 300.0);
}

TEST(LipPour, FastTiltToSixtyAndHoldDrainsTowardsCapacity) {
  // 180 deg/s to 60 deg (capacity 172.5 cc), held 6 s: the rate peaks once, then falls off
  // as the head drains; the volume approaches capacity from above and never passes it.
  const auto cup = parse_shape("cylinder:r=4,h=10");
  const double dt = 1.0 / 120;
  const Pour p = pour(*cup, 300, ramp(0.2, 180, 60), 6.5, dt);
  const double vm = cup->capacity(tilt(60));
  const std::size_t held = static_cast<std::size_t>(std::lround(0.6 / dt));  // 0.1 s after reaching 60
  for (std::size_t i = held + 1; i < p.rate.size(); ++i) EXPECT_LE(p.rate[i], p.rate[i - 1] + 1e-9) << i;
  EXPECT_GE(p.volume.back(), vm);
  EXPECT_LT(p.volume.back() - vm, 0.25 * (300 - vm));  // most of the 127.5 cc excess is out
  // A fast tilt outruns the lip: at 60 deg the cup still holds far more than capacity.
  EXPECT_GT(p.volume[static_cast<std::size_t>(std::lround(0.53 / dt))], vm + 60);
}

TEST(LipPour, OtherShapesPourSensibly) {
  for (const char* spec : {"box:w=8,h=10,d=8", "frustum:r0=3,r1=4.5,h=10", "cylinder:r=3,h=12,wall=0.3"}) {
    const auto shape = parse_shape(spec);
    const double fill = 0.6 * shape->capacity(tilt(0));
    const Pour p = pour(*shape, fill, ramp(0.5, 30, 90), 6.0, 1.0 / 120);
    for (std::size_t i = 0; i < p.volume.size(); ++i) {
      ASSERT_TRUE(std::isfinite(p.volume[i])) << spec;
      const double before = i > 0 ? p.volume[i - 1] : fill;
      EXPECT_GE(p.volume[i], std::min(before, p.capacity[i]) - 1e-9) << spec << " step " << i;
      EXPECT_LE(p.volume[i], before) << spec << " step " << i;
      if (p.capacity[i] >= fill) {
        EXPECT_EQ(p.volume[i], fill) << spec << ": it poured before it had to, step " << i;
      }
    }
    EXPECT_LT(p.volume.back(), 0.05 * fill) << spec << " ends nearly empty at 90 deg";
    // A real pour lags: at 90 deg (t = 3.5 s) it still holds some of its liquid.
    EXPECT_GT(p.volume[static_cast<std::size_t>(std::lround(3.5 * 120)) - 1], 0.05 * fill) << spec;
  }
}

/// The pour schedule in a world: a held cylinder pivoting about its rim centre.
struct PourWorld {
  World world{testing::audited()};
  VesselId cup;
  Vec3 pivot{0, 20, 0};
  explicit PourWorld(const char* spec, double fill) {
    VesselDef d;
    d.name = "cup";
    d.shape = parse_shape(spec);
    d.contents_cc = {fill};
    d.pour = PourModel::weir;
    d.discharge_coefficient = kLipDischargeCoefficient;
    d.held = true;
    d.pose = pose_at(0);
    cup = world.add_vessel(d);
  }
  Pose pose_at(double deg) const {
    // Pivot at the rim centre, (0, 5, 0) in the vessel frame: C = pivot - R (0, 5, 0).
    Pose p;
    p.orientation = tilt(deg);
    p.position = pivot - geometry::rotation(p.orientation) * Vec3(0, 5, 0);
    return p;
  }
  /// Steps until `seconds` with the tilt schedule deg_at(t); after each step, then(t).
  template <class Schedule, class Then>
  void run(Schedule deg_at, double seconds, Then then) {
    const double dt = world.def().dt;
    for (int i = 1; i <= static_cast<int>(std::lround(seconds / dt)); ++i) {
      world.set_pose(cup, pose_at(deg_at(i * dt)));
      world.step();
      then(i * dt);
    }
  }
};

TEST(LipWorld, ASlowFlowDoesNotHangOverTheLip) {
  // Held at 60 deg the weir flow falls under one particle per step (12 cc/s at N = 10 and
  // 120 steps/s) while 30-40 cc still stand over the lip; the world must keep pouring them.
  PourWorld p("cylinder:r=4,h=10", 300);
  p.run(ramp(0.2, 180, 60), 12.0, [](double) {});
  const VesselState s = p.world.vessel(p.cup);
  EXPECT_GE(s.volume_cc, s.capacity_cc - 1e-6);
  EXPECT_LT(s.volume_cc - s.capacity_cc, 20.0);
  testing::expect_exact_ledger(p.world);
}

TEST(LipWorld, SlowTiltToFortyFiveSpillsNothing) {
  PourWorld p("cylinder:r=4,h=10", 300);
  p.run(ramp(0.5, 5, 45), 12.0, [](double) {});
  EXPECT_EQ(p.world.ledger().vessels[p.cup.index].poured_out, 0);
  EXPECT_EQ(p.world.vessel_quanta(p.cup, 0), to_quanta(300));
  testing::expect_exact_ledger(p.world);
}

TEST(LipWorld, WeirPourInTheWorldKeepsTheLedgerExact) {
  // Everything that leaves the cup becomes particles: poured_out equals what the cup lost,
  // and the ledger balances to the quantum after every step (audited world).
  PourWorld p("cylinder:r=4,h=10", 300);
  double lost_at_90 = 0;
  p.run(ramp(0.5, 30, 90), 5.5, [&](double t) {
    if (std::abs(t - 3.5) < 1e-9) lost_at_90 = 300 - p.world.vessel(p.cup).volume_cc;
  });
  testing::expect_exact_ledger(p.world);
  const Ledger l = p.world.ledger();
  EXPECT_EQ(l.vessels[p.cup.index].poured_out, to_quanta(300) - l.total.in_vessels);
  EXPECT_NEAR(lost_at_90, 300 - 80.6, 10.0);
}

}  // namespace
}  // namespace pourlab::liquid
