// The GL passes of a frame (gpu_passes.hpp).
#include "render/gpu_passes.hpp"

#include <algorithm>

#include "render/fluid_pass.hpp"

namespace pourlab::render {

namespace {

void draw(const Gl& gl, GLenum mode, Range r) {
  if (r.count > 0) gl.DrawArrays(mode, r.first, r.count);
}

// Starts drawing the frame's triangles with a program lit by the scene's light: the
// camera and the light set, the triangles' vertex array bound.
template <typename Program>
void use_lit(const Gl& gl, const Program& p, const GpuResources& r, const FrameGeometry& f) {
  const Eigen::Vector3f to_light = -f.shadow.light;
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.viewproj, 1, GL_FALSE, f.view_projection.data());
  gl.Uniform3f(p.to_light, to_light.x(), to_light.y(), to_light.z());
  gl.Uniform3f(p.eye, f.eye.x(), f.eye.y(), f.eye.z());
  gl.BindVertexArray(r.vao_triangles);
}

void set_material(const Gl& gl, const LitProgram& p, Rgb c, float specular, float ambient) {
  gl.Uniform4f(p.color, c.r, c.g, c.b, 1.0f);
  gl.Uniform1f(p.specular, specular);
  gl.Uniform1f(p.ambient, ambient);
}

void blend_over(const Gl& gl) {
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace

void shadow_mask_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  // Both masks are cleared (cheap) even without shadows: the floor reads mask 0.
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_STENCIL_TEST);
  gl.ClearColor(0, 0, 0, 0);
  for (GLuint m : {r.mask_fbo[1], r.mask_fbo[0]}) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, m);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  const ShadowGeometry& s = f.shadow;
  if (s.rect.empty()) return;
  const ShadowProgram& p = r.programs.shadow;
  gl.Viewport(0, 0, kShadowMaskTexels, kShadowMaskTexels);
  gl.UseProgram(p.id);
  gl.Uniform3f(p.light, s.light.x(), s.light.y(), s.light.z());
  gl.Uniform1f(p.floor_y, s.floor_y);
  gl.Uniform2f(p.centre, s.centre_x, s.centre_z);
  gl.Uniform1f(p.half, s.half);
  gl.Uniform2f(p.occlusion, 1.0f, 0.0f);
  gl.BindVertexArray(r.vao_triangles);
  for (const auto& v : f.vessels) draw(gl, GL_TRIANGLES, v.wall);
  draw(gl, GL_TRIANGLES, f.taps);
  if (s.droplets == 0) return;
  // Droplets add up in the green channel, so a dense stream casts a darker shadow. Every
  // k-th of them (ShadowGeometry): a stream dense enough for k > 1 covers its streak many
  // times over; a sparse one (k = 1) is drawn whole.
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_ONE, GL_ONE);
  gl.Enable(GL_PROGRAM_POINT_SIZE);
  gl.Uniform1f(p.point_size, s.droplet_texels);
  gl.Uniform2f(p.occlusion, 0.0f, 1.0f);
  gl.BindVertexArray(r.vao_mask_particles);
  gl.BindBuffer(GL_ARRAY_BUFFER, r.particles.id);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(s.droplet_stride * 4 * sizeof(float)), nullptr);
  gl.DrawArrays(GL_POINTS, 0, s.droplets);
  gl.Disable(GL_BLEND);
}

void blur_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  // Horizontal into mask 1, vertical back into mask 0 (soft edges, a penumbra).
  const ShadowGeometry& s = f.shadow;
  if (s.rect.empty()) return;
  gl.Disable(GL_BLEND);
  gl.Viewport(0, 0, kShadowMaskTexels, kShadowMaskTexels);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(s.x0, s.z0, s.x1 - s.x0, s.z1 - s.z0);
  gl.UseProgram(r.programs.blur.id);
  gl.BindVertexArray(r.vao_empty);
  gl.ActiveTexture(GL_TEXTURE0);
  constexpr float texel = 1.0f / kShadowMaskTexels;
  for (int pass = 0; pass < 2; ++pass) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.mask_fbo[1 - pass]);
    gl.BindTexture(GL_TEXTURE_2D, r.mask_tex[pass]);
    gl.Uniform2f(r.programs.blur.step, pass == 0 ? texel : 0.0f, pass == 0 ? 0.0f : texel);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  gl.Disable(GL_SCISSOR_TEST);
}

void begin_frame(const Gl& gl, GLuint framebuffer, const FrameGeometry& f) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl.Viewport(0, 0, f.width, f.height);
  gl.ClearColor(0.17f, 0.19f, 0.23f, 1.0f);
  gl.ClearStencil(0);
  gl.DepthMask(GL_TRUE);
  gl.StencilMask(0xff);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
}

// The ambient of the set's surfaces; the floor program lights its counter top to match.
constexpr float kSetAmbient = 0.55f;

void set_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  if (f.set == SetKind::none) return;
  const SetProgram& p = r.programs.set;
  gl.Disable(GL_BLEND);
  use_lit(gl, p.lit, r, f);
  gl.Uniform1i(p.set, static_cast<GLint>(f.set));
  gl.Uniform1f(p.lit.ambient, kSetAmbient);
  for (int k = 0; k < kSetParts; ++k) {
    const bool steel = k == static_cast<int>(SetPart::steel);
    gl.Uniform1i(p.part, k);
    gl.Uniform1f(p.lit.specular, steel ? 0.7f : (k == static_cast<int>(SetPart::splashback) ? 0.25f : 0.08f));
    draw(gl, GL_TRIANGLES, f.set_parts[static_cast<std::size_t>(k)]);
    if (steel) draw(gl, GL_TRIANGLES, f.taps);  // the taps' bodies are steel too
  }
}

void liquid_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, const FluidGpu* surface) {
  const LitProgram& p = r.programs.lit;
  gl.Disable(GL_BLEND);
  use_lit(gl, p, r, f);
  set_material(gl, p, {0.55f, 0.56f, 0.6f}, 0.3f, 0.38f);
  if (f.set == SetKind::none) draw(gl, GL_TRIANGLES, f.taps);  // a set drew them in steel
  for (const auto& v : f.vessels) {
    if (v.body.count == 0 && v.cap.count == 0) continue;
    // Liquid glows a little (high ambient) so its sides read through the glass.
    set_material(gl, p, v.body_colour, 0.15f, 0.62f);
    draw(gl, GL_TRIANGLES, v.body);
    if (v.cap.count == 0) continue;
    if (v.cut.count > 0) {
      // Stencil the dipped vessels' footprints, then draw the surface where they are not.
      gl.Clear(GL_STENCIL_BUFFER_BIT);
      gl.Enable(GL_STENCIL_TEST);
      gl.StencilFunc(GL_ALWAYS, 1, 0xff);
      gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      gl.DepthMask(GL_FALSE);
      gl.Disable(GL_DEPTH_TEST);
      draw(gl, GL_TRIANGLES, v.cut);
      gl.ColorMask(f.colour_mask[0], f.colour_mask[1], f.colour_mask[2], f.colour_mask[3]);
      gl.DepthMask(GL_TRUE);
      gl.Enable(GL_DEPTH_TEST);
      gl.StencilFunc(GL_NOTEQUAL, 1, 0xff);
      gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    if (surface != nullptr) {
      liquid_surface_draw(gl, r, *surface, f, v);
      use_lit(gl, p, r, f);
    } else {
      set_material(gl, p, v.cap_colour, 0.6f, 0.55f);
      draw(gl, GL_TRIANGLES, v.cap);
    }
    gl.Disable(GL_STENCIL_TEST);
  }
  // Flowing bodies' surfaces, lit like a vessel's surface.
  for (const auto& b : f.bodies) {
    if (b.surface.count == 0) continue;
    set_material(gl, p, b.colour, 0.6f, 0.55f);
    draw(gl, GL_TRIANGLES, b.surface);
  }
}

void particle_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  if (f.particle_count == 0) return;
  const ParticleProgram& p = r.programs.particle;
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.viewproj, 1, GL_FALSE, f.view_projection.data());
  gl.Uniform1f(p.radius_px, f.particle_radius_px);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.kind_table);
  gl.Enable(GL_PROGRAM_POINT_SIZE);
  gl.BindVertexArray(r.vao_particles);
  gl.DrawArrays(GL_POINTS, 0, f.particle_count);
}

void begin_frame_from(const Gl& gl, GLuint still, GLuint framebuffer, const FrameGeometry& f) {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, still);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl.BlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height,
                     GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl.Viewport(0, 0, f.width, f.height);
  gl.DepthMask(GL_TRUE);
  gl.StencilMask(0xff);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
}

void floor_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, FloorCells cells) {
  // After the opaque things, so that where they cover it the depth test rejects its pixels
  // before shading (llvmpipe tests depth early for shaders without discard). Only the cell
  // the shadows can reach reads the mask.
  gl.BindVertexArray(r.vao_triangles);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.mask_tex[0]);
  const ShadowGeometry& s = f.shadow;
  if (cells == FloorCells::shaded_only) {
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(-1.0f, -1.0f);
  }
  for (const FloorProgram* p : {&r.programs.floor_shadowed, &r.programs.floor_plain}) {
    const bool shaded = p == &r.programs.floor_shadowed;
    if ((cells == FloorCells::shaded_only && !shaded) || (cells == FloorCells::still && shaded)) continue;
    gl.UseProgram(p->id);
    gl.UniformMatrix4fv(p->viewproj, 1, GL_FALSE, f.view_projection.data());
    gl.Uniform2f(p->centre, s.centre_x, s.centre_z);
    gl.Uniform1f(p->half, s.half);
    gl.Uniform1i(p->set, static_cast<GLint>(f.set));
    gl.Uniform4f(p->sink, f.sink[0], f.sink[1], f.sink[2], f.sink[3]);
    gl.Uniform1f(p->top_light, kSetAmbient + (1.0f - kSetAmbient) * std::max(0.0f, -s.light.y()));
    // The still picture's floor is both ranges at once (they are adjacent in the buffer).
    const Range all{f.floor_shaded.first, f.floor_shaded.count + f.floor_bare.count};
    draw(gl, GL_TRIANGLES, cells == FloorCells::still ? all : (shaded ? f.floor_shaded : f.floor_bare));
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
}

void rim_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  // After the floor, so the ribbons' antialiased edges blend over what is behind them.
  const LitProgram& p = r.programs.line;
  use_lit(gl, p, r, f);
  blend_over(gl);
  for (const auto& v : f.vessels) {
    set_material(gl, p, v.held ? Rgb{1.0f, 0.82f, 0.35f} : Rgb{0.92f, 0.93f, 0.96f}, 0.4f, 0.38f);
    draw(gl, GL_TRIANGLES, v.rim);
  }
  gl.Disable(GL_BLEND);
}

void glass_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  // No depth writes, back faces first then front faces, so the far wall is seen through
  // the near one and the liquid shows through both.
  const GlassProgram& p = r.programs.glass;
  use_lit(gl, p, r, f);
  blend_over(gl);
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_CULL_FACE);
  // A vessel standing on the floor has its outer bottom in the floor's plane: drawn at the
  // same depth as the floor, its pixels passed the depth test or not by rounding, a speckled
  // starburst of the bottom's triangle fan. Pulled a few depth units towards the eye (more
  // than the shadowed floor cell's pull over a set's still picture, floor_pass), the glass
  // wins every such tie: the bottom is drawn as the glass it is (Look.AnEmptyGlassOnTheFloorHasACleanBottom).
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(-1.0f, -4.0f);
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    gl.CullFace(face);
    gl.Uniform1f(p.facing, face == GL_FRONT ? -1.0f : 1.0f);
    for (const auto& v : f.vessels) {
      if (v.held) gl.Uniform4f(p.color, 0.95f, 0.9f, 0.8f, 0.14f);
      else gl.Uniform4f(p.color, 0.82f, 0.88f, 0.95f, 0.12f);
      draw(gl, GL_TRIANGLES, v.wall);
    }
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
  gl.Disable(GL_CULL_FACE);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
}

void mark_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f) {
  // After the glass (which writes no depth), so the glass does not dim them; blended, for
  // their antialiased edges.
  const LitProgram& p = r.programs.line;
  use_lit(gl, p, r, f);
  blend_over(gl);
  set_material(gl, p, {0.85f, 0.12f, 0.08f}, 0.2f, 0.6f);
  draw(gl, GL_TRIANGLES, f.marks);
  set_material(gl, p, {0.96f, 0.96f, 0.94f}, 0.1f, 0.85f);  // printed graduations: white enamel
  draw(gl, GL_TRIANGLES, f.graduations);
  gl.Disable(GL_BLEND);
}

void hud_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, int vertices,
              const std::vector<HudPictureRun>& pictures) {
  gl.Disable(GL_DEPTH_TEST);
  blend_over(gl);
  gl.UseProgram(r.programs.hud.id);
  gl.Uniform2f(r.programs.hud.size, static_cast<float>(f.width), static_cast<float>(f.height));
  gl.Uniform1i(r.programs.hud.picture, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.atlas);
  gl.BindVertexArray(r.vao_hud);
  // In the layer's order: what is painted after a picture (the help overlay, a banner) covers it.
  int at = 0;
  for (const HudPictureRun& p : pictures) {
    if (p.first < at || p.first + 6 > vertices) continue;
    if (p.first > at) gl.DrawArrays(GL_TRIANGLES, at, p.first - at);
    gl.BindTexture(GL_TEXTURE_2D, p.texture);
    gl.Uniform1i(r.programs.hud.picture, 1);
    gl.DrawArrays(GL_TRIANGLES, p.first, 6);
    gl.Uniform1i(r.programs.hud.picture, 0);
    gl.BindTexture(GL_TEXTURE_2D, r.atlas);
    at = p.first + 6;
  }
  if (vertices > at) gl.DrawArrays(GL_TRIANGLES, at, vertices - at);
  gl.Disable(GL_BLEND);
  gl.BindVertexArray(0);
}

}  // namespace pourlab::render
