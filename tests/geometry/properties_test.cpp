// Properties over random orientations: v monotone in H, h(v(H)) = H, capacity continuous in
// tilt, psi changes nothing for round shapes, mirror-symmetric shapes give mirrored results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "geometry/geometry.hpp"

using namespace pourlab::geometry;

namespace {

const std::string kShapes[] = {
    "hemisphere:r=5", "box:w=30,h=30,d=30", "box:w=3,h=5,d=2", "cylinder:r=4,h=12",
    "frustum:r0=3,r1=4,h=10", "frustum:r0=4,r1=1,h=6", "cylinder:r=2,h=3,wall=0.3",
    "stack:frustum:r0=5,r1=1.5,h=8;cylinder:r=1.5,h=6",
    // Meshes: the polyhedron's own level solver (a convex part) and the composite one.
    std::string(POURLAB_MESHES) + "/cup64.obj", std::string(POURLAB_MESHES) + "/flask.obj"};

Orientation random_orientation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> a(-3.2, 3.2);
  return {a(rng), a(rng), a(rng)};
}

}  // namespace

TEST(Properties, VolumeIsMonotoneAndLevelInvertsIt) {
  std::mt19937_64 rng(7);
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    for (int k = 0; k < 40; ++k) {
      const Orientation o = random_orientation(rng);
      const double lo = s->lowest(o), top = s->pour_point(o).y();
      const double vm = s->capacity(o);
      ASSERT_TRUE(std::isfinite(vm));
      double last = 0;
      for (int i = 0; i <= 50; ++i) {
        const double H = lo + (top - lo) * i / 50.0;
        const double v = s->volume(o, H);
        ASSERT_GE(v, last - 1e-12 * vm) << spec;
        last = v;
        if (v > 1e-6 * vm && v < (1 - 1e-6) * vm) {
          // h(v(H)) = H to the precision the slope allows.
          const double h = s->level(o, v);
          ASSERT_NEAR(s->volume(o, h), v, 1e-11 * vm) << spec << " i=" << i;
          ASSERT_NEAR(h, H, 1e-8 * (top - lo)) << spec << " i=" << i;
        }
      }
      ASSERT_NEAR(last, vm, 1e-12 * std::max(vm, 1.0)) << spec;
      // h monotone in V.
      double hl = s->level(o, 0);
      for (int i = 1; i <= 40; ++i) {
        const double h = s->level(o, vm * i / 40.0);
        ASSERT_GE(h, hl - 1e-12 * s->radius()) << spec;
        hl = h;
      }
    }
  }
}

TEST(Properties, CapacityIsContinuousInTilt) {
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    double last = s->capacity({0, 0, 0.3});
    for (double phi = 0.001; phi <= 3.1416; phi += 0.001) {
      const double c = s->capacity({0.2 * phi, phi, 0.3});
      // The most the capacity may change over a step: the mouth's area x the drop of the
      // rim, bounded by the vessel's size; a jump would be far larger.
      ASSERT_NEAR(c, last, 0.02 * std::pow(s->radius(), 3)) << spec << " phi=" << phi;
      last = c;
    }
  }
}

TEST(Properties, PsiSpinsRoundShapesWithoutChangingThem) {
  for (const char* spec : {"hemisphere:r=5", "cylinder:r=4,h=12", "frustum:r0=3,r1=4,h=10"}) {
    const auto s = parse_shape(spec);
    for (double psi : {0.3, 1.7, -2.5}) {
      const Orientation a{0.4, 0.6, 0}, b{0.4, 0.6, psi};
      EXPECT_NEAR(s->capacity(a), s->capacity(b), 1e-10 * s->capacity(a)) << spec;
      EXPECT_NEAR(s->level(a, 50), s->level(b, 50), 1e-10) << spec;
      EXPECT_NEAR(s->pour_point(a).y(), s->pour_point(b).y(), 1e-12) << spec;
    }
  }
}

TEST(Properties, MirrorSymmetricShapesGiveMirroredResults) {
  // Tilting by +phi or -phi (or +theta, -theta) mirrors the vessel: same capacity and level,
  // mirrored pour point.
  for (const std::string& spec : kShapes) {
    if (spec.ends_with(".obj")) continue;  // a 63-gon is not mirror-symmetric in x
    const auto s = parse_shape(spec);
    for (double t : {0.2, 0.9, 1.4, 2.0}) {
      const Orientation a{0, t, 0}, b{0, -t, 0};
      EXPECT_NEAR(s->capacity(a), s->capacity(b), 1e-10 * s->capacity({})) << spec;
      const double v = 0.4 * s->capacity(a);
      EXPECT_NEAR(s->level(a, v), s->level(b, v), 1e-9 * s->radius()) << spec;
      const Vec3 fa = s->pour_point(a), fb = s->pour_point(b);
      EXPECT_NEAR(fa.y(), fb.y(), 1e-12 * s->radius()) << spec;
      const Orientation c{t, 0, 0}, d{-t, 0, 0};
      EXPECT_NEAR(s->capacity(c), s->capacity(d), 1e-10 * s->capacity({})) << spec;
    }
  }
  // The cube: tilting about z or about x is the same by its symmetry.
  const auto cube = parse_shape("box:w=2,h=2,d=2");
  for (double t : {0.1, 0.5, 0.785, 1.2})
    EXPECT_NEAR(cube->capacity({t, 0, 0}), cube->capacity({0, t, 0}), 1e-12 * 8);
}

TEST(Properties, AtOrientationIsCapacityPourPointAndLowestOuterBitForBit) {
  // The liquid world takes the three from at_orientation (one u for all): each must be what
  // its own function gives, to the last bit, or a replay would move. A (coarse) tabled shape
  // too, for the default that forwards.
  std::mt19937_64 rng(17);
  for (const std::string& spec : kShapes) {
    const auto exact = parse_shape(spec);
    const auto both = {exact, spec == kShapes[0] ? tabled_at(exact, 8, 16) : exact};
    for (const auto& shape : both) {
      for (int i = 0; i < 200; ++i) {
        const Orientation o = i == 0 ? Orientation{} : random_orientation(rng);
        const Shape::AtOrientation a = shape->at_orientation(o, rotation(o), Shape::kWithCapacity | Shape::kWithLowestOuter);
        EXPECT_EQ(a.capacity, shape->capacity(o)) << spec;
        EXPECT_EQ(a.pour_point, shape->pour_point(o)) << spec;
        EXPECT_EQ(a.lowest_outer, shape->lowest_outer(o)) << spec;
        EXPECT_EQ(a.up, up_in_vessel(o)) << spec;
        EXPECT_EQ(shape->at_orientation(o, rotation(o), 0).lowest_outer, 0.0);
        EXPECT_EQ(shape->at_orientation(o, rotation(o), 0).capacity, 0.0);
      }
    }
  }
}

TEST(Properties, CapacityTiltedIsTheCutWithinItsTable) {
  // Round shapes interpolate their table over the tilt; the error bound quoted in
  // geometry.hpp and docs/slosh.md ("Cost"). Any other shape gives the cut itself.
  std::mt19937_64 rng(24);
  for (const std::string& spec : kShapes) {
    const auto s = parse_shape(spec);
    double worst = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 u = up_in_vessel(random_orientation(rng));
      const double exact = s->capacity_up(u), tilted = s->capacity_tilted(u);
      worst = std::max(worst, std::abs(tilted - exact));
      ASSERT_TRUE(std::isfinite(tilted)) << spec;
    }
    const bool round = spec.rfind("hemisphere", 0) == 0 || spec.rfind("cylinder", 0) == 0 ||
                       spec.rfind("frustum", 0) == 0 || spec.rfind("stack", 0) == 0;
    if (!round && spec.find(".obj") == std::string::npos) {
      EXPECT_EQ(worst, 0.0) << spec;
    }
    EXPECT_LT(worst, 2e-5 * s->capacity({})) << spec;  // cc
    std::printf("%-50s capacity_tilted: largest error %.2e cc of %.1f\n", spec.c_str(), worst, s->capacity({}));
  }
}
