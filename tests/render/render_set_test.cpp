// A scene set's still picture (engine/render/renderer.cpp): drawn once per session and
// copied into every frame, so it must be redrawn whenever what it shows changes, and must
// never keep what moves (vessels, droplets, shadows).
#include <gtest/gtest.h>

#include "image_compare.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

Image fresh(const Scene& scene, int w, int h) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.draw(scene, w, h);
  return r.read();
}

void expect_same(const Image& a, const Image& b, const char* what) {
  ASSERT_EQ(a.rgba.size(), b.rgba.size()) << what;
  EXPECT_EQ(testing::compare(a, b, 0).fraction_over, 0.0) << what;
}

TEST(SetStillPicture, FollowsTheSetTheCameraAndTheSizeAndKeepsNothingThatMoves) {
  testing::Shapes shapes;
  const Scene lab = testing::set_scene(shapes, SetKind::lab, 300);
  Scene kitchen = testing::set_scene(shapes, SetKind::kitchen, 300);
  Scene moved = lab;
  moved.vessels[0].pose.position.x() += 6;  // the cup moves; its old place must not stay
  moved.particles.clear();
  Scene turned = lab;
  turned.camera.eye.x() += 8;

  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  r.draw(lab, 320, 180);
  expect_same(r.read(), fresh(lab, 320, 180), "the first frame");
  r.draw(moved, 320, 180);
  expect_same(r.read(), fresh(moved, 320, 180), "the cup moved, the stream gone");
  r.draw(kitchen, 320, 180);
  expect_same(r.read(), fresh(kitchen, 320, 180), "another set");
  r.draw(turned, 320, 180);
  expect_same(r.read(), fresh(turned, 320, 180), "another camera");
  r.draw(lab, 240, 160);
  expect_same(r.read(), fresh(lab, 240, 160), "another size");
  // And a frame without a set after them draws no trace of one.
  const Scene bare = testing::catch_scene(shapes, 300);
  r.draw(bare, 240, 160);
  expect_same(r.read(), fresh(bare, 240, 160), "no set");
  // The picture really differs between these: the comparisons above could fail.
  EXPECT_GT(testing::compare(fresh(lab, 320, 180), fresh(moved, 320, 180), 0).fraction_over, 0.0);
  EXPECT_GT(testing::compare(fresh(lab, 320, 180), fresh(kitchen, 320, 180), 0).fraction_over, 0.0);
}

}  // namespace
}  // namespace pourlab::render
