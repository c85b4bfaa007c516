#pragma once
// A side-by-side stereo frame's composition (docs/rendering.md, "Stereo"): each eye is drawn
// whole, by the same passes as a mono frame, into a framebuffer of half the width, and the
// two are blitted into the halves of the picture. Each eye being a frame of its own keeps
// every pass as it is: no pass has to know about a viewport's offset. (An anaglyph needs no
// framebuffer of its own: renderer.cpp draws both eyes into the picture through colour
// masks.) Private to engine/render.
#include "render/gl_api.hpp"

namespace pourlab::render {

/// The two eyes' framebuffers (colour textures, depth-stencil renderbuffers); made on first
/// use, remade when an eye's size changes.
struct StereoTargets {
  GLuint fbo[2] = {0, 0}, colour[2] = {0, 0}, depth[2] = {0, 0};
  int width[2] = {0, 0}, height = 0;
};

/// Makes (or keeps) eye framebuffers of left_w x h and right_w x h; throws RenderError when
/// the GL cannot make them.
void ensure_stereo_targets(const Gl& gl, StereoTargets& t, int left_w, int right_w, int h);
void delete_stereo_targets(const Gl& gl, StereoTargets& t);

/// Into `framebuffer`: the left eye in the left half, the right eye in the right half.
void compose_side_by_side(const Gl& gl, const StereoTargets& t, GLuint framebuffer);

}  // namespace pourlab::render
