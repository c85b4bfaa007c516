#pragma once
// What the GL passes draw with, made once per renderer: the programs, one vertex buffer each
// for the frame's triangles, its particles and its HUD (kept between frames, grown when too
// small), the shadow mask and its blur target, the font atlas and the kinds' colour table.
// Private to engine/render.
#include <cstddef>
#include <vector>

#include "render/font.hpp"
#include "render/render.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_programs.hpp"

namespace pourlab::render {

/// A GL buffer store that grows (to twice what is needed, so a growing scene does not
/// reallocate every frame) only when it is too small.
struct StreamBuffer {
  GLuint id = 0;
  GLsizeiptr capacity = 0;  // bytes
};

struct GpuResources {
  Programs programs;
  GLuint vao_triangles = 0;  // FrameGeometry::triangles: position, normal
  GLuint vao_particles = 0;  // FrameGeometry::particles: position, kind
  GLuint vao_mask_particles = 0;  // the same buffer, every k-th particle's position
  GLuint vao_hud = 0;        // Vertex2D
  GLuint vao_empty = 0;      // for the blur's full-screen triangle (no attributes)
  StreamBuffer triangles, particles, hud;
  GLuint mask_fbo[2] = {0, 0}, mask_tex[2] = {0, 0};  // mask 0 is the blurred result
  GLuint atlas = 0;
  GLuint kind_table = 0;  // kKindTableSize x 1, RGB32F
  std::vector<float> kind_table_uploaded;  // what kind_table holds (uploaded when it changes)
};

/// Makes every resource; throws RenderError when a program does not build or the mask's
/// framebuffer is incomplete.
GpuResources make_gpu_resources(const Gl& gl, const Font& font);
void delete_gpu_resources(const Gl& gl, GpuResources& r);

/// A 2D texture with `filter` for both minifying and magnifying, clamped at its edges,
/// bound to GL_TEXTURE_2D (its storage is the caller's).
GLuint make_texture(const Gl& gl, GLenum filter);

/// Uploads `bytes` from `data` into `buffer`, growing its store when too small.
void upload(const Gl& gl, StreamBuffer& buffer, const void* data, std::size_t bytes);
/// A texture holding `image` (RGBA, rows top first: uv (0, 0) is its top-left corner),
/// linearly filtered, for a picture in the HUD. The caller deletes it.
GLuint picture_texture(const Gl& gl, const Image& image);
/// Uploads the kinds' colour table (kKindTableSize RGB triples) when it differs from the
/// one the texture holds.
void upload_kind_table(const Gl& gl, GpuResources& r, const std::vector<float>& table);

}  // namespace pourlab::render
