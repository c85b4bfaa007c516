// A stereo frame's composition (stereo_compose.hpp).
#include "render/stereo_compose.hpp"

#include <string>

#include "render/render.hpp"

namespace pourlab::render {

namespace {

void release_eye(const Gl& gl, StereoTargets& t, int i) {
  if (t.fbo[i] != 0) gl.DeleteFramebuffers(1, &t.fbo[i]);
  if (t.colour[i] != 0) gl.DeleteTextures(1, &t.colour[i]);
  if (t.depth[i] != 0) gl.DeleteRenderbuffers(1, &t.depth[i]);
  t.fbo[i] = t.colour[i] = t.depth[i] = 0;
  t.width[i] = 0;
}

void make_eye(const Gl& gl, StereoTargets& t, int i, int w, int h) {
  gl.GenTextures(1, &t.colour[i]);
  gl.BindTexture(GL_TEXTURE_2D, t.colour[i]);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // One texel per pixel of the picture: no filtering.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.GenRenderbuffers(1, &t.depth[i]);
  gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth[i]);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
  gl.GenFramebuffers(1, &t.fbo[i]);
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo[i]);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour[i], 0);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t.depth[i]);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("renderer: cannot make a " + std::to_string(w) + "x" + std::to_string(h) +
                      " framebuffer for a stereo eye");
  }
  t.width[i] = w;
}

}  // namespace

void ensure_stereo_targets(const Gl& gl, StereoTargets& t, int left_w, int right_w, int h) {
  const int widths[2] = {left_w, right_w};
  for (int i = 0; i < 2; ++i) {
    if (t.fbo[i] != 0 && t.width[i] == widths[i] && t.height == h) continue;
    release_eye(gl, t, i);
    make_eye(gl, t, i, widths[i], h);
  }
  t.height = h;
}

void delete_stereo_targets(const Gl& gl, StereoTargets& t) {
  for (int i = 0; i < 2; ++i) release_eye(gl, t, i);
  t.height = 0;
}

void compose_side_by_side(const Gl& gl, const StereoTargets& t, GLuint framebuffer) {
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  int x = 0;
  for (int i = 0; i < 2; ++i) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo[i]);
    gl.BlitFramebuffer(0, 0, t.width[i], t.height, x, 0, x + t.width[i], t.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    x += t.width[i];
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

}  // namespace pourlab::render
