#pragma once
// The GL half of a frame, one function per pass, in the order the renderer calls them:
//   shadow_mask_pass  casters projected along the light into the mask (red: solid, green:
//                     droplets, which add up)
//   blur_pass         the mask blurred (soft shadows), inside the shadows' rectangle only
//   begin_frame       the frame's framebuffer cleared
//   set_pass          a scene set's boxes and steel taps (opaque; nothing without a set)
//   liquid_pass       taps, liquid bodies, surfaces (dipped vessels stencilled out)
//   floor_pass        the floor, after the opaque things so depth rejects what they cover
//   (falling liquid)  fluid_pass.hpp: the fluid look, or particle_pass's droplets as sphere
//                     sprites (the beads look)
//   rim_pass          rims, blended over what is behind them (antialiased ribbons)
//   glass_pass        translucent walls, back faces then front faces, no depth writes
//   mark_pass         marks over the glass
//   hud_pass          the 2D layer
// Each pass sets the GL state it relies on and draws only what FrameGeometry holds (already
// uploaded into the resources' buffers). Private to engine/render.
#include <vector>

#include "render/frame_geometry.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_resources.hpp"

namespace pourlab::render {
struct FluidGpu;
}

namespace pourlab::render {

void shadow_mask_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
void blur_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
/// Binds `framebuffer` at the frame's size and clears colour, depth and stencil.
void begin_frame(const Gl& gl, GLuint framebuffer, const FrameGeometry& f);
void set_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
/// `surface`: the fluid look's programs, whose material the resting surfaces take; nullptr =
/// the beads look's plainly lit surface.
void liquid_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, const FluidGpu* surface = nullptr);
void particle_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
/// Which of the floor's cells a floor pass draws.
enum class FloorCells {
  all,          // the shaded cell with the mask, the others without (no still picture)
  shaded_only,  // over a set's still picture: only the cell the shadows reach, pulled a
                // hair towards the eye (polygon offset) so it wins over the still floor there
  still,        // into a set's still picture: every cell without shadows
};
void floor_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, FloorCells cells = FloorCells::all);
/// Binds `framebuffer` and copies the set's still picture (colour, depth, stencil) into it,
/// in place of begin_frame's clear.
void begin_frame_from(const Gl& gl, GLuint still, GLuint framebuffer, const FrameGeometry& f);
void rim_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
void glass_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
void mark_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f);
/// A picture's quad in the HUD buffer: the six vertices from `first`, textured from `texture`.
struct HudPictureRun {
  int first = 0;
  GLuint texture = 0;
};
/// `vertices` of the HUD buffer (Vertex2D, window pixels), in order; the `pictures` (by
/// `first`, ascending) from their own textures, the rest from the font atlas.
void hud_pass(const Gl& gl, const GpuResources& r, const FrameGeometry& f, int vertices,
              const std::vector<HudPictureRun>& pictures = {});

}  // namespace pourlab::render
