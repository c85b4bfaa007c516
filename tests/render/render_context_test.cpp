// The context backends: each offscreen backend that works here draws the same pixels, and
// one that cannot work says why. The null context draws nothing and never touches GL.
#include <gtest/gtest.h>

#include "image_compare.hpp"
#include "render/render.hpp"
#include "test_scenes.hpp"

namespace pourlab::render {
namespace {

Image draw_with(Context& ctx, const Scene& sc) {
  Renderer r(ctx);
  r.draw(sc, 320, 180);
  return r.read();
}

TEST(Contexts, EglSurfacelessDrawsWhatOsmesaDraws) {
  if (!egl_built()) GTEST_SKIP() << "EGL headers were missing at configure time";
  std::unique_ptr<Context> egl;
  try {
    egl = make_egl_context();
  } catch (const RenderError& e) {
    // Say why in the log; a machine without Mesa's EGL is not a failure of ours.
    GTEST_SKIP() << e.what();
  }
  EXPECT_EQ(egl->name(), "EGL surfaceless");
  testing::Shapes shapes;
  const Scene sc = testing::catch_scene(shapes, 800);
  const Image a = draw_with(*egl, sc);
  egl.reset();
  auto os = make_osmesa_context();
  const Image b = draw_with(*os, sc);
  const auto d = testing::compare(a, b, 16);
  EXPECT_LT(d.mean_abs, 1.0);
  EXPECT_LT(d.fraction_over, 0.005);
}

TEST(Contexts, OffscreenChoiceNamesItsBackend) {
  auto ctx = make_offscreen_context();
  EXPECT_TRUE(ctx->name() == "OSMesa" || ctx->name() == "EGL surfaceless") << ctx->name();
  EXPECT_TRUE(ctx->can_draw());
  int w = -1, h = -1;
  ctx->drawable_size(w, h);
  EXPECT_EQ(w, 0);
  EXPECT_EQ(h, 0);
}

TEST(Contexts, NullContextDrawsNothing) {
  auto ctx = make_null_context();
  EXPECT_FALSE(ctx->can_draw());
  EXPECT_EQ(ctx->proc("glClear"), nullptr);
  Renderer r(*ctx);
  testing::Shapes shapes;
  r.draw(testing::catch_scene(shapes, 10), 8, 4);
  const Image img = r.read();
  EXPECT_EQ(img.width, 8);
  EXPECT_EQ(img.height, 4);
  for (auto v : img.rgba) EXPECT_EQ(v, 0);
}

TEST(Contexts, WindowWithoutADisplaySaysSo) {
  if (std::getenv("DISPLAY") != nullptr) GTEST_SKIP() << "a display is present";
  try {
    make_window_context("t", 64, 64);
    FAIL() << "a window opened without a display";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("--display offscreen"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pourlab::render
