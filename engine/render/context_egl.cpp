// EGL surfaceless (EGL_MESA_platform_surfaceless): the offscreen context where OSMesa is
// gone (Mesa >= 25.1). No surface at all -- the renderer draws into its own framebuffer
// object. Built only where the EGL headers exist (POURLAB_HAVE_EGL).
#include "render/render.hpp"

#ifdef POURLAB_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#endif

namespace pourlab::render {

#ifdef POURLAB_HAVE_EGL
namespace {

class EglContext final : public Context {
 public:
  EglContext() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client == nullptr || std::strstr(client, "EGL_MESA_platform_surfaceless") == nullptr) {
      throw RenderError("EGL: no EGL_MESA_platform_surfaceless (needs Mesa's libEGL_mesa)");
    }
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) throw RenderError("EGL: no eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr)) {
      throw RenderError("EGL: cannot initialise the surfaceless display");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which no surfaceless config offers.
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
      fail("no OpenGL config");
    }
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctx_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("cannot create an OpenGL 3.3 core context");
    make_current();
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  std::string name() const override { return "EGL surfaceless"; }
  bool can_draw() const override { return true; }
  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RenderError("EGL: eglMakeCurrent without a surface failed");
    }
  }
  void* proc(const char* name) const override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }
  void drawable_size(int& width, int& height) const override { width = height = 0; }
  void swap() override {}

 private:
  [[noreturn]] void fail(const char* what) {
    eglTerminate(display_);
    throw RenderError(std::string("EGL: ") + what);
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> make_egl_context() { return std::make_unique<EglContext>(); }
bool egl_built() { return true; }
#else
std::unique_ptr<Context> make_egl_context() {
  throw RenderError("EGL: not built (no EGL headers when pourlab was configured)");
}
bool egl_built() { return false; }
#endif

}  // namespace pourlab::render
