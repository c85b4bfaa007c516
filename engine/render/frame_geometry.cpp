// The CPU half of a frame (frame_geometry.hpp).
#include "render/frame_geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pourlab::render {

namespace {

Range append(Triangles& all, const Triangles& part) {
  Range r{static_cast<int>(all.size()), static_cast<int>(part.size())};
  all.insert(all.end(), part.begin(), part.end());
  return r;
}

/// The part of the floor square that shadows can darken: every caster point p above the
/// floor moved along the light to it (shadow_on_floor), grown by a margin and cut to the
/// square. Outside it the mask is zero, so neither the blur nor the floor's texture read
/// is needed there.
class ShadowBounds {
 public:
  ShadowBounds(const Eigen::Vector3f& light, const Floor& f) : light_(light), floor_(f) {}
  void add(float x, float y, float z) {
    if (y - static_cast<float>(floor_.y) < 0) return;
    const Eigen::Vector2f q = shadow_on_floor({x, y, z}, light_, static_cast<float>(floor_.y));
    r_.x0 = std::min(r_.x0, q.x());
    r_.x1 = std::max(r_.x1, q.x());
    r_.z0 = std::min(r_.z0, q.y());
    r_.z1 = std::max(r_.z1, q.y());
  }
  void add(const Triangles& all, Range r) {
    for (int k = r.first; k < r.first + r.count; ++k) add(all[k].px, all[k].py, all[k].pz);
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

// Walls, rims, liquid bodies, surfaces and the dipped vessels' footprints of every vessel.
void add_vessels(const Scene& scene, const Eigen::Vector3d& eye,
                 const std::function<double(const Eigen::Vector3d&)>& pixel_at, Triangles& part,
                 FrameGeometry& f) {
  const std::size_t nv = scene.vessels.size();
  f.vessels.assign(nv, VesselGeometry{});
  for (std::size_t i = 0; i < nv; ++i) {
    const auto& v = scene.vessels[i];
    VesselGeometry& g = f.vessels[i];
    g.held = v.held;
    if (!v.shape) continue;
    part.clear();
    add_posed_mesh(v.shape->outer_mesh(), v.pose, part);
    g.wall = append(f.triangles, part);
    // The rim: a thin tube along the mouth polygon, so the opening reads at any angle.
    part.clear();
    const auto rim = posed_points(v.shape->rim(), v.pose);
    // (Radii of the round ribbons: as wide on screen as the square tubes they replaced,
    // which looked up to 2 sqrt 2 r wide.)
    const double rim_r = std::clamp(v.shape->radius() * 0.022, 0.09, 0.6);
    for (std::size_t k = 0; k < rim.size(); ++k) add_ribbon(rim[k], rim[(k + 1) % rim.size()], rim_r, eye, pixel_at, part);
    g.rim = append(f.triangles, part);
    if (!(v.volume > 0)) continue;
    const Rgb c = liquid_colour(v, scene.kind_colours);
    g.colour = c;
    // Liquid glows a little (a high ambient, in the liquid pass) so its sides read through
    // the glass; its surface is a little lighter than its body.
    g.body_colour = {c.r * 0.9f, c.g * 0.9f, c.b * 0.9f};
    g.cap_colour = {std::min(1.0f, c.r * 1.05f + 0.05f), std::min(1.0f, c.g * 1.05f + 0.05f),
                    std::min(1.0f, c.b * 1.05f + 0.05f)};
    Triangles body, cap;
    const double y = v.pose.position.y() + v.level;
    if (v.surface_normal == Eigen::Vector3d::UnitY())
      add_clipped_below(v.shape->cavity_mesh(), v.pose, y, body, cap);
    else
      add_clipped_below_plane(v.shape->cavity_mesh(), v.pose, v.pose.position + Eigen::Vector3d(0, v.level, 0),
                              v.surface_normal.normalized(), body, cap);
    g.body = append(f.triangles, body);
    g.bottom_y = static_cast<float>(y);
    for (const Vertex& b : body) g.bottom_y = std::min(g.bottom_y, b.py);
    if (!v.submerged) g.cap = append(f.triangles, cap);
    // Footprints of the vessels dipped into this liquid, cut out of its surface.
    part.clear();
    for (int j : v.dipped) {
      if (j < 0 || static_cast<std::size_t>(j) >= nv || !scene.vessels[j].shape) continue;
      const auto& d = scene.vessels[j];
      add_section(slice_world(d.shape->outer_mesh(), d.pose, y), y, part);
    }
    g.cut = append(f.triangles, part);
  }
}

// The rightmost on the screen of the points seen (window pixels, in front of the eye only):
// where a ring's label goes (marks, places, graduations' numbers).
struct Rightmost {
  float x = -1e30f, y = 0;
  bool found() const { return x > -1e29f; }
  void see(const FrameGeometry& f, const Eigen::Vector3d& p) {
    const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                                  static_cast<float>(p.z()), 1.0f);
    if (!(c.w() > 0)) return;
    const float sx = (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(f.width);
    if (sx > x) {
      x = sx;
      y = (0.5f - c.y() / c.w() * 0.5f) * static_cast<float>(f.height);
    }
  }
};

// The width of a mark's ring on vessel of bounding radius `radius` (cm).
double mark_ribbon_width(double radius) { return std::clamp(radius * 0.018, 0.12, 0.45); }

// Marks: rings on the cavity wall at their height, labels beside the ring's rightmost point.
void add_marks(const Scene& scene, const Eigen::Vector3d& eye,
               const std::function<double(const Eigen::Vector3d&)>& pixel_at, Triangles& part,
               FrameGeometry& f) {
  const int w = f.width, h = f.height;
  part.clear();
  for (const auto& m : scene.marks) {
    if (m.vessel < 0 || static_cast<std::size_t>(m.vessel) >= scene.vessels.size() ||
        !scene.vessels[m.vessel].shape)
      continue;
    const auto& v = scene.vessels[m.vessel];
    const auto segs = slice_vessel(v.shape->cavity_mesh(), v.pose, m.height);
    const double mr = mark_ribbon_width(v.shape->radius());
    Rightmost label;
    for (const auto& s : segs) {
      add_ribbon(s[0], s[1], mr, eye, pixel_at, part);
      for (const auto& p : s) label.see(f, p);
    }
    if (!segs.empty() && !m.label.empty()) f.labels.push_back({label.x, label.y, m.label});
  }
  // Places: a ring lying on the floor or counter, drawn and labelled like a mark. The tube
  // rests on the surface (lifted by its own radius), so the counter does not cut it.
  for (const auto& pl : scene.places) {
    if (!(pl.radius > 0) || !pl.position.allFinite()) continue;
    const double tube = std::clamp(pl.radius * 0.03, 0.15, 0.6);
    constexpr int kSegments = 64;
    Rightmost label;
    Eigen::Vector3d prev;
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2 * std::numbers::pi * i / kSegments;
      const Eigen::Vector3d p = pl.position + Eigen::Vector3d(pl.radius * std::cos(a), tube + 0.05, pl.radius * std::sin(a));
      if (i > 0) add_ribbon(prev, p, tube, eye, pixel_at, part);
      prev = p;
      label.see(f, p);
    }
    if (!pl.label.empty() && label.found()) f.labels.push_back({label.x, label.y, pl.label});
  }
  f.marks = append(f.triangles, part);
  // The next tap's cue at its mouth on the screen (in front of the eye only).
  const TapCue& cue = scene.tap_cue;
  if (cue.tap >= 0 && static_cast<std::size_t>(cue.tap) < scene.taps.size()) {
    const Eigen::Vector3d& p = scene.taps[cue.tap].position;
    const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                                                  static_cast<float>(p.z()), 1.0f);
    if (c.w() > 0) {
      ScreenLabel l{(c.x() / c.w() * 0.5f + 0.5f) * w, (0.5f - c.y() / c.w() * 0.5f) * h, cue.label};
      l.cue = true;
      l.phase = static_cast<float>(cue.phase);
      f.labels.push_back(std::move(l));
    }
  }
}

// Graduations: on each vessel's front (+z in its own frame, within kArc of it) a tick of the
// cavity's ring at each height, labelled ones longer with their number beside the tick's
// right end.
void add_graduations(const Scene& scene, const Eigen::Vector3d& eye,
                     const std::function<double(const Eigen::Vector3d&)>& pixel_at, Triangles& part,
                     FrameGeometry& f) {
  part.clear();
  for (const auto& g : scene.graduations) {
    if (g.vessel < 0 || static_cast<std::size_t>(g.vessel) >= scene.vessels.size() || !scene.vessels[g.vessel].shape)
      continue;
    const auto& v = scene.vessels[g.vessel];
    const geometry::Mat3 r = geometry::rotation(v.pose.orientation);
    const double tr = std::clamp(v.shape->radius() * 0.01, 0.06, 0.25);
    // A tick that a mark's ring overlaps draws no ribbon (its number stays): the two lie on
    // the same wall at the same depth and fought there, speckles across the ring.
    const double mr = mark_ribbon_width(v.shape->radius());
    const auto under_a_mark = [&](double height) {
      for (const auto& m : scene.marks)
        if (m.vessel == g.vessel && std::abs(m.height - height) < mr + tr) return true;
      return false;
    };
    for (std::size_t i = 0; i < g.heights.size(); ++i) {
      const bool ribbon = !under_a_mark(g.heights[i]);
      const bool major = i < g.labels.size() && !g.labels[i].empty();
      // Half the arc's angle as its sine: about 17 degrees for a labelled tick, 9 for a minor.
      const double arc = major ? 0.3 : 0.15;
      Rightmost label;
      for (const auto& s : slice_vessel(v.shape->cavity_mesh(), v.pose, g.heights[i])) {
        const Eigen::Vector3d m = r.transpose() * (0.5 * (s[0] + s[1]) - v.pose.position);
        const double around = std::hypot(m.x(), m.z());
        if (!(m.z() > 0 && std::abs(m.x()) < arc * around)) continue;
        if (ribbon) add_ribbon(s[0], s[1], tr, eye, pixel_at, part);
        for (const auto& p : s) label.see(f, p);
      }
      if (major && label.found()) f.labels.push_back({label.x, label.y, g.labels[i], true});
    }
  }
  f.graduations = append(f.triangles, part);
}

// Each vessel's wall projected to the screen: the box of its vertices in front of the eye.
void find_vessel_boxes(FrameGeometry& f) {
  f.vessel_boxes.assign(f.vessels.size(), ScreenBox{});
  for (std::size_t i = 0; i < f.vessels.size(); ++i) {
    const Range r = f.vessels[i].wall;
    ScreenBox b{1e30f, 1e30f, -1e30f, -1e30f};
    for (int k = r.first; k < r.first + r.count; ++k) {
      const auto& t = f.triangles[static_cast<std::size_t>(k)];
      const Eigen::Vector4f c = f.view_projection * Eigen::Vector4f(t.px, t.py, t.pz, 1.0f);
      if (!(c.w() > 0)) continue;
      const float sx = (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(f.width);
      const float sy = (0.5f - c.y() / c.w() * 0.5f) * static_cast<float>(f.height);
      b = {std::min(b.x0, sx), std::min(b.y0, sy), std::max(b.x1, sx), std::max(b.y1, sy)};
    }
    if (!b.empty()) f.vessel_boxes[i] = b;
  }
}

// The shadows' rectangle on the floor, from every caster: vessel walls, taps, droplets.
void find_shadow(const Scene& scene, FrameGeometry& f) {
  ShadowGeometry& s = f.shadow;
  s.light = light_direction(scene);
  s.centre_x = static_cast<float>(scene.floor.centre.x());
  s.centre_z = static_cast<float>(scene.floor.centre.y());
  s.half = static_cast<float>(scene.floor.half_size);
  s.floor_y = static_cast<float>(scene.floor.y);
  s.texel_cm = 2.0f * s.half / kShadowMaskTexels;
  // A droplet's shadow in the mask: its diameter, but at least kDropShadowTexels. A real
  // droplet's shadow (0.6 cm at N = 10) is washed out by the penumbra blur, and a stream of
  // a few dozen droplets in flight then casts nothing a trainee can see; 4 texels (1.4 cm)
  // keep about half their peak after the blur (erf(1 / sqrt 2)^2 = 0.47 for sigma 2), and
  // droplets a few per cm apart along the stream's shadow merge into one streak.
  s.droplet_texels = std::max(kDropShadowTexels, 2.0f * static_cast<float>(scene.particle_radius) / s.texel_cm);
  s.droplet_stride = (f.particle_count + kMaskDroplets - 1) / kMaskDroplets;
  s.droplets = s.droplet_stride > 0 ? (f.particle_count + s.droplet_stride - 1) / s.droplet_stride : 0;
  if (s.droplet_stride < 1) s.droplet_stride = 1;

  ShadowBounds bounds(s.light, scene.floor);
  for (const auto& v : f.vessels) bounds.add(f.triangles, v.wall);
  bounds.add(f.triangles, f.taps);
  for (const auto& p : scene.particles) bounds.add(p.x(), p.y(), p.z());
  // The blur reaches 3.3 texels each way plus one of bilinear filtering; a droplet's point
  // sprite half its size; one texel more for rounding to texel edges.
  s.rect = bounds.rect(s.texel_cm * (5.3f + 0.5f * s.droplet_texels));
  s.x0 = s.z0 = s.x1 = s.z1 = 0;
  if (s.rect.empty()) return;
  const float x_min = s.centre_x - s.half, z_min = s.centre_z - s.half;
  const float t = s.texel_cm;
  s.x0 = std::clamp(static_cast<int>(std::floor((s.rect.x0 - x_min) / t)), 0, kShadowMaskTexels);
  s.z0 = std::clamp(static_cast<int>(std::floor((s.rect.z0 - z_min) / t)), 0, kShadowMaskTexels);
  s.x1 = std::clamp(static_cast<int>(std::ceil((s.rect.x1 - x_min) / t)), 0, kShadowMaskTexels);
  s.z1 = std::clamp(static_cast<int>(std::ceil((s.rect.z1 - z_min) / t)), 0, kShadowMaskTexels);
  s.rect = {x_min + s.x0 * t, z_min + s.z0 * t, x_min + s.x1 * t, z_min + s.z1 * t};
}

// The set's boxes, part by part, and its sink for the floor program.
void add_set(const Scene& scene, Triangles& part, FrameGeometry& f) {
  f.set = scene.set.kind;
  part.clear();
  std::array<int, kSetParts> first{}, count{};
  add_set_boxes(scene.set, scene.floor.y, part, first, count);
  const int base = static_cast<int>(f.triangles.size());
  for (int k = 0; k < kSetParts; ++k) f.set_parts[static_cast<std::size_t>(k)] = {base + first[k], count[k]};
  append(f.triangles, part);
  const Sink& k = scene.set.sink;
  f.sink = f.set == SetKind::none || k.empty()
               ? std::array<float, 4>{0, 0, 0, 0}
               : std::array<float, 4>{static_cast<float>(k.x0), static_cast<float>(k.z0),
                                      static_cast<float>(k.x1), static_cast<float>(k.z1)};
}

// The floor square as a 3 x 3 grid of cells around the shadows' rectangle (the grid shares
// all its edges, so no T-junction can leave a crack). With a set the outer cells reach out
// to the counter's ends, back to its splashback and forward only to its front edge.
void add_floor(const Scene& scene, Triangles& part, FrameGeometry& f) {
  const FloorRect& shade = f.shadow.rect;
  const float fy = f.shadow.floor_y;
  const double hs = scene.floor.half_size;
  const double cx = scene.floor.centre.x(), cz = scene.floor.centre.y();
  const bool any = !shade.empty();
  double xs[4] = {cx - hs, any ? shade.x0 : cx, any ? shade.x1 : cx, cx + hs};
  double zs[4] = {cz - hs, any ? shade.z0 : cz, any ? shade.z1 : cz, cz + hs};
  if (scene.set.kind != SetKind::none) {
    const SetDraw& s = scene.set;
    xs[0] = std::min(xs[0], s.x0);
    xs[3] = std::max(xs[3], s.x1);
    zs[0] = std::min(zs[0], s.back_z);
    zs[3] = s.front_z;
    for (double& z : zs) z = std::min(z, s.front_z);
  }
  auto P = [&](double x, double z) {
    return Vertex{static_cast<float>(x), fy, static_cast<float>(z), 0, 1, 0};
  };
  auto cell = [&](int i, int j) {
    if (!(xs[i] < xs[i + 1] && zs[j] < zs[j + 1])) return;
    part.insert(part.end(), {P(xs[i], zs[j]), P(xs[i], zs[j + 1]), P(xs[i + 1], zs[j + 1]),
                             P(xs[i], zs[j]), P(xs[i + 1], zs[j + 1]), P(xs[i + 1], zs[j])});
  };
  part.clear();
  cell(1, 1);
  f.floor_shaded = append(f.triangles, part);
  part.clear();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != 1 || j != 1) cell(i, j);
  f.floor_bare = append(f.triangles, part);
}

void add_particles(const Scene& scene, FrameGeometry& f) {
  f.particles.clear();
  f.particles.reserve(scene.particles.size() * 4);
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto& p = scene.particles[i];
    f.particles.insert(f.particles.end(),
                       {p.x(), p.y(), p.z(), static_cast<float>(i < scene.kinds.size() ? scene.kinds[i] : 0)});
  }
  f.particle_count = static_cast<int>(scene.particles.size());
  // Sprite size: a sphere of radius r at clip depth w covers r * P11 * (height / 2) / w
  // pixels of radius, P11 = 1 / tan(fov / 2).
  f.particle_radius_px = static_cast<float>(scene.particle_radius) * f.projection(1, 1) * 0.5f * f.height;
  f.kind_table.resize(3 * kKindTableSize);
  for (int k = 0; k < kKindTableSize; ++k) {
    const Rgb c = k < static_cast<int>(scene.kind_colours.size()) ? scene.kind_colours[k] : kUnknownKindColour;
    f.kind_table[3 * k] = c.r;
    f.kind_table[3 * k + 1] = c.g;
    f.kind_table[3 * k + 2] = c.b;
  }
}

// The fluid look's splats seen through `view_projection` on a picture of width x height:
// their box on the screen (each particle's sprite, grown by two pixels for the composite's
// bilinear reads of the half-resolution targets) and the thinned set the thickness pass draws.
FluidGeometry fluid_geometry(const Scene& scene, int particle_count, const Eigen::Matrix4f& view_projection,
                             float p11, int width, int height) {
  FluidGeometry g;
  g.radius = static_cast<float>(scene.particle_radius) * kFluidSplatScale;
  g.radius_px = g.radius * p11 * 0.5f * height;
  g.thin_stride = std::max(1, (particle_count + kFluidThicknessSplats - 1) / kFluidThicknessSplats);
  g.thin_count = (particle_count + g.thin_stride - 1) / g.thin_stride;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const auto& p : scene.particles) {
    const Eigen::Vector4f c = view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
    if (!(c.w() > 0.5f)) continue;  // behind the near plane
    const float sx = (c.x() / c.w() * 0.5f + 0.5f) * static_cast<float>(width);
    const float sy = (c.y() / c.w() * 0.5f + 0.5f) * static_cast<float>(height);
    const float r = std::min(64.0f, g.radius_px / c.w()) + 4.0f;  // the sprite's cap, and a margin
    x0 = std::min(x0, sx - r);
    x1 = std::max(x1, sx + r);
    y0 = std::min(y0, sy - r);
    y1 = std::max(y1, sy + r);
  }
  if (!(x0 < x1)) return g;
  g.x0 = static_cast<int>(std::clamp(std::floor(x0), 0.0f, static_cast<float>(width)));
  g.x1 = static_cast<int>(std::clamp(std::ceil(x1), 0.0f, static_cast<float>(width)));
  g.y0 = static_cast<int>(std::clamp(std::floor(y0), 0.0f, static_cast<float>(height)));
  g.y1 = static_cast<int>(std::clamp(std::ceil(y1), 0.0f, static_cast<float>(height)));
  return g;
}

// The centre view's, and in stereo each eye's on its own picture (side by side: the left
// eye's half is w / 2 wide, the right eye's the rest, as the renderer draws them).
void find_fluid(const Scene& scene, FrameGeometry& f) {
  f.fluid = fluid_geometry(scene, f.particle_count, f.view_projection, f.projection(1, 1), f.width, f.height);
  if (f.stereo == StereoMode::off) return;
  const bool side_by_side = f.stereo == StereoMode::side_by_side;
  const int widths[2] = {side_by_side ? f.width / 2 : f.width, side_by_side ? f.width - f.width / 2 : f.width};
  for (std::size_t i = 0; i < 2; ++i) {
    const EyeCamera& e = f.eyes[i];
    f.eye_fluid[i] = fluid_geometry(scene, f.particle_count, e.projection * e.view, e.projection(1, 1),
                                    widths[i], f.height);
  }
}

}  // namespace

Eigen::Vector3f light_direction(const Scene& scene) {
  Eigen::Vector3f light = scene.light_direction.cast<float>();
  if (!(light.y() < -0.05f)) light = default_light_direction().cast<float>();
  return light.normalized();
}

Eigen::Vector2f shadow_on_floor(const Eigen::Vector3f& p, const Eigen::Vector3f& light, float floor_y) {
  const float above = p.y() - floor_y;
  return {p.x() - light.x() * above / light.y(), p.z() - light.z() * above / light.y()};
}

Rgb liquid_colour(const VesselDraw& v, const std::vector<Rgb>& kinds) { return mix_colour(v.mix, kinds); }

Rgb mix_colour(const std::vector<double>& mix, const std::vector<Rgb>& kinds) {
  // Mixes blend by proportion: sum_k p_k c_k / sum_k p_k.
  double r = 0, g = 0, b = 0, total = 0;
  for (std::size_t k = 0; k < mix.size() && k < kinds.size(); ++k) {
    const double p = std::max(0.0, mix[k]);
    r += p * kinds[k].r;
    g += p * kinds[k].g;
    b += p * kinds[k].b;
    total += p;
  }
  if (!(total > 0)) return kinds.empty() ? kDefaultLiquidColour : kinds[0];
  return {static_cast<float>(r / total), static_cast<float>(g / total),
          static_cast<float>(b / total)};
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

void build_frame_geometry(const Scene& scene, int w, int h, FrameGeometry& f) {
  if (w < 1 || h < 1) throw RenderError("renderer: picture size must be positive");
  f.width = w;
  f.height = h;
  f.triangles.clear();
  f.labels.clear();
  Triangles& part = f.scratch;

  Eigen::Vector3d eye_d = scene.camera.eye;
  // One pixel's width in world units at p (for the ribbons' antialiased edges): the view
  // depth of p times the frustum's height per unit depth, 2 tan(fov / 2), over h pixels.
  double pixel_per_depth = 2.0 * std::tan(scene.camera.fov_y_deg * std::numbers::pi / 360.0) / h;
  f.stereo = scene.stereo.mode;
  if (scene.stereo.active()) {
    // The centre eye (the head's midpoint) through the screen's rectangle (stereo_view.hpp);
    // the frustum's height per unit depth is then 2 / P11.
    const EyeCamera centre = eye_camera(scene.camera, scene.stereo, Eye::centre, 0.5f, 2000.0f);
    f.eye = centre.eye;
    f.view = centre.view;
    f.projection = centre.projection;
    eye_d = centre.eye.cast<double>();
    pixel_per_depth = 2.0 / (static_cast<double>(centre.projection(1, 1)) * h);
    f.eyes[0] = eye_camera(scene.camera, scene.stereo, Eye::left, 0.5f, 2000.0f);
    f.eyes[1] = eye_camera(scene.camera, scene.stereo, Eye::right, 0.5f, 2000.0f);
    if (f.stereo == StereoMode::off) f.eyes[0] = f.eyes[1] = centre;
  } else {
    f.eye = eye_d.cast<float>();
    f.view = look_at(f.eye, scene.camera.target.cast<float>());
    const float fov = static_cast<float>(scene.camera.fov_y_deg * std::numbers::pi / 180.0);
    f.projection = perspective(fov, static_cast<float>(w) / h, 0.5f, 2000.0f);
  }
  f.view_projection = f.projection * f.view;
  const Eigen::Vector3d forward = (scene.camera.target - scene.camera.eye).normalized();
  const std::function<double(const Eigen::Vector3d&)> pixel_at = [&](const Eigen::Vector3d& p) {
    return std::max(0.0, forward.dot(p - eye_d)) * pixel_per_depth;
  };

  add_vessels(scene, eye_d, pixel_at, part, f);
  find_vessel_boxes(f);
  // Flowing bodies (docs/flow.md): none in most scenes, which then draw exactly as before.
  f.bodies.assign(scene.bodies.size(), BodyGeometry{});
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    part.clear();
    add_body_surface(scene.bodies[i], part);
    f.bodies[i].surface = append(f.triangles, part);
    const Rgb c = mix_colour(scene.bodies[i].mix, scene.kind_colours);
    f.bodies[i].colour = {std::min(1.0f, c.r * 1.05f + 0.05f), std::min(1.0f, c.g * 1.05f + 0.05f),
                          std::min(1.0f, c.b * 1.05f + 0.05f)};
  }
  part.clear();
  for (const auto& t : scene.taps) {
    if (scene.set.kind != SetKind::none) {
      add_tap_body(t, scene.set, scene.floor.y, part);
      continue;
    }
    const Eigen::Vector3d dir = t.direction.norm() > 0 ? t.direction.normalized() : Eigen::Vector3d(0, -1, 0);
    add_tube(t.position - dir * std::max(3.0, 2.0 * t.radius), t.position, t.radius, part);
  }
  f.taps = append(f.triangles, part);
  add_set(scene, part, f);
  add_marks(scene, eye_d, pixel_at, part, f);
  add_graduations(scene, eye_d, pixel_at, part, f);
  add_particles(scene, f);
  find_fluid(scene, f);
  find_shadow(scene, f);
  add_floor(scene, part, f);
}

FrameGeometry frame_geometry(const Scene& scene, int width, int height) {
  FrameGeometry f;
  build_frame_geometry(scene, width, height, f);
  return f;
}

}  // namespace pourlab::render
