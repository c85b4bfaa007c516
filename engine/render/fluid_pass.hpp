#pragma once
// The liquid's look (render.hpp, LiquidLook; docs/rendering.md, "The liquid's look"): one
// place a frame calls to draw the falling liquid, and the resting surface's material.
//
// The fluid look, after van der Laan, Green and Sainz (2009), over targets at half the
// frame's resolution inside the particles' box on the screen:
//   depth      the particles as sphere splats, nearest eye depth (R32F, GL_MIN blending)
//   thickness  every k-th particle's chord, additive, weighted by its kind's colour (RGBA16F)
//   smooth     a separable bilateral filter of the depth, horizontal then vertical
//   normals    normals and depth from the smoothed depth (RGBA16F, premultiplied coverage)
//   scene      a copy of the frame drawn so far (what refraction looks through)
//   composite  at full resolution: Fresnel, reflection, refraction, absorption; the depth
//              written, so the frame's depth test places the stream among the vessels
// The beads look draws the particles as sprites (gpu_passes.hpp, particle_pass).
// Private to engine/render.
#include "render/frame_geometry.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_resources.hpp"
#include "render/render.hpp"

namespace pourlab::render {

/// The splats' programs: the depth pass and the thickness pass share a vertex shader.
struct FluidSplatProgram {
  GLuint id = 0;
  GLint view = -1, projection = -1, radius_px = -1, radius = -1, weight = -1;
};
struct FluidSmoothProgram {
  GLuint id = 0;
  GLint dir = -1, radius_px = -1, sigma_z = -1, area = -1;
};
struct FluidNormalProgram {
  GLuint id = 0;
  GLint focal = -1, skew = -1, size = -1, area = -1;
};
struct FluidCompositeProgram {
  GLuint id = 0;
  GLint inv_size = -1, origin = -1, projection = -1, skew = -1, eye_to_world = -1, to_light = -1, key = -1, fallback = -1, min_path = -1;
};
/// The resting surface in the liquid's material.
struct LiquidSurfaceProgram {
  GLuint id = 0;
  GLint viewproj = -1, eye = -1, to_light = -1, key = -1, colour = -1, behind = -1, bottom_y = -1;
};

/// The fluid look's programs and half-resolution targets (made again when the frame's size
/// changes).
struct FluidGpu {
  FluidSplatProgram depth, thickness;
  FluidSmoothProgram smooth;
  FluidNormalProgram normals;
  FluidCompositeProgram composite;
  LiquidSurfaceProgram surface;
  GLuint vao_thin = 0;  // the particles' buffer, every k-th particle (stride set per frame)
  int width = 0, height = 0;  // the targets' size
  GLuint depth_tex[2] = {0, 0}, depth_fbo[2] = {0, 0};  // splats, then smoothing ping-pong
  GLuint thickness_tex = 0, thickness_fbo = 0;
  GLuint surface_tex = 0, surface_fbo = 0;
  GLuint scene_tex = 0, scene_fbo = 0;
};

/// Builds the programs; throws RenderError with the driver's log when one does not build.
FluidGpu make_fluid_gpu(const Gl& gl);
void delete_fluid_gpu(const Gl& gl, FluidGpu& fluid);

/// Draws the falling liquid into `framebuffer` (the frame's, bound with its depth, the
/// frame's f.width x f.height at the current viewport's origin: all of it, or one eye's half
/// of a stereo pair) in the given look, after everything opaque is drawn (the refraction
/// sees it), through f's camera and f.fluid's box (a stereo eye's: the renderer swaps them
/// in). Its own targets are drawn with every colour channel; the frame with f.colour_mask
/// (an anaglyph's eye), which it leaves set. `resolved` is the single-sample framebuffer of the same size to copy from when
/// `framebuffer` is multisampled (0 when it is not). Leaves `framebuffer` bound with that
/// viewport.
void falling_liquid_pass(const Gl& gl, const GpuResources& r, FluidGpu& fluid, const FrameGeometry& f,
                         LiquidLook look, GLuint framebuffer, GLuint resolved);

/// Draws vessel `v`'s resting surface (its cap range) in the liquid's material; the caller
/// has set the stencil for the dipped vessels' cut-out. Restores the lit program's state
/// only by the caller's next use_lit.
void liquid_surface_draw(const Gl& gl, const GpuResources& r, const FluidGpu& fluid, const FrameGeometry& f,
                         const VesselGeometry& v);

}  // namespace pourlab::render
