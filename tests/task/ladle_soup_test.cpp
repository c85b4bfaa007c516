// ladle_soup.lua's demo really uses the flowing body (issue 19; docs/flow.md, "The exercise"):
// its stir sets the pot's soup turning with the ladle's rim above the surface (so the ladle
// draws nothing while it swings), the dip under the surface fills the ladle through its mouth,
// and each bowl gets one full ladle, every quantum accounted for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "task/session.hpp"
#include "task_test_support.hpp"

namespace pourlab::task {
namespace {

// L = sum over the pot's cells of (x w - z u) h, about the pot's axis (x = z = 0), cm^4/s.
double turning(const liquid::World& w) {
  double sum = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      const double x = -12 + i + 0.5, z = -12 + j + 0.5;
      const liquid::BodySample p = w.sample_body(liquid::BodyId{0}, x, z);
      sum += (x * p.w - z * p.u) * p.depth;
    }
  return sum;
}

double volume_of(const liquid::World& w, const char* name) { return w.vessel(w.find_vessel(name)).volume_cc; }

TEST(LadleSoup, TheDemoStirsThePotThenFillsTheLadleUnderItsSurface) {
  SessionOptions o;
  o.task = testing::scripts_dir() / "tasks" / "ladle_soup.lua";
  o.scripts_dir = testing::scripts_dir();
  Session s(o);
  s.set_input(s.demo_input());
  // The stir runs from 2.5 s to 4.5 s, the ladle's rim 1 cm above the surface.
  while (s.time() < 4.5) s.run_steps(2);
  const double stirred = turning(s.world());
  std::printf("at %.2f s: the pot's angular momentum %.0f cm^4/s, the ladle holds %.2f cc\n", s.time(), stirred,
              volume_of(s.world(), "ladle"));
  // The ladle goes round x = 6 cos a, z = 6 sin a with a rising: x dz/dt - z dx/dt > 0.
  EXPECT_GT(stirred, 1e4) << "the stir must set the soup turning the ladle's way";
  EXPECT_EQ(volume_of(s.world(), "ladle"), 0.0) << "a rim above the surface draws nothing";
  // Dipped from 4.5 s to 5.3 s, held under until 5.8 s: full.
  while (s.time() < 5.8) s.run_steps(2);
  const double full = volume_of(s.world(), "ladle");
  std::printf("at %.2f s: the ladle holds %.1f cc, the pot's angular momentum %.0f cm^4/s\n", s.time(), full,
              turning(s.world()));
  EXPECT_GT(full, 140.0);
  EXPECT_LT(full, 160.0);
  while (!s.finished()) s.run_steps(2);
  EXPECT_EQ(s.finish_reason(), "task") << "served before the time limit";
  for (const char* bowl : {"left bowl", "right bowl"}) EXPECT_NEAR(volume_of(s.world(), bowl), 150.0, 5.0) << bowl;
  const liquid::Ledger l = s.world().ledger();
  EXPECT_EQ(l.total.error(), 0);
  EXPECT_GT(l.total.in_bodies, 0);
  EXPECT_LT(liquid::to_cc(l.total.spilled), 1.0);
}

}  // namespace
}  // namespace pourlab::task
