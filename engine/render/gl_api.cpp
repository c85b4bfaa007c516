// Loading the GL table (gl_api.hpp explains why we never link gl* symbols directly).
#include "render/gl_api.hpp"

#include "render/render.hpp"

namespace pourlab::render {

Gl load_gl(const std::function<void*(const char*)>& proc) {
  Gl gl;
#define POURLAB_GL_LOAD(type, name)                                                      \
  gl.name = reinterpret_cast<type>(proc("gl" #name));                                     \
  if (gl.name == nullptr) {                                                              \
    throw RenderError("OpenGL function gl" #name " is missing: the context does not "    \
                      "offer OpenGL 3.3 core (try another --display)");                  \
  }
  POURLAB_GL_FUNCTIONS(POURLAB_GL_LOAD)
#undef POURLAB_GL_LOAD
  return gl;
}

}  // namespace pourlab::render
