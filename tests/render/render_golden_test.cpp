// Offscreen frames of fixed scenes against committed PNGs (tests/render/golden/), with a
// tolerance that absorbs rasteriser differences between Mesa versions but not a missing
// shadow, vessel or HUD. POURLAB_UPDATE_GOLDEN=1 rewrites the goldens (look at them first).
#include <gtest/gtest.h>

#include <string>

#include "golden_check.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

struct Golden {
  const char* name;
  int particles;
  double cup_volume;
  int width, height;
};

class GoldenFrames : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenFrames, MatchTheCommittedPicture) {
  const Golden g = GetParam();
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.draw(testing::catch_scene(shapes, g.particles, g.cup_volume), g.width, g.height);
  testing::expect_golden(r.read(), g.name);
}

// One golden per scene set: the catch scene on the lab bench and on the kitchen counter.
class GoldenSets : public ::testing::TestWithParam<SetKind> {};

TEST_P(GoldenSets, MatchTheCommittedPicture) {
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.draw(testing::set_scene(shapes, GetParam()), 640, 360);
  testing::expect_golden(r.read(), GetParam() == SetKind::lab ? "set_lab_640x360" : "set_kitchen_640x360");
}

INSTANTIATE_TEST_SUITE_P(Sets, GoldenSets, ::testing::Values(SetKind::lab, SetKind::kitchen),
                         [](const auto& test) { return std::string(test.param == SetKind::lab ? "lab" : "kitchen"); });

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenFrames,
                         ::testing::Values(Golden{"catch_640x360", 2000, 250, 640, 360},
                                           Golden{"catch_full_320x240", 300, 480, 320, 240}),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(GoldenCompare, ToleranceCatchesAMissingStream) {
  // The comparison itself must fail for a picture that lost something a trainee needs.
  testing::Shapes shapes;
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.draw(testing::catch_scene(shapes, 2000), 640, 360);
  const Image with = r.read();
  r.draw(testing::catch_scene(shapes, 0), 640, 360);
  const Image without = r.read();
  const auto d = testing::compare(with, without);
  EXPECT_GT(d.fraction_over, testing::kGoldenFractionLimit);
}

}  // namespace
}  // namespace pourlab::render
