// OSMesa: Mesa's software offscreen context (Debian's libosmesa6). Opened with dlopen and
// RTLD_LOCAL rather than linked, so its gl* exports never meet libGL's in one process (a
// binary may hold an SDL window too); GL is reached only through OSMesaGetProcAddress.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <vector>

#include "render/render.hpp"

namespace pourlab::render {

namespace {

using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
using DestroyFn = void (*)(OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcFn = OSMESAproc (*)(const char*);

class OsmesaContext final : public Context {
 public:
  OsmesaContext() {
    for (const char* so : {"libOSMesa.so.8", "libOSMesa.so"}) {
      lib_ = dlopen(so, RTLD_NOW | RTLD_LOCAL);
      if (lib_ != nullptr) break;
    }
    if (lib_ == nullptr) {
      throw RenderError("OSMesa: libOSMesa.so.8 not found (install libosmesa6)");
    }
    create_ = reinterpret_cast<CreateFn>(dlsym(lib_, "OSMesaCreateContextAttribs"));
    destroy_ = reinterpret_cast<DestroyFn>(dlsym(lib_, "OSMesaDestroyContext"));
    make_current_ = reinterpret_cast<MakeCurrentFn>(dlsym(lib_, "OSMesaMakeCurrent"));
    get_proc_ = reinterpret_cast<GetProcFn>(dlsym(lib_, "OSMesaGetProcAddress"));
    if (!create_ || !destroy_ || !make_current_ || !get_proc_) {
      dlclose(lib_);
      throw RenderError("OSMesa: the library lacks OSMesaCreateContextAttribs (too old)");
    }
    // OpenGL 3.3 core; depth and stencil live in the renderer's own framebuffer object,
    // so the context's buffer is a token 1x1 image.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = create_(attribs, nullptr);
    if (ctx_ == nullptr) {
      dlclose(lib_);
      throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context");
    }
    make_current();
  }
  ~OsmesaContext() override {
    destroy_(ctx_);
    // The library stays loaded: Mesa registers atexit handlers that would dangle.
  }
  std::string name() const override { return "OSMesa"; }
  bool can_draw() const override { return true; }
  void make_current() override {
    if (!make_current_(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw RenderError("OSMesa: OSMesaMakeCurrent failed");
    }
  }
  void* proc(const char* name) const override {
    return reinterpret_cast<void*>(get_proc_(name));
  }
  void drawable_size(int& width, int& height) const override { width = height = 0; }
  void swap() override {}

 private:
  void* lib_ = nullptr;
  CreateFn create_ = nullptr;
  DestroyFn destroy_ = nullptr;
  MakeCurrentFn make_current_ = nullptr;
  GetProcFn get_proc_ = nullptr;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4, 0);
};

}  // namespace

std::unique_ptr<Context> make_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace pourlab::render
