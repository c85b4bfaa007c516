// The dip solver (11): bracketed, always converges; the paper's iteration (21) does not when
// the dipped vessel is nearly as wide as the pot.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/geometry.hpp"
#include "liquid/dip_solver.hpp"
#include "test_box.hpp"

namespace pourlab::liquid {
namespace {

// Upright boxes with closed forms: pot W x W x 40 (C at 20 above its bottom), a solid-bodied
// box w x w x 10 dipped with its bottom `depth` cm below the undisturbed surface. With
// A = W^2 and a = w^2 the level solves A (H + 20) = V + a (H + 20 - bottom), bottom being
// the dipped box's bottom above the pot's, so H + 20 = (V - a bottom) / (A - a).
struct Boxes {
  std::shared_ptr<const geometry::Shape> pot, cup;
  DipProblem problem;
  double exact_level;
};

Boxes boxes(double W, double w, double volume, double bottom) {
  Boxes b;
  b.pot = testing::test_box(W, 40, W);
  b.cup = testing::test_box(w, 10, w);
  b.problem.pot = b.pot.get();
  b.problem.volume = volume;
  // Pot C at y = 20 (bottom at 0); cup C at bottom + 5.
  b.problem.dipped.push_back({b.cup.get(), {}, 20.0 - (bottom + 5.0)});
  const double A = W * W, a = w * w;
  b.exact_level = (volume - a * bottom) / (A - a) - 20.0;
  return b;
}

TEST(DipSolver, MatchesTheClosedForm) {
  const Boxes b = boxes(20, 5, 4000, 3);  // undisturbed depth 10, cup bottom at 3
  const DipSolution s = solve_dip(b.problem);
  EXPECT_FALSE(s.full);
  EXPECT_NEAR(s.level, b.exact_level, 1e-8);
  EXPECT_LT(s.evaluations, 40);
  const PaperIterationResult p = paper_iteration(b.problem, 1e-9, 100);
  EXPECT_TRUE(p.converged);  // a narrow cup: (21) is fine here
  EXPECT_NEAR(p.level, b.exact_level, 1e-7);
}

TEST(DipSolver, NearlyAsWideAsThePotPaperIterationFailsOursConverges) {
  // w / W = 0.99995: the map (21) has slope a / A = 0.9999, so each iteration removes only
  // 0.01 % of the error. Far from the "few iterations" the paper reports, a thousand leave
  // the level centimetres off; the bracketed solver needs a few dozen evaluations.
  // Undisturbed depth 3.01, cup bottom at 3: the surface settles at depth d = 8 exactly
  // (400 d = V + a (d - 3) with V chosen so).
  const double W = 20, w = 19.999, a = w * w;
  const double V = 400.0 * 8.0 - a * 5.0;
  const Boxes b = boxes(W, w, V, 3);
  ASSERT_NEAR(b.exact_level + 20.0, 8.0, 1e-9);
  const PaperIterationResult p = paper_iteration(b.problem, 1e-9, 1000);
  EXPECT_FALSE(p.converged);
  EXPECT_GT(std::abs(p.level - b.exact_level), 1.0);
  const DipSolution s = solve_dip(b.problem);
  EXPECT_FALSE(s.full);
  EXPECT_NEAR(s.level, b.exact_level, 1e-7);
  EXPECT_LT(s.evaluations, 90);
}

TEST(DipSolver, FindsTheLowestRootWhenBodiesOverlap) {
  // Nothing stops a user pushing a vessel through another's wall. A box wider than the pot
  // (slope of (21) above 1) with its bottom above the undisturbed surface: f has two roots,
  // and the physical one is the lowest (liquid fills from the bottom): the undisturbed level.
  const Boxes b = boxes(20, 21, 800, 3);  // undisturbed depth 2, cup bottom at 3
  const DipSolution s = solve_dip(b.problem);
  EXPECT_FALSE(s.full);
  EXPECT_NEAR(s.level + 20.0, 2.0, 1e-7);
}

TEST(DipSolver, TwoCupsAtOnceSumTheirDisplacement) {
  auto pot = testing::test_box(30, 40, 30);
  auto c1 = testing::test_box(5, 10, 5), c2 = testing::test_box(8, 10, 8);
  DipProblem pr;
  pr.pot = pot.get();
  pr.volume = 9000;  // depth 10 undisturbed
  pr.dipped.push_back({c1.get(), {}, 20.0 - (2.0 + 5.0)});  // bottom at 2
  pr.dipped.push_back({c2.get(), {}, 20.0 - (4.0 + 5.0)});  // bottom at 4
  // 900 d = 9000 + 25 (d - 2) + 64 (d - 4)  =>  d = (9000 - 50 - 256) / (900 - 89)
  const double d = (9000.0 - 50.0 - 256.0) / (900.0 - 89.0);
  const DipSolution s = solve_dip(pr);
  EXPECT_NEAR(s.level + 20.0, d, 1e-8);
  EXPECT_NEAR(s.displaced, 25 * (d - 2) + 64 * (d - 4), 1e-6);
}

TEST(DipSolver, AlwaysConvergesOverRandomRealShapes) {
  // Tilted real pots and cups, random volumes and depths: the solution is inside the
  // bracket and f is near zero (or the pot is full), in a bounded number of evaluations.
  const auto pot = geometry::parse_shape("cylinder:r=10,h=20");
  const auto cup = geometry::parse_shape("hemisphere:r=5,wall=0.3");
  std::uint64_t s = 12345;
  const auto rnd = [&s] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 200; ++i) {
    DipProblem pr;
    pr.pot = pot.get();
    pr.orientation.phi = 0.6 * (rnd() - 0.5);
    pr.volume = rnd() * pot->capacity(pr.orientation);
    geometry::Orientation co;
    co.phi = 2.0 * (rnd() - 0.5);
    pr.dipped.push_back({cup.get(), co, 20.0 * (rnd() - 0.5)});
    const DipSolution sol = solve_dip(pr, 1e-9);
    ASSERT_TRUE(std::isfinite(sol.level));
    EXPECT_LE(sol.evaluations, 90);
    if (!sol.full) {
      const double f = pot->volume(pr.orientation, sol.level) - displaced_volume(pr, sol.level) - pr.volume;
      EXPECT_LT(std::abs(f), 1e-4) << i;
    }
  }
}

}  // namespace
}  // namespace pourlab::liquid
