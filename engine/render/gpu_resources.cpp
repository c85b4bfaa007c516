// The passes' GL objects (gpu_resources.hpp).
#include "render/gpu_resources.hpp"

#include <algorithm>

#include "render/frame_geometry.hpp"
#include "render/mesh_build.hpp"
#include "render/render.hpp"

namespace pourlab::render {

namespace {

// A vertex array over `buffer` with float attributes of the given sizes, interleaved.
GLuint float_attributes(const Gl& gl, GLuint buffer, std::initializer_list<int> sizes, GLsizei stride) {
  GLuint vao = 0;
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
  GLuint index = 0;
  std::size_t offset = 0;
  for (int n : sizes) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
    offset += n * sizeof(float);
    ++index;
  }
  return vao;
}

}  // namespace

GLuint make_texture(const Gl& gl, GLenum filter) {
  GLuint t = 0;
  gl.GenTextures(1, &t);
  gl.BindTexture(GL_TEXTURE_2D, t);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

GpuResources make_gpu_resources(const Gl& gl, const Font& font) {
  GpuResources r;
  r.programs = build_programs(gl);
  for (StreamBuffer* b : {&r.triangles, &r.particles, &r.hud}) gl.GenBuffers(1, &b->id);
  r.vao_triangles = float_attributes(gl, r.triangles.id, {3, 3}, sizeof(Vertex));
  r.vao_particles = float_attributes(gl, r.particles.id, {3, 1}, 4 * sizeof(float));
  // Its stride is set by the shadow pass, which picks every k-th particle.
  gl.GenVertexArrays(1, &r.vao_mask_particles);
  gl.BindVertexArray(r.vao_mask_particles);
  gl.EnableVertexAttribArray(0);
  r.vao_hud = float_attributes(gl, r.hud.id, {2, 2, 4}, sizeof(Vertex2D));
  gl.GenVertexArrays(1, &r.vao_empty);
  gl.BindVertexArray(0);

  for (int i = 0; i < 2; ++i) {
    r.mask_tex[i] = make_texture(gl, GL_LINEAR);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG8, kShadowMaskTexels, kShadowMaskTexels, 0, GL_RG,
                  GL_UNSIGNED_BYTE, nullptr);
    gl.GenFramebuffers(1, &r.mask_fbo[i]);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.mask_fbo[i]);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, r.mask_tex[i], 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("renderer: the shadow mask framebuffer is incomplete");
    }
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

  r.atlas = make_texture(gl, GL_LINEAR);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlas_width(), font.atlas_height(), 0, GL_RED,
                GL_UNSIGNED_BYTE, font.atlas().data());
  // Read with texelFetch only; NEAREST keeps the texture complete without mipmaps.
  r.kind_table = make_texture(gl, GL_NEAREST);
  return r;
}

void delete_gpu_resources(const Gl& gl, GpuResources& r) {
  delete_programs(gl, r.programs);
  GLuint vaos[] = {r.vao_triangles, r.vao_particles, r.vao_mask_particles, r.vao_hud, r.vao_empty};
  gl.DeleteVertexArrays(5, vaos);
  GLuint vbos[] = {r.triangles.id, r.particles.id, r.hud.id};
  gl.DeleteBuffers(3, vbos);
  gl.DeleteFramebuffers(2, r.mask_fbo);
  gl.DeleteTextures(2, r.mask_tex);
  gl.DeleteTextures(1, &r.atlas);
  gl.DeleteTextures(1, &r.kind_table);
}

void upload(const Gl& gl, StreamBuffer& b, const void* data, std::size_t bytes) {
  gl.BindBuffer(GL_ARRAY_BUFFER, b.id);
  const auto n = static_cast<GLsizeiptr>(bytes);
  if (n > b.capacity) {
    b.capacity = std::max<GLsizeiptr>(2 * n, 4096);
    gl.BufferData(GL_ARRAY_BUFFER, b.capacity, nullptr, GL_STREAM_DRAW);
  }
  if (n > 0) gl.BufferSubData(GL_ARRAY_BUFFER, 0, n, data);
}

GLuint picture_texture(const Gl& gl, const Image& image) {
  const GLuint t = make_texture(gl, GL_LINEAR);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  return t;
}

void upload_kind_table(const Gl& gl, GpuResources& r, const std::vector<float>& table) {
  if (table == r.kind_table_uploaded) return;
  gl.BindTexture(GL_TEXTURE_2D, r.kind_table);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, kKindTableSize, 1, 0, GL_RGB, GL_FLOAT, table.data());
  r.kind_table_uploaded = table;
}

}  // namespace pourlab::render
