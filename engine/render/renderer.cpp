// The renderer (render.hpp): one frame = shadow mask -> blur -> floor -> opaque things
// (taps, liquid, particles, rims, marks) -> translucent vessel walls -> HUD. Always into
// our own framebuffer object, so every context yields the same pixels.
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "render/font.hpp"
#include "render/gl_api.hpp"
#include "render/hud_build.hpp"
#include "render/mesh_build.hpp"
#include "render/render.hpp"
#include "render/shaders.hpp"

namespace pourlab::render {

double droplet_radius(double particles_per_cc) {
  // A droplet of volume 1/N: (4/3) pi r^3 = 1/N.
  if (!(particles_per_cc > 0)) return 0;
  return std::cbrt(3.0 / (4.0 * std::numbers::pi * particles_per_cc));
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr int kMask = 256;  // shadow mask texels per side (0.35 cm at a 45 cm half floor)
constexpr int kMaxKinds = 16;
// The smallest side of a droplet's square in the shadow mask (texels; see drop_px).
constexpr float kDropShadowTexels = 4.0f;
// The most droplets drawn into the shadow mask (see the mask pass).
constexpr GLsizei kMaskDroplets = 2000;
// A full shadow darkens the floor by this fraction.
constexpr float kShadowStrength = 0.6f;
// The droplets' occlusion is scaled up by this before it darkens the floor: a stream 2-3
// mask texels wide keeps only about half its peak after the blur (sigma 2 texels), and the
// trainees need to see where it will land.
constexpr float kStreamShadowGain = 2.0f;

struct Range {
  GLint first = 0;
  GLsizei count = 0;
};

Range append(Triangles& all, const Triangles& part) {
  Range r{static_cast<GLint>(all.size()), static_cast<GLsizei>(part.size())};
  all.insert(all.end(), part.begin(), part.end());
  return r;
}

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target) {
  Eigen::Vector3f f = (target - eye).normalized();
  Eigen::Vector3f up = std::abs(f.y()) > 0.999f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y, float aspect, float znear, float zfar) {
  const float t = 1.0f / std::tan(fov_y * 0.5f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (zfar + znear) / (znear - zfar);
  m(2, 3) = 2.0f * zfar * znear / (znear - zfar);
  m(3, 2) = -1.0f;
  return m;
}

Rgb liquid_colour(const VesselDraw& v, const std::vector<Rgb>& kinds) {
  // Mixes blend by proportion: sum_k p_k c_k / sum_k p_k.
  double r = 0, g = 0, b = 0, total = 0;
  for (std::size_t k = 0; k < v.mix.size() && k < kinds.size(); ++k) {
    const double p = std::max(0.0, v.mix[k]);
    r += p * kinds[k].r;
    g += p * kinds[k].g;
    b += p * kinds[k].b;
    total += p;
  }
  if (!(total > 0)) return kinds.empty() ? Rgb{0.25f, 0.5f, 0.95f} : kinds[0];
  return {static_cast<float>(r / total), static_cast<float>(g / total),
          static_cast<float>(b / total)};
}

/// A rectangle of the floor, [x0, x1] x [z0, z1] in world x and z.
struct FloorRect {
  float x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  bool empty() const { return !(x0 < x1 && z0 < z1); }
};

/// The part of the floor square that shadows can darken: every caster point p above the
/// floor moved along the light L to it, q = p - L (p.y - floor) / L.y, grown by `margin`
/// (the blur's reach and a droplet's footprint) and cut to the square. Outside it the mask
/// is zero, so neither the blur nor the floor's texture read is needed there.
class ShadowBounds {
 public:
  ShadowBounds(const Eigen::Vector3f& light, const Floor& f) : light_(light), floor_(f) {}
  void add(float x, float y, float z) {
    const float above = y - static_cast<float>(floor_.y);
    if (above < 0) return;
    const float qx = x - light_.x() * above / light_.y(), qz = z - light_.z() * above / light_.y();
    r_.x0 = std::min(r_.x0, qx);
    r_.x1 = std::max(r_.x1, qx);
    r_.z0 = std::min(r_.z0, qz);
    r_.z1 = std::max(r_.z1, qz);
  }
  FloorRect rect(float margin) const {
    const float cx = static_cast<float>(floor_.centre.x()), cz = static_cast<float>(floor_.centre.y());
    const float hs = static_cast<float>(floor_.half_size);
    return {std::max(r_.x0 - margin, cx - hs), std::max(r_.z0 - margin, cz - hs),
            std::min(r_.x1 + margin, cx + hs), std::min(r_.z1 + margin, cz + hs)};
  }

 private:
  Eigen::Vector3f light_;
  Floor floor_;
  FloorRect r_{1e30f, 1e30f, -1e30f, -1e30f};
};

}  // namespace

struct Renderer::Impl {
  Context& ctx;
  bool active;
  Gl gl;
  GLuint lit = 0, line = 0, glass = 0, floor = 0, floor_plain = 0, shadow = 0, blur = 0, particle = 0, hud = 0;
  GLuint vao_tri = 0, vbo_tri = 0, vao_pts = 0, vbo_pts = 0, vao_hud = 0, vbo_hud = 0;
  GLuint vao_mask_pts = 0;  // every k-th particle, for the shadow mask
  GLuint vao_empty = 0;
  GLuint fbo = 0, rb_color = 0, rb_depth = 0;
  // With antialiasing: the frame is drawn into these multisampled buffers and resolved
  // into fbo (which read and present_to_window use) by a blit.
  GLuint ms_fbo = 0, ms_color = 0, ms_depth = 0;
  int samples = 1, fb_samples = 1;
  GLuint mask_fbo[2] = {0, 0}, mask_tex[2] = {0, 0};
  GLuint atlas = 0;
  GLint kind_loc[kMaxKinds] = {};  // the particle program's u_kinds[k], looked up once
  int fb_w = 0, fb_h = 0;
  std::unique_ptr<Font> font;
  DrawStats stats;
  std::vector<std::uint8_t> row_scratch;  // one row, for flipping a read picture
  // Per-frame buffers kept between frames: a fresh multi-megabyte vector (or GL buffer
  // store) each frame costs its page faults again, which at 1e5 particles took more time
  // than everything else on the CPU side.
  Triangles all_, part_;
  std::vector<float> pts_;
  std::vector<Vertex2D> hud_;
  GLsizeiptr cap_tri = 0, cap_pts = 0, cap_hud = 0;  // bytes allocated in each GL buffer

  // Uploads `bytes` into `vbo`, growing its store (to twice what is needed, so a growing
  // scene does not reallocate every frame) only when it is too small.
  void upload(GLuint vbo, GLsizeiptr& capacity, const void* data, std::size_t bytes) {
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto n = static_cast<GLsizeiptr>(bytes);
    if (n > capacity) {
      capacity = std::max<GLsizeiptr>(2 * n, 4096);
      gl.BufferData(GL_ARRAY_BUFFER, capacity, nullptr, GL_STREAM_DRAW);
    }
    if (n > 0) gl.BufferSubData(GL_ARRAY_BUFFER, 0, n, data);
  }

  explicit Impl(Context& c) : ctx(c), active(c.can_draw()) {
    if (!active) return;
    ctx.make_current();
    gl = load_gl([this](const char* n) { return ctx.proc(n); });
    lit = build_program(gl, "lit", kLitVertex, lit_fragment().c_str(), {"a_pos", "a_normal"});
    line = build_program(gl, "line", kLitVertex, line_fragment().c_str(), {"a_pos", "a_normal"});
    glass = build_program(gl, "glass", kGlassVertex, kGlassFragment, {"a_pos", "a_normal"});
    floor = build_program(gl, "floor", kFloorVertex, floor_fragment(true).c_str(), {"a_pos"});
    floor_plain = build_program(gl, "floor_plain", kFloorVertex, floor_fragment(false).c_str(), {"a_pos"});
    shadow = build_program(gl, "shadow", kShadowVertex, kShadowFragment, {"a_pos"});
    blur = build_program(gl, "blur", kBlurVertex, kBlurFragment, {});
    particle = build_program(gl, "particle", kParticleVertex, kParticleFragment,
                             {"a_pos", "a_kind"});
    hud = build_program(gl, "hud", kHudVertex, kHudFragment, {"a_pos", "a_uv", "a_color"});
    for (int k = 0; k < kMaxKinds; ++k) {
      const std::string name = "u_kinds[" + std::to_string(k) + "]";
      kind_loc[k] = gl.GetUniformLocation(particle, name.c_str());
    }

    gl.GenVertexArrays(1, &vao_tri);
    gl.GenBuffers(1, &vbo_tri);
    gl.BindVertexArray(vao_tri);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_tri);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                           reinterpret_cast<void*>(3 * sizeof(float)));

    gl.GenVertexArrays(1, &vao_pts);
    gl.GenBuffers(1, &vbo_pts);
    gl.BindVertexArray(vao_pts);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_pts);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 4 * sizeof(float),
                           reinterpret_cast<void*>(3 * sizeof(float)));

    gl.GenVertexArrays(1, &vao_mask_pts);
    gl.BindVertexArray(vao_mask_pts);
    gl.EnableVertexAttribArray(0);

    gl.GenVertexArrays(1, &vao_hud);
    gl.GenBuffers(1, &vbo_hud);
    gl.BindVertexArray(vao_hud);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_hud);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex2D), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex2D),
                           reinterpret_cast<void*>(2 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex2D),
                           reinterpret_cast<void*>(4 * sizeof(float)));
    gl.GenVertexArrays(1, &vao_empty);
    gl.BindVertexArray(0);

    for (int i = 0; i < 2; ++i) {
      gl.GenTextures(1, &mask_tex[i]);
      gl.BindTexture(GL_TEXTURE_2D, mask_tex[i]);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG8, kMask, kMask, 0, GL_RG, GL_UNSIGNED_BYTE, nullptr);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl.GenFramebuffers(1, &mask_fbo[i]);
      gl.BindFramebuffer(GL_FRAMEBUFFER, mask_fbo[i]);
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, mask_tex[i], 0);
      if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw RenderError("renderer: the shadow mask framebuffer is incomplete");
      }
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

    font = std::make_unique<Font>(default_font_path(), 18.0f, 40.0f);
    gl.GenTextures(1, &atlas);
    gl.BindTexture(GL_TEXTURE_2D, atlas);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font->atlas_width(), font->atlas_height(), 0, GL_RED,
                  GL_UNSIGNED_BYTE, font->atlas().data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }

  ~Impl() {
    if (!active) return;
    ctx.make_current();
    for (GLuint p : {lit, line, glass, floor, floor_plain, shadow, blur, particle, hud}) gl.DeleteProgram(p);
    GLuint vaos[] = {vao_tri, vao_pts, vao_mask_pts, vao_hud, vao_empty};
    gl.DeleteVertexArrays(5, vaos);
    GLuint vbos[] = {vbo_tri, vbo_pts, vbo_hud};
    gl.DeleteBuffers(3, vbos);
    gl.DeleteFramebuffers(2, mask_fbo);
    gl.DeleteTextures(2, mask_tex);
    gl.DeleteTextures(1, &atlas);
    release_fbo();
  }

  void release_fbo() {
    for (GLuint* f : {&fbo, &ms_fbo})
      if (*f != 0) gl.DeleteFramebuffers(1, f);
    for (GLuint* r : {&rb_color, &rb_depth, &ms_color, &ms_depth})
      if (*r != 0) gl.DeleteRenderbuffers(1, r);
    fbo = rb_color = rb_depth = ms_fbo = ms_color = ms_depth = 0;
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

  GLint loc(GLuint p, const char* n) const { return gl.GetUniformLocation(p, n); }

  void draw(const Scene& scene, int w, int h);
};

void Renderer::Impl::draw(const Scene& scene, int w, int h) {
  if (w < 1 || h < 1) throw RenderError("renderer: picture size must be positive");
  const auto t0 = Clock::now();
  const std::size_t nv = scene.vessels.size();

  const Eigen::Vector3d eye_d = scene.camera.eye;
  // One pixel's width in world units at p (for the ribbons' antialiased edges): the view
  // depth of p times the frustum's height per unit depth, 2 tan(fov / 2), over h pixels.
  const Eigen::Vector3d forward = (scene.camera.target - scene.camera.eye).normalized();
  const double pixel_per_depth = 2.0 * std::tan(scene.camera.fov_y_deg * std::numbers::pi / 360.0) / h;
  const auto pixel_at = [&](const Eigen::Vector3d& p) {
    return std::max(0.0, forward.dot(p - eye_d)) * pixel_per_depth;
  };
  // ---- CPU: everything in world coordinates, one buffer, a range per draw.
  Triangles& all = all_;
  Triangles& part = part_;
  all.clear();
  part.clear();
  std::vector<Range> walls(nv), bodies(nv), caps(nv), cuts(nv), rims(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& v = scene.vessels[i];
    if (!v.shape) continue;
    part.clear();
    add_posed_mesh(v.shape->outer_mesh(), v.pose, part);
    walls[i] = append(all, part);
    // The rim: a thin tube along the mouth polygon, so the opening reads at any angle.
    part.clear();
    const auto rim = posed_points(v.shape->rim(), v.pose);
    // (Radii of the round ribbons: as wide on screen as the square tubes they replaced,
    // which looked up to 2 sqrt 2 r wide.)
    const double rim_r = std::clamp(v.shape->radius() * 0.022, 0.09, 0.6);
    for (std::size_t k = 0; k < rim.size(); ++k) add_ribbon(rim[k], rim[(k + 1) % rim.size()], rim_r, eye_d, pixel_at, part);
    rims[i] = append(all, part);
    if (v.volume > 0) {
      Triangles body, cap;
      const double y = v.pose.position.y() + v.level;
      add_clipped_below(v.shape->cavity_mesh(), v.pose, y, body, cap);
      bodies[i] = append(all, body);
      if (!v.submerged) caps[i] = append(all, cap);
      // Footprints of the vessels dipped into this liquid, cut out of its surface.
      part.clear();
      for (int j : v.dipped) {
        if (j < 0 || static_cast<std::size_t>(j) >= nv || !scene.vessels[j].shape) continue;
        const auto& d = scene.vessels[j];
        add_section(slice_world(d.shape->outer_mesh(), d.pose, y), y, part);
      }
      cuts[i] = append(all, part);
    }
  }
  part.clear();
  for (const auto& t : scene.taps) {
    const Eigen::Vector3d dir = t.direction.norm() > 0 ? t.direction.normalized() : Eigen::Vector3d(0, -1, 0);
    add_tube(t.position - dir * std::max(3.0, 2.0 * t.radius), t.position, t.radius, part);
  }
  const Range taps = append(all, part);

  // Marks: rings on the cavity wall at their height, labels beside the ring's rightmost point.
  const Eigen::Vector3f eye = scene.camera.eye.cast<float>();
  const Eigen::Matrix4f view = look_at(eye, scene.camera.target.cast<float>());
  const float fov = static_cast<float>(scene.camera.fov_y_deg * std::numbers::pi / 180.0);
  const Eigen::Matrix4f proj = perspective(fov, static_cast<float>(w) / h, 0.5f, 2000.0f);
  const Eigen::Matrix4f vp = proj * view;
  std::vector<ScreenLabel> labels;
  part.clear();
  for (const auto& m : scene.marks) {
    if (m.vessel < 0 || static_cast<std::size_t>(m.vessel) >= nv || !scene.vessels[m.vessel].shape) continue;
    const auto& v = scene.vessels[m.vessel];
    const auto segs = slice_vessel(v.shape->cavity_mesh(), v.pose, m.height);
    const double mr = std::clamp(v.shape->radius() * 0.018, 0.12, 0.45);
    float best_x = -1e30f, best_y = 0;
    for (const auto& s : segs) {
      add_ribbon(s[0], s[1], mr, eye_d, pixel_at, part);
      for (const auto& p : s) {
        const Eigen::Vector4f c = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
        if (!(c.w() > 0)) continue;
        const float sx = (c.x() / c.w() * 0.5f + 0.5f) * w;
        const float sy = (0.5f - c.y() / c.w() * 0.5f) * h;
        if (sx > best_x) {
          best_x = sx;
          best_y = sy;
        }
      }
    }
    if (!segs.empty() && !m.label.empty()) labels.push_back({best_x, best_y, m.label});
  }
  const Range marks = append(all, part);

  // The shadows' rectangle on the floor, from every caster: vessel walls, taps, droplets.
  Eigen::Vector3f light = scene.light_direction.cast<float>();
  if (!(light.y() < -0.05f)) light = Eigen::Vector3f(-0.25f, -1.0f, -0.2f);
  light.normalize();
  const float fcx = static_cast<float>(scene.floor.centre.x());
  const float fcz = static_cast<float>(scene.floor.centre.y());
  const float fhalf = static_cast<float>(scene.floor.half_size);
  const float fy = static_cast<float>(scene.floor.y);
  const float texel_cm = 2.0f * fhalf / kMask;
  // A droplet's shadow in the mask: its diameter, but at least kDropShadowTexels. A real
  // droplet's shadow (0.6 cm at N = 10) is washed out by the penumbra blur, and a stream of
  // a few dozen droplets in flight then casts nothing a trainee can see; 4 texels (1.4 cm)
  // keep about half their peak after the blur (erf(1 / sqrt 2)^2 = 0.47 for sigma 2), and
  // droplets a few per cm apart along the stream's shadow merge into one streak.
  const float drop_px = std::max(kDropShadowTexels, 2.0f * static_cast<float>(scene.particle_radius) / texel_cm);
  ShadowBounds bounds(light, scene.floor);
  for (std::size_t i = 0; i < nv; ++i)
    for (GLint k = walls[i].first; k < walls[i].first + walls[i].count; ++k) bounds.add(all[k].px, all[k].py, all[k].pz);
  for (GLint k = taps.first; k < taps.first + taps.count; ++k) bounds.add(all[k].px, all[k].py, all[k].pz);
  for (const auto& p : scene.particles) bounds.add(p.x(), p.y(), p.z());
  // The blur reaches 3.3 texels each way plus one of bilinear filtering; a droplet's point
  // sprite half its size; one texel more for rounding to texel edges.
  FloorRect shade = bounds.rect(texel_cm * (5.3f + 0.5f * drop_px));
  int sx0 = 0, sz0 = 0, sx1 = 0, sz1 = 0;  // the same rectangle in mask texels
  if (!shade.empty()) {
    const float x_min = fcx - fhalf, z_min = fcz - fhalf;
    sx0 = std::clamp(static_cast<int>(std::floor((shade.x0 - x_min) / texel_cm)), 0, kMask);
    sz0 = std::clamp(static_cast<int>(std::floor((shade.z0 - z_min) / texel_cm)), 0, kMask);
    sx1 = std::clamp(static_cast<int>(std::ceil((shade.x1 - x_min) / texel_cm)), 0, kMask);
    sz1 = std::clamp(static_cast<int>(std::ceil((shade.z1 - z_min) / texel_cm)), 0, kMask);
    shade = {x_min + sx0 * texel_cm, z_min + sz0 * texel_cm, x_min + sx1 * texel_cm, z_min + sz1 * texel_cm};
  }

  // The floor square as a 3 x 3 grid of cells around the shadows' rectangle (the grid
  // shares all its edges, so no T-junction can leave a crack): the middle cell is drawn
  // with the shadow mask, the eight others without.
  part.clear();
  Range floor_shaded, floor_bare;
  {
    const double hs = scene.floor.half_size;
    const double cx = scene.floor.centre.x(), cz = scene.floor.centre.y();
    const bool any = !shade.empty();
    const double xs[4] = {cx - hs, any ? shade.x0 : cx, any ? shade.x1 : cx, cx + hs};
    const double zs[4] = {cz - hs, any ? shade.z0 : cz, any ? shade.z1 : cz, cz + hs};
    auto P = [&](double x, double z) {
      return Vertex{static_cast<float>(x), fy, static_cast<float>(z), 0, 1, 0};
    };
    auto cell = [&](int i, int j) {
      if (!(xs[i] < xs[i + 1] && zs[j] < zs[j + 1])) return;
      part.insert(part.end(), {P(xs[i], zs[j]), P(xs[i], zs[j + 1]), P(xs[i + 1], zs[j + 1]),
                               P(xs[i], zs[j]), P(xs[i + 1], zs[j + 1]), P(xs[i + 1], zs[j])});
    };
    cell(1, 1);
    floor_shaded = append(all, part);
    part.clear();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != 1 || j != 1) cell(i, j);
    floor_bare = append(all, part);
  }

  std::vector<float>& pts = pts_;
  pts.clear();
  pts.reserve(scene.particles.size() * 4);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto& p = scene.particles[i];
    pts.insert(pts.end(), {p.x(), p.y(), p.z(),
                           static_cast<float>(i < scene.kinds.size() ? scene.kinds[i] : 0)});
  }
  const GLsizei npts = static_cast<GLsizei>(scene.particles.size());

  std::vector<Vertex2D>& hud2d = hud_;
  hud2d.clear();
  build_hud(scene, w, h, *font, labels, hud2d);
  stats.geometry_ms = ms_since(t0);

  // ---- GPU.
  const auto t1 = Clock::now();
  ctx.make_current();
  ensure_fbo(w, h);
  upload(vbo_tri, cap_tri, all.data(), all.size() * sizeof(Vertex));
  upload(vbo_pts, cap_pts, pts.data(), pts.size() * sizeof(float));
  upload(vbo_hud, cap_hud, hud2d.data(), hud2d.size() * sizeof(Vertex2D));

  const Eigen::Vector3f to_light = -light;

  // 1. Shadow mask: every caster projected along the light onto the floor square. Both
  // masks are cleared (cheap), the blur is limited to the shadows' rectangle.
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_STENCIL_TEST);
  gl.ClearColor(0, 0, 0, 0);
  for (GLuint m : {mask_fbo[1], mask_fbo[0]}) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, m);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
  if (!shade.empty()) {
    gl.Viewport(0, 0, kMask, kMask);
    gl.UseProgram(shadow);
    gl.Uniform3f(loc(shadow, "u_light"), light.x(), light.y(), light.z());
    gl.Uniform1f(loc(shadow, "u_floor_y"), fy);
    gl.Uniform2f(loc(shadow, "u_centre"), fcx, fcz);
    gl.Uniform1f(loc(shadow, "u_half"), fhalf);
    gl.Uniform2f(loc(shadow, "u_occlusion"), 1.0f, 0.0f);
    gl.BindVertexArray(vao_tri);
    for (std::size_t i = 0; i < nv; ++i) gl.DrawArrays(GL_TRIANGLES, walls[i].first, walls[i].count);
    gl.DrawArrays(GL_TRIANGLES, taps.first, taps.count);
    if (npts > 0) {
      // Droplets add up in the green channel, so a dense stream casts a darker shadow.
      gl.Enable(GL_BLEND);
      gl.BlendFunc(GL_ONE, GL_ONE);
      gl.Enable(GL_PROGRAM_POINT_SIZE);
      gl.Uniform1f(loc(shadow, "u_point_size"), drop_px);
      gl.Uniform2f(loc(shadow, "u_occlusion"), 0.0f, 1.0f);
      // A texel of the mask saturates at one droplet, so beyond a few thousand droplets more
      // of them only cost time (llvmpipe's per-point work): every k-th droplet is drawn, k
      // chosen to keep at most kMaskDroplets. A stream that dense covers its streak many
      // times over with them; a sparse one (k = 1) is drawn whole.
      const GLsizei k = (npts + kMaskDroplets - 1) / kMaskDroplets;
      gl.BindVertexArray(vao_mask_pts);
      gl.BindBuffer(GL_ARRAY_BUFFER, vbo_pts);
      gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(k * 4 * sizeof(float)), nullptr);
      gl.DrawArrays(GL_POINTS, 0, (npts + k - 1) / k);
      gl.Disable(GL_BLEND);
    }
    // 2. Blur: horizontal into mask 1, vertical back into mask 0 (soft edges, a penumbra),
    // inside the shadows' rectangle only.
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(sx0, sz0, sx1 - sx0, sz1 - sz0);
    gl.UseProgram(blur);
    gl.BindVertexArray(vao_empty);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.Uniform1i(loc(blur, "u_src"), 0);
    for (int pass = 0; pass < 2; ++pass) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, mask_fbo[1 - pass]);
      gl.BindTexture(GL_TEXTURE_2D, mask_tex[pass]);
      gl.Uniform2f(loc(blur, "u_step"), pass == 0 ? 1.0f / kMask : 0.0f, pass == 0 ? 0.0f : 1.0f / kMask);
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl.Disable(GL_SCISSOR_TEST);
  }

  // 3. The frame.
  gl.BindFramebuffer(GL_FRAMEBUFFER, ms_fbo != 0 ? ms_fbo : fbo);
  gl.Viewport(0, 0, w, h);
  gl.ClearColor(0.17f, 0.19f, 0.23f, 1.0f);
  gl.ClearStencil(0);
  gl.DepthMask(GL_TRUE);
  gl.StencilMask(0xff);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);

  gl.UseProgram(lit);
  gl.UniformMatrix4fv(loc(lit, "u_viewproj"), 1, GL_FALSE, vp.data());
  gl.Uniform3f(loc(lit, "u_to_light"), to_light.x(), to_light.y(), to_light.z());
  gl.Uniform3f(loc(lit, "u_eye"), eye.x(), eye.y(), eye.z());
  const GLint u_color = loc(lit, "u_color"), u_spec = loc(lit, "u_specular"),
              u_ambient = loc(lit, "u_ambient");
  auto colour = [&](float r, float g, float b, float a, float spec, float ambient = 0.38f) {
    gl.Uniform4f(u_color, r, g, b, a);
    gl.Uniform1f(u_spec, spec);
    gl.Uniform1f(u_ambient, ambient);
  };
  gl.BindVertexArray(vao_tri);
  colour(0.55f, 0.56f, 0.6f, 1, 0.3f);
  gl.DrawArrays(GL_TRIANGLES, taps.first, taps.count);

  for (std::size_t i = 0; i < nv; ++i) {
    const auto& v = scene.vessels[i];
    if (!(v.volume > 0)) continue;
    const Rgb c = liquid_colour(v, scene.kind_colours);
    // Liquid glows a little (high ambient) so its sides read through the glass.
    colour(c.r * 0.9f, c.g * 0.9f, c.b * 0.9f, 1, 0.15f, 0.62f);
    gl.DrawArrays(GL_TRIANGLES, bodies[i].first, bodies[i].count);
    if (caps[i].count == 0) continue;
    if (cuts[i].count > 0) {
      // Stencil the dipped vessels' footprints, then draw the surface where they are not.
      gl.Clear(GL_STENCIL_BUFFER_BIT);
      gl.Enable(GL_STENCIL_TEST);
      gl.StencilFunc(GL_ALWAYS, 1, 0xff);
      gl.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      gl.DepthMask(GL_FALSE);
      gl.Disable(GL_DEPTH_TEST);
      gl.DrawArrays(GL_TRIANGLES, cuts[i].first, cuts[i].count);
      gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl.DepthMask(GL_TRUE);
      gl.Enable(GL_DEPTH_TEST);
      gl.StencilFunc(GL_NOTEQUAL, 1, 0xff);
      gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    colour(std::min(1.0f, c.r * 1.05f + 0.05f), std::min(1.0f, c.g * 1.05f + 0.05f),
           std::min(1.0f, c.b * 1.05f + 0.05f), 1, 0.6f, 0.55f);
    gl.DrawArrays(GL_TRIANGLES, caps[i].first, caps[i].count);
    gl.Disable(GL_STENCIL_TEST);
  }

  if (npts > 0) {
    gl.UseProgram(particle);
    gl.UniformMatrix4fv(loc(particle, "u_viewproj"), 1, GL_FALSE, vp.data());
    gl.Uniform1f(loc(particle, "u_radius_px"),
                 static_cast<float>(scene.particle_radius) * proj(1, 1) * 0.5f * h);
    float kinds[kMaxKinds * 3];
    for (int k = 0; k < kMaxKinds; ++k) {
      const Rgb c = k < static_cast<int>(scene.kind_colours.size()) ? scene.kind_colours[k]
                                                                     : Rgb{0.6f, 0.6f, 0.6f};
      kinds[3 * k] = c.r;
      kinds[3 * k + 1] = c.g;
      kinds[3 * k + 2] = c.b;
    }
    // glUniform3fv is not in our table; set the array element by element.
    for (int k = 0; k < kMaxKinds; ++k) gl.Uniform3f(kind_loc[k], kinds[3 * k], kinds[3 * k + 1], kinds[3 * k + 2]);
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    gl.BindVertexArray(vao_pts);
    gl.DrawArrays(GL_POINTS, 0, npts);
  }

  // The floor after the opaque things, so that where they cover it the depth test rejects
  // its pixels before shading (llvmpipe tests depth early for shaders without discard).
  gl.BindVertexArray(vao_tri);
  for (GLuint prog : {floor, floor_plain}) {
    gl.UseProgram(prog);
    gl.UniformMatrix4fv(loc(prog, "u_viewproj"), 1, GL_FALSE, vp.data());
    gl.Uniform2f(loc(prog, "u_centre"), fcx, fcz);
    gl.Uniform1f(loc(prog, "u_half"), fhalf);
    if (prog == floor) {
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, mask_tex[0]);
      gl.Uniform1i(loc(prog, "u_mask"), 0);
      gl.Uniform1f(loc(prog, "u_strength"), kShadowStrength);
      gl.Uniform1f(loc(prog, "u_stream_gain"), kStreamShadowGain);
    }
    const Range r = prog == floor ? floor_shaded : floor_bare;
    gl.DrawArrays(GL_TRIANGLES, r.first, r.count);
  }
  // Rims (after the floor, so their antialiased edges blend over what is behind them).
  gl.UseProgram(line);
  gl.UniformMatrix4fv(loc(line, "u_viewproj"), 1, GL_FALSE, vp.data());
  gl.Uniform3f(loc(line, "u_to_light"), to_light.x(), to_light.y(), to_light.z());
  gl.Uniform3f(loc(line, "u_eye"), eye.x(), eye.y(), eye.z());
  const GLint l_color = loc(line, "u_color"), l_spec = loc(line, "u_specular"),
              l_ambient = loc(line, "u_ambient");
  auto line_colour = [&](float r, float g, float b, float spec, float ambient) {
    gl.Uniform4f(l_color, r, g, b, 1);
    gl.Uniform1f(l_spec, spec);
    gl.Uniform1f(l_ambient, ambient);
  };
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (std::size_t i = 0; i < nv; ++i) {
    if (scene.vessels[i].held) line_colour(1.0f, 0.82f, 0.35f, 0.4f, 0.38f);
    else line_colour(0.92f, 0.93f, 0.96f, 0.4f, 0.38f);
    gl.DrawArrays(GL_TRIANGLES, rims[i].first, rims[i].count);
  }
  gl.Disable(GL_BLEND);

  // 4. Glass walls: translucent, no depth writes, back faces first then front faces, so the
  // far wall is seen through the near one and the liquid shows through both.
  gl.UseProgram(glass);
  gl.UniformMatrix4fv(loc(glass, "u_viewproj"), 1, GL_FALSE, vp.data());
  gl.Uniform3f(loc(glass, "u_to_light"), to_light.x(), to_light.y(), to_light.z());
  gl.Uniform3f(loc(glass, "u_eye"), eye.x(), eye.y(), eye.z());
  const GLint g_color = loc(glass, "u_color"), g_facing = loc(glass, "u_facing");
  gl.BindVertexArray(vao_tri);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.DepthMask(GL_FALSE);
  gl.Enable(GL_CULL_FACE);
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    gl.CullFace(face);
    gl.Uniform1f(g_facing, face == GL_FRONT ? -1.0f : 1.0f);
    for (std::size_t i = 0; i < nv; ++i) {
      if (scene.vessels[i].held) gl.Uniform4f(g_color, 0.95f, 0.9f, 0.8f, 0.14f);
      else gl.Uniform4f(g_color, 0.82f, 0.88f, 0.95f, 0.12f);
      gl.DrawArrays(GL_TRIANGLES, walls[i].first, walls[i].count);
    }
  }
  gl.Disable(GL_CULL_FACE);
  gl.DepthMask(GL_TRUE);
  // Marks after the glass (which writes no depth), so the glass does not dim them; blended
  // (still on from the glass, and for the HUD after them), for their antialiased edges.
  gl.UseProgram(line);
  line_colour(0.85f, 0.12f, 0.08f, 0.2f, 0.6f);
  gl.DrawArrays(GL_TRIANGLES, marks.first, marks.count);

  // 5. HUD.
  gl.Disable(GL_DEPTH_TEST);
  gl.UseProgram(hud);
  gl.Uniform2f(loc(hud, "u_size"), static_cast<float>(w), static_cast<float>(h));
  gl.BindTexture(GL_TEXTURE_2D, atlas);
  gl.Uniform1i(loc(hud, "u_atlas"), 0);
  gl.BindVertexArray(vao_hud);
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(hud2d.size()));
  gl.Disable(GL_BLEND);
  gl.BindVertexArray(0);
  if (ms_fbo != 0) {
    // Resolve: each pixel becomes the mean of its samples.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  }
  gl.Finish();
  stats.gpu_ms = ms_since(t1);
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

const DrawStats& Renderer::stats() const { return impl_->stats; }

}  // namespace pourlab::render
