// Every liquid kind the world allows (255, engine/liquid's KindId) is drawn in its own
// colour: a particle of kind 200 shows kind 200's colour (the renderer once held 16 and
// drew every later kind in the 16th's), and a kind without a colour is grey.
#include <gtest/gtest.h>

#include "image_compare.hpp"
#include "render/render.hpp"

namespace pourlab::render {
namespace {

// A square of particles of one kind filling the middle of the picture, nothing else near.
Scene particles_of_kind(std::uint8_t kind) {
  Scene sc;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      sc.particles.emplace_back(-2.0f + 0.1f * static_cast<float>(i), -2.0f + 0.1f * static_cast<float>(j), 0.0f);
      sc.kinds.push_back(kind);
    }
  sc.particle_radius = 0.3;
  sc.kind_colours.assign(201, Rgb{0.1f, 0.8f, 0.1f});  // every kind green...
  sc.kind_colours[200] = {0.9f, 0.1f, 0.1f};            // ...but kind 200 red
  sc.camera = {{0, 0, 20}, {0, 0, 0}, 40};
  sc.floor = {-50, {0, 0}, 10};
  return sc;
}

TEST(Kinds, ParticleOfAHighKindIsDrawnInItsColour) {
  auto ctx = make_offscreen_context();
  Renderer r(*ctx);
  constexpr int w = 200, h = 150;
  r.draw(particles_of_kind(200), w, h);
  const auto red = r.read().at(w / 2, h / 2);
  EXPECT_GT(red[0], red[1] + 60) << "kind 200 should be red, got " << int(red[0]) << "," << int(red[1]);
  r.draw(particles_of_kind(15), w, h);
  const auto green = r.read().at(w / 2, h / 2);
  EXPECT_GT(green[1], green[0] + 60) << "kind 15 should be green";
  r.draw(particles_of_kind(255), w, h);  // no colour given for it
  const auto grey = r.read().at(w / 2, h / 2);
  EXPECT_LT(std::abs(grey[0] - grey[1]), 8);
  EXPECT_LT(std::abs(grey[1] - grey[2]), 8);
  EXPECT_GT(grey[0], 60);
}

}  // namespace
}  // namespace pourlab::render
