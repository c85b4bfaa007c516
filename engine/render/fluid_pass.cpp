// The liquid's look (fluid_pass.hpp).
#include "render/fluid_pass.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <string>

#include "render/fluid_shaders.hpp"
#include "render/gpu_passes.hpp"
#include "render/shaders.hpp"

namespace pourlab::render {

namespace {

// What lies under a resting surface: the vessel's bottom, glass over the bench.
constexpr Rgb kSurfaceBehind{0.74f, 0.75f, 0.76f};
// The bilateral filter's depth scale, in splat radii: bumps of one sphere on the next are
// smoothed away, a layer two diameters behind is kept apart.
constexpr float kSmoothDepthRadii = 2.5f;

GLint uniform(const Gl& gl, GLuint program, const char* program_name, const char* name) {
  return uniform_location(gl, program, program_name, name);
}

FluidSplatProgram splat_program(const Gl& gl, const char* name, bool colour) {
  const std::string vertex = std::string("#version 330 core\n") + (colour ? "#define FLUID_COLOUR\n" : "") +
                             kFluidSplatVertex;
  FluidSplatProgram p;
  p.id = build_program(gl, name, vertex.c_str(), colour ? kFluidThicknessFragment : kFluidDepthFragment,
                       {"a_pos", "a_kind"});
  p.view = uniform(gl, p.id, name, "u_view");
  p.projection = uniform(gl, p.id, name, "u_projection");
  p.radius_px = uniform(gl, p.id, name, "u_radius_px");
  p.radius = uniform(gl, p.id, name, "u_radius");
  if (colour) {
    p.weight = uniform(gl, p.id, name, "u_weight");
    gl.UseProgram(p.id);
    gl.Uniform1i(uniform(gl, p.id, name, "u_kinds"), 0);
  }
  return p;
}

GLuint target(const Gl& gl, GLenum format, GLenum filter, int w, int h, GLuint& fbo) {
  const GLuint t = make_texture(gl, filter);
  const bool bytes = format == GL_RGBA8;
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), w, h, 0, format == GL_R32F ? GL_RED : GL_RGBA,
                bytes ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("renderer: the fluid look's " + std::to_string(w) + "x" + std::to_string(h) +
                      " target is incomplete (this GL cannot render to a float texture?)");
  return t;
}

void release_targets(const Gl& gl, FluidGpu& g) {
  for (GLuint* f : {&g.depth_fbo[0], &g.depth_fbo[1], &g.thickness_fbo, &g.surface_fbo, &g.scene_fbo})
    if (*f != 0) gl.DeleteFramebuffers(1, f), *f = 0;
  for (GLuint* t : {&g.depth_tex[0], &g.depth_tex[1], &g.thickness_tex, &g.surface_tex, &g.scene_tex})
    if (*t != 0) gl.DeleteTextures(1, t), *t = 0;
  g.width = g.height = 0;
}

// Half the frame's resolution: the splats and the filter cost a quarter, and the composite's
// bilinear reads hide the coarser grid (a soft two-pixel silhouette).
void ensure_targets(const Gl& gl, FluidGpu& g, int w, int h) {
  if (g.width == w && g.height == h) return;
  release_targets(gl, g);
  for (int i = 0; i < 2; ++i) g.depth_tex[i] = target(gl, GL_R32F, GL_NEAREST, w, h, g.depth_fbo[i]);
  g.thickness_tex = target(gl, GL_RGBA16F, GL_LINEAR, w, h, g.thickness_fbo);
  g.surface_tex = target(gl, GL_RGBA16F, GL_LINEAR, w, h, g.surface_fbo);
  g.scene_tex = target(gl, GL_RGBA8, GL_LINEAR, w, h, g.scene_fbo);
  g.width = w;
  g.height = h;
}

// The key light fixed to the eye (fluid_shaders.cpp): to the right of the view, and as far
// below the horizon as the eye is above it, so that a vertical stream -- whose normals are
// horizontal -- shows its glint (the half vector of this light and the eye is horizontal).
Eigen::Vector3f key_light(const FrameGeometry& f) {
  const Eigen::Vector3f right = f.view.block<1, 3>(0, 0).transpose();
  Eigen::Vector3f back = f.view.block<1, 3>(2, 0).transpose();  // from the target to the eye
  back.y() = -back.y();
  return (0.45f * right + 0.86f * back).normalized();
}

void screen_triangle(const Gl& gl, const GpuResources& r) {
  gl.BindVertexArray(r.vao_empty);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void splats(const Gl& gl, const FluidSplatProgram& p, const FrameGeometry& f, float radius_px) {
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.view, 1, GL_FALSE, f.view.data());
  gl.UniformMatrix4fv(p.projection, 1, GL_FALSE, f.projection.data());
  gl.Uniform1f(p.radius_px, radius_px);
  gl.Uniform1f(p.radius, f.fluid.radius);
}

}  // namespace

FluidGpu make_fluid_gpu(const Gl& gl) {
  FluidGpu g;
  g.depth = splat_program(gl, "fluid_depth", false);
  g.thickness = splat_program(gl, "fluid_thickness", true);

  FluidSmoothProgram& s = g.smooth;
  s.id = build_program(gl, "fluid_smooth", kFluidScreenVertex, kFluidSmoothFragment, {});
  s.dir = uniform(gl, s.id, "fluid_smooth", "u_dir");
  s.radius_px = uniform(gl, s.id, "fluid_smooth", "u_radius_px");
  s.sigma_z = uniform(gl, s.id, "fluid_smooth", "u_sigma_z");
  s.area = uniform(gl, s.id, "fluid_smooth", "u_area");
  gl.UseProgram(s.id);
  gl.Uniform1i(uniform(gl, s.id, "fluid_smooth", "u_depth"), 0);

  FluidNormalProgram& n = g.normals;
  n.id = build_program(gl, "fluid_normals", kFluidScreenVertex, kFluidNormalFragment, {});
  n.focal = uniform(gl, n.id, "fluid_normals", "u_focal");
  n.skew = uniform(gl, n.id, "fluid_normals", "u_skew");
  n.size = uniform(gl, n.id, "fluid_normals", "u_size");
  n.area = uniform(gl, n.id, "fluid_normals", "u_area");
  gl.UseProgram(n.id);
  gl.Uniform1i(uniform(gl, n.id, "fluid_normals", "u_depth"), 0);

  FluidCompositeProgram& c = g.composite;
  const std::string composite = fluid_composite_fragment();
  c.id = build_program(gl, "fluid_composite", kFluidScreenVertex, composite.c_str(), {});
  c.inv_size = uniform(gl, c.id, "fluid_composite", "u_inv_size");
  c.origin = uniform(gl, c.id, "fluid_composite", "u_origin");
  c.projection = uniform(gl, c.id, "fluid_composite", "u_projection");
  c.skew = uniform(gl, c.id, "fluid_composite", "u_skew");
  c.eye_to_world = uniform(gl, c.id, "fluid_composite", "u_eye_to_world");
  c.to_light = uniform(gl, c.id, "fluid_composite", "u_to_light");
  c.key = uniform(gl, c.id, "fluid_composite", "u_key");
  c.fallback = uniform(gl, c.id, "fluid_composite", "u_fallback");
  c.min_path = uniform(gl, c.id, "fluid_composite", "u_min_path");
  gl.UseProgram(c.id);
  gl.Uniform1i(uniform(gl, c.id, "fluid_composite", "u_surface"), 0);
  gl.Uniform1i(uniform(gl, c.id, "fluid_composite", "u_thickness"), 1);
  gl.Uniform1i(uniform(gl, c.id, "fluid_composite", "u_scene"), 2);

  LiquidSurfaceProgram& l = g.surface;
  const std::string surface = liquid_surface_fragment();
  l.id = build_program(gl, "liquid_surface", kLitVertex, surface.c_str(), {"a_pos", "a_normal"});
  l.viewproj = uniform(gl, l.id, "liquid_surface", "u_viewproj");
  l.eye = uniform(gl, l.id, "liquid_surface", "u_eye");
  l.to_light = uniform(gl, l.id, "liquid_surface", "u_to_light");
  l.key = uniform(gl, l.id, "liquid_surface", "u_key");
  l.colour = uniform(gl, l.id, "liquid_surface", "u_colour");
  l.behind = uniform(gl, l.id, "liquid_surface", "u_behind");
  l.bottom_y = uniform(gl, l.id, "liquid_surface", "u_bottom_y");
  gl.UseProgram(l.id);
  gl.Uniform3f(l.behind, kSurfaceBehind.r, kSurfaceBehind.g, kSurfaceBehind.b);

  // The thinned particles: position and kind, their stride set by each frame.
  gl.GenVertexArrays(1, &g.vao_thin);
  gl.BindVertexArray(g.vao_thin);
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  return g;
}

void delete_fluid_gpu(const Gl& gl, FluidGpu& g) {
  release_targets(gl, g);
  for (GLuint id : {g.depth.id, g.thickness.id, g.smooth.id, g.normals.id, g.composite.id, g.surface.id})
    gl.DeleteProgram(id);
  gl.DeleteVertexArrays(1, &g.vao_thin);
}

void falling_liquid_pass(const Gl& gl, const GpuResources& r, FluidGpu& g, const FrameGeometry& f, LiquidLook look,
                         GLuint framebuffer, GLuint resolved) {
  if (f.particle_count == 0) return;
  if (look == LiquidLook::beads) {
    particle_pass(gl, r, f);
    return;
  }
  const FluidGeometry& box = f.fluid;
  if (box.empty()) return;
  // Where the frame lies in `framebuffer`: the caller's viewport (all of it, or one eye's
  // half of a stereo pair); the composite and the copy of what lies behind keep to it.
  GLint frame[4] = {0, 0, f.width, f.height};
  gl.GetIntegerv(GL_VIEWPORT, frame);
  const int ox = frame[0], oy = frame[1];
  const int w = (f.width + 1) / 2, h = (f.height + 1) / 2;
  ensure_targets(gl, g, w, h);
  const float to_target = static_cast<float>(h) / static_cast<float>(f.height);
  const float radius_px = box.radius_px * to_target;
  // The box in the targets' texels (rounded out).
  const int bx0 = box.x0 / 2, by0 = box.y0 / 2, bx1 = std::min(w, (box.x1 + 1) / 2), by1 = std::min(h, (box.y1 + 1) / 2);

  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.DepthMask(GL_FALSE);
  // The targets take every channel (the depth is red alone): an anaglyph's eye masks some
  // off in the frame, which the composite below puts back.
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Viewport(0, 0, w, h);
  // The targets are cleared only around the box, two texels out (clearing whole float targets
  // every frame cost more than the filter), and every pass reads only inside that margin
  // (u_area), so a filter tap beside the box reads "nothing here", never an older frame.
  const int ax0 = std::max(0, bx0 - 2), ay0 = std::max(0, by0 - 2);
  const int ax1 = std::min(w, bx1 + 2), ay1 = std::min(h, by1 + 2);
  gl.Enable(GL_SCISSOR_TEST);
  gl.Scissor(ax0, ay0, ax1 - ax0, ay1 - ay0);
  gl.ClearColor(kFluidFar, kFluidFar, kFluidFar, kFluidFar);
  for (GLuint fb : {g.depth_fbo[0], g.depth_fbo[1]}) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fb);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  gl.ClearColor(0, 0, 0, 0);
  for (GLuint fb : {g.thickness_fbo, g.surface_fbo}) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fb);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  gl.Scissor(bx0, by0, bx1 - bx0, by1 - by0);

  // Depth: every particle, the nearest sphere front kept by GL_MIN.
  gl.Enable(GL_PROGRAM_POINT_SIZE);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_MIN);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.depth_fbo[0]);
  splats(gl, g.depth, f, radius_px);
  gl.BindVertexArray(r.vao_particles);
  gl.DrawArrays(GL_POINTS, 0, f.particle_count);

  // Thickness: every k-th particle standing for k, added up.
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFunc(GL_ONE, GL_ONE);
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.thickness_fbo);
  splats(gl, g.thickness, f, radius_px);
  gl.Uniform1f(g.thickness.weight, static_cast<float>(box.thin_stride));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.kind_table);
  gl.BindVertexArray(g.vao_thin);
  gl.BindBuffer(GL_ARRAY_BUFFER, r.particles.id);
  const auto stride = static_cast<GLsizei>(box.thin_stride * 4 * sizeof(float));
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  gl.VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  gl.DrawArrays(GL_POINTS, 0, box.thin_count);
  gl.Disable(GL_BLEND);

  // Smoothing: horizontal into depth 1, vertical back into depth 0.
  gl.UseProgram(g.smooth.id);
  gl.Uniform4i(g.smooth.area, ax0, ay0, ax1 - 1, ay1 - 1);
  gl.Uniform1f(g.smooth.radius_px, radius_px);
  gl.Uniform1f(g.smooth.sigma_z, kSmoothDepthRadii * box.radius);
  for (int pass = 0; pass < 2; ++pass) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, g.depth_fbo[1 - pass]);
    gl.BindTexture(GL_TEXTURE_2D, g.depth_tex[pass]);
    gl.Uniform2i(g.smooth.dir, pass == 0 ? 1 : 0, pass == 0 ? 0 : 1);
    screen_triangle(gl, r);
  }

  // Normals and depth.
  gl.BindFramebuffer(GL_FRAMEBUFFER, g.surface_fbo);
  gl.UseProgram(g.normals.id);
  gl.Uniform2f(g.normals.focal, f.projection(0, 0), f.projection(1, 1));
  gl.Uniform2f(g.normals.skew, f.projection(0, 2), f.projection(1, 2));
  gl.Uniform2f(g.normals.size, static_cast<float>(w), static_cast<float>(h));
  gl.Uniform4i(g.normals.area, ax0, ay0, ax1 - 1, ay1 - 1);
  gl.BindTexture(GL_TEXTURE_2D, g.depth_tex[0]);
  screen_triangle(gl, r);

  // What lies behind: the frame so far at the targets' size, a margin around the box for the
  // refraction's offset reads (resolved first when the frame is multisampled).
  if (resolved != 0) {
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
    gl.BlitFramebuffer(ox, oy, ox + f.width, oy + f.height, ox, oy, ox + f.width, oy + f.height, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
    gl.Enable(GL_SCISSOR_TEST);
  }
  const int mx = w / 16 + 2, my = h / 16 + 2;
  gl.Scissor(std::max(0, bx0 - mx), std::max(0, by0 - my), std::min(w, bx1 + mx) - std::max(0, bx0 - mx),
             std::min(h, by1 + my) - std::max(0, by0 - my));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved != 0 ? resolved : framebuffer);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.scene_fbo);
  gl.BlitFramebuffer(ox, oy, ox + f.width, oy + f.height, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);

  // The composite over the frame.
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl.Viewport(ox, oy, f.width, f.height);
  gl.ColorMask(f.colour_mask[0], f.colour_mask[1], f.colour_mask[2], f.colour_mask[3]);
  gl.Scissor(ox + box.x0, oy + box.y0, box.x1 - box.x0, box.y1 - box.y0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_TRUE);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const FluidCompositeProgram& c = g.composite;
  gl.UseProgram(c.id);
  gl.Uniform2f(c.inv_size, 1.0f / static_cast<float>(f.width), 1.0f / static_cast<float>(f.height));
  gl.Uniform2f(c.origin, static_cast<float>(ox), static_cast<float>(oy));
  gl.Uniform4f(c.projection, f.projection(0, 0), f.projection(1, 1), f.projection(2, 2), f.projection(2, 3));
  gl.Uniform2f(c.skew, f.projection(0, 2), f.projection(1, 2));
  const Eigen::Matrix3f eye_to_world = f.view.block<3, 3>(0, 0).transpose();
  gl.UniformMatrix3fv(c.eye_to_world, 1, GL_FALSE, eye_to_world.data());
  const Eigen::Vector3f to_light = -f.shadow.light;
  gl.Uniform3f(c.to_light, to_light.x(), to_light.y(), to_light.z());
  const Eigen::Vector3f key = key_light(f);
  gl.Uniform3f(c.key, key.x(), key.y(), key.z());
  const Rgb first{f.kind_table[0], f.kind_table[1], f.kind_table[2]};
  gl.Uniform3f(c.fallback, first.r, first.g, first.b);
  gl.Uniform1f(c.min_path, 0.5f * box.radius);
  gl.ActiveTexture(GL_TEXTURE2);
  gl.BindTexture(GL_TEXTURE_2D, g.scene_tex);
  gl.ActiveTexture(GL_TEXTURE1);
  gl.BindTexture(GL_TEXTURE_2D, g.thickness_tex);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, g.surface_tex);
  screen_triangle(gl, r);

  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
}

void liquid_surface_draw(const Gl& gl, const GpuResources& r, const FluidGpu& g, const FrameGeometry& f,
                         const VesselGeometry& v) {
  if (v.cap.count == 0) return;
  const LiquidSurfaceProgram& p = g.surface;
  gl.UseProgram(p.id);
  gl.UniformMatrix4fv(p.viewproj, 1, GL_FALSE, f.view_projection.data());
  gl.Uniform3f(p.eye, f.eye.x(), f.eye.y(), f.eye.z());
  const Eigen::Vector3f to_light = -f.shadow.light;
  gl.Uniform3f(p.to_light, to_light.x(), to_light.y(), to_light.z());
  const Eigen::Vector3f key = key_light(f);
  gl.Uniform3f(p.key, key.x(), key.y(), key.z());
  gl.Uniform3f(p.colour, v.colour.r, v.colour.g, v.colour.b);
  gl.Uniform1f(p.bottom_y, v.bottom_y);
  gl.BindVertexArray(r.vao_triangles);
  gl.DrawArrays(GL_TRIANGLES, v.cap.first, v.cap.count);
}

}  // namespace pourlab::render
