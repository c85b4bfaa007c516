#pragma once
// A stereo frame's composition (docs/rendering.md, "Stereo"): each eye is drawn whole, by
// the same passes as a mono frame, into a framebuffer of its own, and the two are then made
// one picture -- red/cyan anaglyph by a full-screen pass, side by side by two blits. Each
// eye being a frame of its own keeps every pass as it is: no pass has to know about colour
// masks or a viewport's offset. Private to engine/render.
#include "render/gl_api.hpp"

namespace pourlab::render {

/// The two eyes' framebuffers (colour textures, depth-stencil renderbuffers) and the
/// anaglyph's program; made on first use, remade when an eye's size changes.
struct StereoTargets {
  GLuint fbo[2] = {0, 0}, colour[2] = {0, 0}, depth[2] = {0, 0};
  int width[2] = {0, 0}, height = 0;
  GLuint anaglyph = 0;
};

/// Makes (or keeps) eye framebuffers of left_w x h and right_w x h; throws RenderError when
/// the GL cannot make them or the program does not build.
void ensure_stereo_targets(const Gl& gl, StereoTargets& t, int left_w, int right_w, int h);
void delete_stereo_targets(const Gl& gl, StereoTargets& t);

/// Into `framebuffer` (w x h, the eyes' size): red from the left eye, green and blue from
/// the right eye (plain channel masks, the cheapest red/cyan anaglyph); `vao_empty` a
/// vertex array without attributes for the full-screen triangle.
void compose_anaglyph(const Gl& gl, const StereoTargets& t, GLuint vao_empty, GLuint framebuffer, int w, int h);
/// Into `framebuffer`: the left eye in the left half, the right eye in the right half.
void compose_side_by_side(const Gl& gl, const StereoTargets& t, GLuint framebuffer);

}  // namespace pourlab::render
