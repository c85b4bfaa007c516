// The renderer (render.hpp): a frame is its CPU geometry (frame_geometry.hpp, a pure
// function of the scene) and then the GL passes (gpu_passes.hpp) over resources made once
// (gpu_resources.hpp). Always into our own framebuffer object, so every context yields the
// same pixels.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "render/fluid_pass.hpp"
#include "render/font.hpp"
#include "render/frame_geometry.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_passes.hpp"
#include "render/gpu_resources.hpp"
#include "render/hud_build.hpp"
#include "render/render.hpp"
#include "render/stereo_compose.hpp"

namespace pourlab::render {

double droplet_radius(double particles_per_cc) {
  // A droplet of volume 1/N: (4/3) pi r^3 = 1/N.
  if (!(particles_per_cc > 0)) return 0;
  return std::cbrt(3.0 / (4.0 * std::numbers::pi * particles_per_cc));
}

namespace {

// Everything a set's still picture depends on: the set, the floor, the camera, the light,
// the taps and the picture's size. Not the vessels, particles or shadows: the still picture
// holds only the set's boxes, the taps' bodies and the counter top without shadows.
void still_key(const Scene& s, int w, int h, std::vector<double>& key) {
  key.clear();
  const SetDraw& t = s.set;
  key.insert(key.end(), {static_cast<double>(t.kind), t.x0, t.x1, t.back_z, t.front_z, t.sink.x0, t.sink.z0,
                         t.sink.x1, t.sink.z1, s.floor.y, s.floor.centre.x(), s.floor.centre.y(), s.floor.half_size,
                         s.camera.fov_y_deg, static_cast<double>(w), static_cast<double>(h)});
  for (const Eigen::Vector3d& v : {s.camera.eye, s.camera.target, s.light_direction})
    key.insert(key.end(), {v.x(), v.y(), v.z()});
  for (const auto& tap : s.taps)
    key.insert(key.end(), {tap.position.x(), tap.position.y(), tap.position.z(), tap.direction.x(),
                           tap.direction.y(), tap.direction.z(), tap.radius});
}

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

struct Renderer::Impl {
  Context& ctx;
  bool active;
  Gl gl;
  std::unique_ptr<Font> font;
  GpuResources gpu;
  FluidGpu fluid;
  LiquidLook look = LiquidLook::fluid;
  GLuint fbo = 0, rb_color = 0, rb_depth = 0;
  // With antialiasing: the frame is drawn into these multisampled buffers and resolved
  // into fbo (which read and present_to_window use) by a blit.
  GLuint ms_fbo = 0, ms_color = 0, ms_depth = 0;
  int samples = 1, fb_samples = 1;
  int fb_w = 0, fb_h = 0;
  // A set's still part (its boxes, the taps' bodies, the counter top without shadows) is the
  // same in every frame of a session but covers the whole picture, which llvmpipe would
  // shade again each frame: drawn once into this framebuffer and copied into each frame
  // (docs/rendering.md, "Scene sets"). Without a set, or with multisampling, not used.
  GLuint still_fbo = 0, still_color = 0, still_depth = 0;
  std::vector<double> still_drawn, still_wanted;  // the key of what it holds, of this frame
  DrawStats stats;
  std::vector<std::uint8_t> row_scratch;  // one row, for flipping a read picture
  // Kept between frames: a fresh multi-megabyte vector each frame costs its page faults
  // again, which at 1e5 particles took more time than everything else on the CPU side.
  FrameGeometry frame;
  StereoTargets eyes;  // a stereo frame's two eyes (stereo_compose.hpp); made on first use
  std::vector<Vertex2D> hud;
  unsigned atlas_revision = 0;  // the font's revision the GPU atlas holds
  // The 2D layer's pictures (the menu's) this frame, and a texture for each picture shown:
  // kept while frames show it (the entry holds the picture, so its address is not reused),
  // dropped the first frame that does not.
  std::vector<PictureRun> pictures;
  std::vector<HudPictureRun> picture_runs;
  struct PictureTexture {
    std::shared_ptr<const Image> image;
    GLuint texture = 0;
    bool used = false;
  };
  std::vector<PictureTexture> picture_textures;

  explicit Impl(Context& c) : ctx(c), active(c.can_draw()) {
    if (!active) return;
    ctx.make_current();
    gl = load_gl([this](const char* n) { return ctx.proc(n); });
    font = std::make_unique<Font>(default_font_paths(), 18.0f, 40.0f);
    gpu = make_gpu_resources(gl, *font);
    fluid = make_fluid_gpu(gl);
    atlas_revision = font->revision();
  }

  ~Impl() {
    if (!active) return;
    ctx.make_current();
    delete_gpu_resources(gl, gpu);
    for (auto& t : picture_textures) gl.DeleteTextures(1, &t.texture);
    delete_stereo_targets(gl, eyes);
    delete_fluid_gpu(gl, fluid);
    release_fbo();
  }

  // A texture for each of this frame's pictures (made for a picture not shown before), in
  // the runs hud_pass draws; the textures of pictures no longer shown deleted.
  void upload_pictures() {
    picture_runs.clear();
    for (auto& t : picture_textures) t.used = false;
    for (const PictureRun& run : pictures) {
      if (!run.image || run.image->width <= 0 || run.image->height <= 0 ||
          run.image->rgba.size() != static_cast<std::size_t>(run.image->width) * run.image->height * 4)
        continue;
      auto it = std::find_if(picture_textures.begin(), picture_textures.end(),
                             [&](const PictureTexture& t) { return t.image == run.image; });
      if (it == picture_textures.end()) {
        picture_textures.push_back({run.image, picture_texture(gl, *run.image), false});
        it = picture_textures.end() - 1;
      }
      it->used = true;
      picture_runs.push_back({static_cast<int>(run.first), it->texture});
    }
    for (auto& t : picture_textures)
      if (!t.used) gl.DeleteTextures(1, &t.texture);
    std::erase_if(picture_textures, [](const PictureTexture& t) { return !t.used; });
  }

  void release_fbo() {
    for (GLuint* f : {&fbo, &ms_fbo, &still_fbo})
      if (*f != 0) gl.DeleteFramebuffers(1, f);
    for (GLuint* r : {&rb_color, &rb_depth, &ms_color, &ms_depth, &still_color, &still_depth})
      if (*r != 0) gl.DeleteRenderbuffers(1, r);
    fbo = rb_color = rb_depth = ms_fbo = ms_color = ms_depth = still_fbo = still_color = still_depth = 0;
    still_drawn.clear();
  }

  // A framebuffer of colour and depth-stencil renderbuffers with `n` samples (1 = plain).
  void make_fbo(int w, int h, int n, GLuint& f, GLuint& colour, GLuint& depth) {
    auto storage = [&](GLenum format) {
      if (n > 1) gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, w, h);
      else gl.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    };
    gl.GenRenderbuffers(1, &colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
    storage(GL_RGBA8);
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    storage(GL_DEPTH24_STENCIL8);
    gl.GenFramebuffers(1, &f);
    gl.BindFramebuffer(GL_FRAMEBUFFER, f);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("renderer: cannot make a " + std::to_string(w) + "x" + std::to_string(h) +
                        " framebuffer with " + std::to_string(n) + " samples (too large for this GL?)");
    }
  }

  void ensure_fbo(int w, int h) {
    if (fbo != 0 && w == fb_w && h == fb_h && samples == fb_samples) return;
    release_fbo();
    make_fbo(w, h, 1, fbo, rb_color, rb_depth);
    if (samples > 1) make_fbo(w, h, samples, ms_fbo, ms_color, ms_depth);
    fb_w = w;
    fb_h = h;
    fb_samples = samples;
  }

  void draw(const Scene& scene, int w, int h);
  void draw_stereo(int w, int h);

  // Multisampling's resolve of the w x h corner of ms_fbo into `target`: each pixel becomes
  // the mean of its samples.
  void resolve_into(GLuint target, int w, int h) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target);
  }
};

void Renderer::Impl::draw(const Scene& scene, int w, int h) {
  const auto t0 = Clock::now();
  build_frame_geometry(scene, w, h, frame);
  hud.clear();
  pictures.clear();
  build_hud(scene, w, h, *font, frame.labels, hud, keep_clear_boxes(scene, frame.vessel_boxes), &pictures);
  stats.geometry_ms = ms_since(t0);

  const auto t1 = Clock::now();
  ctx.make_current();
  ensure_fbo(w, h);
  upload(gl, gpu.triangles, frame.triangles.data(), frame.triangles.size() * sizeof(Vertex));
  upload(gl, gpu.particles, frame.particles.data(), frame.particles.size() * sizeof(float));
  upload(gl, gpu.hud, hud.data(), hud.size() * sizeof(Vertex2D));
  if (font->revision() != atlas_revision) {  // text of this frame baked new glyphs
    gl.BindTexture(GL_TEXTURE_2D, gpu.atlas);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font->atlas_width(), font->atlas_height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                  font->atlas().data());
    atlas_revision = font->revision();
  }
  upload_kind_table(gl, gpu, frame.kind_table);
  upload_pictures();

  shadow_mask_pass(gl, gpu, frame);
  blur_pass(gl, gpu, frame);
  if (frame.stereo != StereoMode::off) {
    draw_stereo(w, h);
    gl.Finish();
    stats.gpu_ms = ms_since(t1);
    return;
  }
  const bool still = frame.set != SetKind::none && ms_fbo == 0;
  if (still) {
    if (still_fbo == 0) make_fbo(w, h, 1, still_fbo, still_color, still_depth);
    still_key(scene, w, h, still_wanted);
    if (still_wanted != still_drawn) {
      begin_frame(gl, still_fbo, frame);
      set_pass(gl, gpu, frame);
      floor_pass(gl, gpu, frame, FloorCells::still);
      still_drawn.swap(still_wanted);
    }
    begin_frame_from(gl, still_fbo, fbo, frame);
  } else {
    begin_frame(gl, ms_fbo != 0 ? ms_fbo : fbo, frame);
    set_pass(gl, gpu, frame);
  }
  liquid_pass(gl, gpu, frame, look == LiquidLook::fluid ? &fluid : nullptr);
  floor_pass(gl, gpu, frame, still ? FloorCells::shaded_only : FloorCells::all);
  // The falling liquid, after everything opaque (the fluid look refracts it): one call.
  falling_liquid_pass(gl, gpu, fluid, frame, look, ms_fbo != 0 ? ms_fbo : fbo, ms_fbo != 0 ? fbo : 0);
  rim_pass(gl, gpu, frame);
  glass_pass(gl, gpu, frame);
  mark_pass(gl, gpu, frame);
  hud_pass(gl, gpu, frame, static_cast<int>(hud.size()), picture_runs);
  if (ms_fbo != 0) resolve_into(fbo, w, h);
  gl.Finish();
  stats.gpu_ms = ms_since(t1);
}

// Each eye is drawn whole by the same passes with its own camera (the shadow mask, which
// does not depend on the eye, is shared), the falling liquid and the resting surfaces in the
// frame's look: the fluid look's box is that eye's (FrameGeometry::eye_fluid, from its
// view-projection on its picture) and its passes reconstruct points through that eye's
// off-axis frustum. Anaglyph: both eyes into the frame's own buffer, the right one through a
// colour mask (plain masks: the left eye's red, the right eye's green and blue; its clear
// clears only those, and the depth and stencil again; the fluid look draws its own targets
// with every channel and puts the eye's mask back for its composite). Side by side: each eye
// into a framebuffer of half the width, blitted into its half (stereo_compose.hpp); the
// fluid look keeps to the eye's viewport. A set's still picture is not used: it holds one
// eye's view.
void Renderer::Impl::draw_stereo(int w, int h) {
  const bool side_by_side = frame.stereo == StereoMode::side_by_side;
  const int widths[2] = {side_by_side ? w / 2 : w, side_by_side ? w - w / 2 : w};
  if (side_by_side) ensure_stereo_targets(gl, eyes, widths[0], widths[1], h);
  const EyeCamera centre{frame.eye, frame.view, frame.projection};
  const FluidGeometry centre_fluid = frame.fluid;
  const FluidGpu* surface = look == LiquidLook::fluid ? &fluid : nullptr;
  auto use = [this](const EyeCamera& c) {
    frame.eye = c.eye;
    frame.view = c.view;
    frame.projection = c.projection;
    frame.view_projection = c.projection * c.view;
  };
  // The left eye writes every channel (an unmasked write costs llvmpipe less than a masked
  // one, which must read the pixel back), then the right eye's clear and draws replace
  // green and blue everywhere: what is left of the left eye is its red.
  constexpr std::array<std::array<bool, 4>, 2> kAnaglyphMasks{{{true, true, true, true}, {false, true, true, false}}};
  const GLuint whole = ms_fbo != 0 ? ms_fbo : fbo;
  for (int i = 0; i < 2; ++i) {
    use(frame.eyes[static_cast<std::size_t>(i)]);
    frame.fluid = frame.eye_fluid[static_cast<std::size_t>(i)];
    frame.width = widths[i];
    if (!side_by_side) frame.colour_mask = kAnaglyphMasks[static_cast<std::size_t>(i)];
    const auto& m = frame.colour_mask;
    gl.ColorMask(m[0], m[1], m[2], m[3]);
    const GLuint target = side_by_side && ms_fbo == 0 ? eyes.fbo[i] : whole;
    begin_frame(gl, target, frame);
    set_pass(gl, gpu, frame);
    liquid_pass(gl, gpu, frame, surface);
    floor_pass(gl, gpu, frame, FloorCells::all);
    // After everything opaque, as in mono (the fluid look refracts it).
    falling_liquid_pass(gl, gpu, fluid, frame, look, target, ms_fbo != 0 ? fbo : 0);
    rim_pass(gl, gpu, frame);
    glass_pass(gl, gpu, frame);
    mark_pass(gl, gpu, frame);
    if (side_by_side) {
      // The HUD laid out for the whole picture, squeezed into the half as the eye's scene
      // is (a side-by-side display stretches each half back to the full width).
      frame.width = w;
      hud_pass(gl, gpu, frame, static_cast<int>(hud.size()), picture_runs);
      if (ms_fbo != 0) resolve_into(eyes.fbo[i], widths[i], h);
    }
  }
  frame.colour_mask = {true, true, true, true};
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  use(centre);
  frame.fluid = centre_fluid;
  frame.width = w;
  if (side_by_side) {
    compose_side_by_side(gl, eyes, fbo);
    return;
  }
  // The HUD over both eyes, the same in each: on the screen's plane.
  hud_pass(gl, gpu, frame, static_cast<int>(hud.size()), picture_runs);
  if (ms_fbo != 0) resolve_into(fbo, w, h);
}

Renderer::Renderer(Context& context) : impl_(std::make_unique<Impl>(context)) {}
Renderer::~Renderer() = default;

void Renderer::draw(const Scene& scene, int width, int height) {
  if (!impl_->active) {
    impl_->fb_w = width;
    impl_->fb_h = height;
    return;
  }
  impl_->draw(scene, width, height);
}

Image Renderer::read() {
  Image img;
  read(img);
  return img;
}

void Renderer::read(Image& img) {
  Impl& m = *impl_;
  const auto t0 = Clock::now();
  img.width = m.fb_w;
  img.height = m.fb_h;
  const std::size_t row = static_cast<std::size_t>(m.fb_w) * 4;
  img.rgba.resize(row * m.fb_h);
  if (!m.active || m.fbo == 0) {
    std::fill(img.rgba.begin(), img.rgba.end(), 0);
    return;
  }
  m.ctx.make_current();
  m.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  m.gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  m.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  // Straight into the picture (the renderbuffer is RGBA8, so this is a copy), then the rows
  // swapped in place: GL's rows go bottom up, pictures' top down.
  m.gl.ReadPixels(0, 0, m.fb_w, m.fb_h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  m.row_scratch.resize(row);
  for (int y = 0; y < m.fb_h / 2; ++y) {
    std::uint8_t* a = img.rgba.data() + y * row;
    std::uint8_t* b = img.rgba.data() + (m.fb_h - 1 - y) * row;
    std::copy_n(a, row, m.row_scratch.data());
    std::copy_n(b, row, a);
    std::copy_n(m.row_scratch.data(), row, b);
  }
  m.stats.readback_ms = ms_since(t0);
}

void Renderer::present_to_window() {
  Impl& m = *impl_;
  if (!m.active || m.fbo == 0) return;
  int ww = 0, wh = 0;
  m.ctx.drawable_size(ww, wh);
  if (ww <= 0 || wh <= 0) return;
  m.ctx.make_current();
  m.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  m.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  m.gl.BlitFramebuffer(0, 0, m.fb_w, m.fb_h, 0, 0, ww, wh, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  m.ctx.swap();
}

void Renderer::set_samples(int n) {
  Impl& m = *impl_;
  n = std::max(1, n);
  if (m.active && n > 1) {
    m.ctx.make_current();
    GLint most = 1;
    m.gl.GetIntegerv(GL_MAX_SAMPLES, &most);
    n = std::min(n, static_cast<int>(most));
  }
  m.samples = n;
}

int Renderer::samples() const { return impl_->samples; }

void Renderer::set_liquid_look(LiquidLook look) { impl_->look = look; }
LiquidLook Renderer::liquid_look() const { return impl_->look; }

const DrawStats& Renderer::stats() const { return impl_->stats; }

}  // namespace pourlab::render
