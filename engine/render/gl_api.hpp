#pragma once
// Our own table of GL entry points, filled through the context's get-proc-address. The
// binaries never link libGL or libOSMesa for gl* symbols: both export the same names, and a
// process that holds an OSMesa context and an SDL window would call whichever the dynamic
// linker found first. Going through a table makes the context that loaded it the only one
// its calls reach. Private to engine/render.
#include <GL/glcorearb.h>

#include <functional>
#include <string>

namespace pourlab::render {

// X(type, name) for every GL function the renderer calls; the table member is the name
// without the "gl" prefix (gl.Clear(...)).
#define POURLAB_GL_FUNCTIONS(X)                                    \
  X(PFNGLGETSTRINGPROC, GetString)                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                             \
  X(PFNGLGETERRORPROC, GetError)                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                                   \
  X(PFNGLSCISSORPROC, Scissor)                                     \
  X(PFNGLCLEARCOLORPROC, ClearColor)                               \
  X(PFNGLCLEARPROC, Clear)                                         \
  X(PFNGLCLEARSTENCILPROC, ClearStencil)                           \
  X(PFNGLENABLEPROC, Enable)                                       \
  X(PFNGLDISABLEPROC, Disable)                                     \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                 \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                         \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                 \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                 \
  X(PFNGLCULLFACEPROC, CullFace)                                   \
  X(PFNGLCOLORMASKPROC, ColorMask)                                 \
  X(PFNGLSTENCILFUNCPROC, StencilFunc)                             \
  X(PFNGLSTENCILOPPROC, StencilOp)                                 \
  X(PFNGLSTENCILMASKPROC, StencilMask)                             \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                         \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                               \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                               \
  X(PFNGLFINISHPROC, Finish)                                       \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)               \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                               \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                               \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)     \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                               \
  X(PFNGLCREATESHADERPROC, CreateShader)                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                   \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                           \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)               \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                 \
  X(PFNGLDELETESHADERPROC, DeleteShader)                           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)               \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                 \
  X(PFNGLUNIFORM2IPROC, Uniform2i)                                 \
  X(PFNGLUNIFORM4IPROC, Uniform4i)                                 \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                 \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                 \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                 \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                 \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                   \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                   \
  X(PFNGLGENTEXTURESPROC, GenTextures)                             \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                             \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                               \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                         \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                     \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                     \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)           \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)               \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                   \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)             \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct Gl {
#define POURLAB_GL_MEMBER(type, name) type name = nullptr;
  POURLAB_GL_FUNCTIONS(POURLAB_GL_MEMBER)
#undef POURLAB_GL_MEMBER
};

/// Fills every entry through `proc` ("glClear" -> address). Throws RenderError naming the
/// first missing function (a context too old for OpenGL 3.3 core).
Gl load_gl(const std::function<void*(const char*)>& proc);

}  // namespace pourlab::render
