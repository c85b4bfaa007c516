// Offscreen frames of fixed scenes against committed PNGs (tests/render/golden/), with a
// tolerance that absorbs rasteriser differences between Mesa versions but not a missing
// shadow, vessel or HUD. POURLAB_UPDATE_GOLDEN=1 rewrites the goldens (look at them first).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "image_compare.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

// Tolerance: mean channel difference under 1 (of 255) and at most 0.2 % of pixels off by
// more than 24 -- tighter than the thinnest thing that matters (the stream covers about
// 0.5 % of the 640x360 frame; ToleranceCatchesAMissingStream keeps this honest).
constexpr double kMeanLimit = 1.0;
constexpr double kFractionLimit = 0.002;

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
  const Image got = r.read();
  const std::string golden = std::string(POURLAB_GOLDEN_DIR) + "/" + g.name + ".png";
  if (const char* u = std::getenv("POURLAB_UPDATE_GOLDEN"); u != nullptr && std::string(u) == "1") {
    write_png(golden, got);
    GTEST_SKIP() << "rewrote " << golden;
  }
  const Image want = read_png(golden);
  const auto d = testing::compare(got, want);
  const std::string actual = ::testing::TempDir() + "/" + g.name + ".actual.png";
  if (d.mean_abs >= kMeanLimit || d.fraction_over >= kFractionLimit) write_png(actual, got);
  EXPECT_LT(d.mean_abs, kMeanLimit) << "see " << actual;
  EXPECT_LT(d.fraction_over, kFractionLimit) << "see " << actual;
}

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
  EXPECT_GT(d.fraction_over, kFractionLimit);
}

}  // namespace
}  // namespace pourlab::render
