// render_demo: draws the catch scene offscreen to a PNG (a quick look for developers and
// the source of the committed golden images).
// Usage: render_demo OUT.png [particles] [WxH] [samples] [fluid|beads]   (samples 4 = MSAA x4)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/render.hpp"
#include "test_scenes.hpp"

int main(int argc, char** argv) {
  using namespace pourlab::render;
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_demo OUT.png [particles] [WIDTHxHEIGHT] [samples] [fluid|beads]\n");
    return 2;
  }
  const int n = argc > 2 ? std::atoi(argv[2]) : 2000;
  int w = 1280, h = 720;
  if (argc > 3 && std::sscanf(argv[3], "%dx%d", &w, &h) != 2) {
    std::fprintf(stderr, "render_demo: size must be WIDTHxHEIGHT\n");
    return 2;
  }
  try {
    testing::Shapes shapes;
    auto ctx = make_offscreen_context();
    Renderer r(*ctx);
    if (argc > 4) r.set_samples(std::atoi(argv[4]));
    if (argc > 5) r.set_liquid_look(std::string(argv[5]) == "beads" ? LiquidLook::beads : LiquidLook::fluid);
    r.draw(testing::catch_scene(shapes, n), w, h);
    write_png(argv[1], r.read());
    std::printf("%s: %dx%d via %s, %d sample(s) per pixel\n", argv[1], w, h, ctx->name().c_str(),
                r.samples());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
