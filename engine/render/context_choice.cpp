// Choosing an offscreen context, and the null context for headless runs.
#include "render/render.hpp"

namespace pourlab::render {

namespace {

class NullContext final : public Context {
 public:
  std::string name() const override { return "null"; }
  bool can_draw() const override { return false; }
  void make_current() override {}
  void* proc(const char*) const override { return nullptr; }
  void drawable_size(int& width, int& height) const override { width = height = 0; }
  void swap() override {}
};

}  // namespace

std::unique_ptr<Context> make_null_context() { return std::make_unique<NullContext>(); }

std::unique_ptr<Context> make_offscreen_context() {
  std::string why;
  try {
    return make_osmesa_context();
  } catch (const RenderError& e) {
    why = e.what();
  }
  try {
    return make_egl_context();
  } catch (const RenderError& e) {
    throw RenderError("no offscreen GL context: " + why + "; " + e.what());
  }
}

}  // namespace pourlab::render
