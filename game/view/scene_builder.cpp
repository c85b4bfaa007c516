// Building render::Scene from the world (scene_builder.hpp).
#include "view/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/angles.hpp"
#include "view/ui_words.hpp"

namespace pourlab::view {

namespace {

std::string format(const char* fmt, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

struct Bounds {
  Eigen::Vector3d lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  void add(const Eigen::Vector3d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  bool empty() const { return lo.x() > hi.x(); }
};

Bounds scene_bounds(const liquid::World& world, const std::vector<Place>& places) {
  Bounds b;
  for (const auto& p : places) b.add(p.position, p.radius);
  for (std::size_t i = 0; i < world.vessel_count(); ++i) {
    const auto id = world.vessel_id(i);
    b.add(world.vessel(id).pose.position, world.shape(id).radius());
  }
  for (std::size_t i = 0; i < world.tap_count(); ++i) {
    // The nozzle is drawn reaching back up to max(3, 2r) cm behind its mouth: frame it all.
    const auto t = world.tap(world.tap_id(i));
    b.add(t.position, 1.0);
    b.add(t.position - t.direction.normalized() * std::max(3.0, 2.0 * t.radius), 1.0);
  }
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    // A flowing body's basin, corner to corner (docs/flow.md).
    const auto st = world.body(world.body_id(i));
    b.add(st.origin, 1.0);
    b.add(st.origin + Eigen::Vector3d(st.nx * st.cell, st.max_depth, st.nz * st.cell), 1.0);
  }
  if (b.empty()) b.add(Eigen::Vector3d::Zero(), 10.0);
  return b;
}

}  // namespace

render::Camera frame_camera(const liquid::World& world, const std::vector<Place>& places) {
  const Bounds b = scene_bounds(world, places);
  const Eigen::Vector3d centre = 0.5 * (b.lo + b.hi);
  const double radius = std::max(5.0, 0.5 * (b.hi - b.lo).norm());
  render::Camera cam;
  cam.fov_y_deg = 40;
  // Far enough that the bounding sphere fits the vertical field of view, from the front
  // and about 30 degrees above: shadows and levels read best from there.
  const double dist = radius / std::sin(cam.fov_y_deg * 0.5 * kPi / 180.0) * 0.95;
  const Eigen::Vector3d dir = Eigen::Vector3d(0.1, 0.55, 1.0).normalized();
  cam.target = centre;
  cam.eye = cam.target + dir * dist;
  return cam;
}

render::Floor frame_floor(const liquid::World& world, const std::vector<Place>& places) {
  const Bounds b = scene_bounds(world, places);
  render::Floor f;
  if (world.def().has_floor) {
    f.y = world.def().floor_height;
  } else {
    double lowest = 1e30;
    for (std::size_t i = 0; i < world.vessel_count(); ++i) {
      const auto id = world.vessel_id(i);
      const auto st = world.vessel(id);
      lowest = std::min(lowest, st.pose.position.y() + world.shape(id).lowest_outer(st.pose.orientation));
    }
    f.y = lowest < 1e29 ? lowest - 0.05 : b.lo.y();
  }
  f.centre = {0.5 * (b.lo.x() + b.hi.x()), 0.5 * (b.lo.z() + b.hi.z())};
  f.half_size = std::max(40.0, 1.2 * std::max(b.hi.x() - b.lo.x(), b.hi.z() - b.lo.z()));
  return f;
}

double mark_height(const geometry::Shape& shape, double volume) {
  return shape.level(geometry::Orientation{}, volume);
}

render::GraduationDraw graduation_draw(const geometry::Shape& shape, int vessel, double step) {
  render::GraduationDraw g;
  g.vessel = vessel;
  if (!(step > 0)) return g;
  const double capacity = shape.capacity(geometry::Orientation{});
  const int n = static_cast<int>(std::floor(capacity / step + 1e-9));
  for (int k = 1; k <= n; ++k) {
    g.heights.push_back(mark_height(shape, k * step));
    g.labels.push_back(n <= 5 || k % 2 == 0 ? format("%.0f", k * step) : std::string());
  }
  return g;
}

// What is lost, by the input's kind, in the trainee's words; the device's own message is
// the reason (it names the port and what went wrong).
static render::Alert lost_input_alert(const Overlay& o) {
  render::Alert a;
  const bool tracker = o.input_kind == "tracker" || o.input_kind == "opentrack";
  const bool pad = o.input_kind == "gamepad" || o.input_kind == "gyro";
  a.headline = tr(tracker ? Word::lost_tracker : pad ? Word::lost_gamepad : Word::lost_input, o.language);
  a.reason = o.input_message;
  a.note = tr(tracker ? Word::lost_note_tracker : Word::lost_note, o.language);
  return a;
}

void hud_lines(const Overlay& o, double drawing_ms, std::size_t particles, render::Scene& s, ViewToggles toggles) {
  s.card = o.card;
  s.footer = o.keys;
  s.menu_heading = o.menu_heading;
  s.menu = o.menu;
  if (o.input_kind == "demo") s.tag = "DEMO";
  if (toggles.help) s.help = controls_help(o.input_kind, o.language, o.task_controls);
  if (toggles.console) s.console = o.console.empty() ? std::vector<std::string>{tr(Word::console_empty, o.language)} : o.console;
  if (toggles.debug) {
    const double draw = o.times.drawing > 0 ? o.times.drawing : drawing_ms;
    s.hud_right = {format("input %.2f ms", o.times.input),
                   format("simulation %.2f ms", o.times.simulation),
                   format("script %.2f ms", o.times.script), format("drawing %.2f ms", draw),
                   format("particles %.0f", static_cast<double>(particles))};
    // The pose on screen is as old as its record when the step took it plus this frame's
    // drawing (to the swap).
    if (o.times.pose_age >= 0) s.hud_right.push_back(format("pose age %.1f ms", o.times.pose_age + draw));
    s.hud_right.insert(s.hud_right.end(), o.debug.begin(), o.debug.end());
  }
  // The lost input is a banner with its reason, over any screen: nothing moves until it is back.
  if (!o.input_message.empty()) s.alert = lost_input_alert(o);
  if (o.card || !o.menu.empty()) return;  // a card or the menu says what the panel would
  if (o.next_tap >= 0) {
    // The pulse keeps to the exercise's clock (frozen while paused), at 1.25 pulses a second.
    s.tap_cue.tap = o.next_tap;
    s.tap_cue.label = tr(Word::next_tap_in, o.language, {format("%.1f", o.next_tap_in)});
    s.tap_cue.phase = o.time * 1.25 - std::floor(o.time * 1.25);
  }
  if (!o.title.empty()) s.hud_left.push_back(o.title);
  for (auto& l : wrap_text(o.instruction, 64)) s.hud_left.push_back(std::move(l));
  if (o.show_time) {
    s.hud_left.push_back(o.time_limit > 0 ? tr(Word::time_of, o.language, {format("%.1f", o.time), format("%.0f", o.time_limit)})
                                          : tr(Word::time_only, o.language, {format("%.1f", o.time)}));
  }
  for (const auto& l : o.lines) s.hud_left.push_back(l);
  const std::size_t first = o.messages.size() > 4 ? o.messages.size() - 4 : 0;
  for (std::size_t i = first; i < o.messages.size(); ++i) s.hud_left.push_back("> " + o.messages[i]);
  if (!o.input_message.empty()) return;
  if (!o.score.empty()) s.banner = o.score;
  else if (o.paused) s.banner = tr(Word::paused, o.language);
}

render::Scene build_scene(const liquid::World& world, const Overlay& overlay,
                          const render::Camera& camera, const render::Floor& floor,
                          double drawing_ms, ViewToggles toggles) {
  render::Scene s;
  s.camera = camera;
  s.floor = floor;
  s.kind_colours.clear();
  for (const auto& k : world.kinds()) s.kind_colours.push_back({k.colour[0], k.colour[1], k.colour[2]});

  const std::size_t n = world.vessel_count();
  std::vector<liquid::VesselState> states;
  states.reserve(n);
  for (std::size_t i = 0; i < n; ++i) states.push_back(world.vessel(world.vessel_id(i)));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = states[i];
    render::VesselDraw v;
    v.shape = &world.shape(world.vessel_id(i));
    v.pose = st.pose;
    v.level = st.level;
    v.surface_normal = st.surface_normal;
    v.volume = st.volume_cc;
    v.mix = st.volume_by_kind_cc;
    v.submerged = st.submerged;
    v.held = overlay.held == static_cast<int>(i) || (overlay.held < 0 && st.held);
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && states[j].dipped && states[j].dipped_into == world.vessel_id(i)) {
        v.dipped.push_back(static_cast<int>(j));
      }
    }
    if (v.held && overlay.bubble_level) {  // only where the task asks for it
      s.level.shown = true;
      s.level.orientation = st.pose.orientation;
    }
    s.vessels.push_back(std::move(v));
  }

  for (std::size_t i = 0; i < world.body_count(); ++i) {
    const auto id = world.body_id(i);
    const auto st = world.body(id);
    render::BodyDraw d;
    d.nx = st.nx;
    d.nz = st.nz;
    d.cell = st.cell;
    d.origin = st.origin;
    d.mix = st.volume_by_kind_cc;
    const std::vector<double> depth = world.body_depths(id);
    d.surface.resize(depth.size());
    for (int j = 0; j < st.nz; ++j)
      for (int k = 0; k < st.nx; ++k) {
        const std::size_t c = static_cast<std::size_t>(k) + static_cast<std::size_t>(st.nx) * j;
        // Dry cells (and walls) are not drawn: the surface ends at the last wet cell.
        d.surface[c] = depth[c] >= 1e-3 ? world.sample_body(id, st.origin.x() + (k + 0.5) * st.cell,
                                                          st.origin.z() + (j + 0.5) * st.cell).surface
                                        : std::nan("");
      }
    s.bodies.push_back(std::move(d));
  }

  const auto p = world.particles();
  s.particles.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) s.particles.emplace_back(p.x[i], p.y[i], p.z[i]);
  s.kinds.assign(p.kind.begin(), p.kind.end());
  s.particle_radius = render::droplet_radius(world.def().particles_per_cc);

  for (std::size_t i = 0; i < world.tap_count(); ++i) {
    const auto t = world.tap(world.tap_id(i));
    s.taps.push_back({t.position, t.direction, std::max(0.3, t.radius), t.kind});
  }
  for (const auto& m : overlay.marks) {
    if (m.vessel < 0 || static_cast<std::size_t>(m.vessel) >= n) continue;
    s.marks.push_back({m.vessel, mark_height(*s.vessels[m.vessel].shape, m.volume), m.label});
  }
  for (const auto& g : overlay.graduations) {
    if (g.vessel < 0 || static_cast<std::size_t>(g.vessel) >= n) continue;
    s.graduations.push_back(graduation_draw(*s.vessels[g.vessel].shape, g.vessel, g.step));
  }
  for (const auto& pl : overlay.places) s.places.push_back({pl.position, pl.radius, pl.label});
  hud_lines(overlay, drawing_ms, p.size(), s, toggles);
  if (s.card || !s.menu.empty()) s.level.shown = false;  // no cup in hand on a card or the menu
  return s;
}

render::Scene picture_scene(const liquid::World& world, const Overlay& overlay) {
  Overlay o;
  o.language = overlay.language;
  o.held = overlay.held;
  o.show_time = false;
  o.marks = overlay.marks;
  for (auto& m : o.marks) m.label.clear();
  o.graduations = overlay.graduations;
  o.places = overlay.places;
  for (auto& p : o.places) p.label.clear();
  const render::Floor floor = frame_floor(world, overlay.places);
  render::Scene s = build_scene(world, o, frame_camera(world, overlay.places), floor, 0);
  s.set = fit_set(world, overlay.set, floor, overlay.places);
  for (auto& g : s.graduations)
    for (auto& l : g.labels) l.clear();
  // Nothing of the 2D layer: a picture is the scene.
  s.level.shown = false;
  s.hud_left.clear();
  s.hud_right.clear();
  s.banner.clear();
  s.tap_cue = {};
  s.alert.reset();
  s.card.reset();
  s.footer.clear();
  s.tag.clear();
  s.menu_heading.clear();
  s.menu.clear();
  s.help.clear();
  s.console.clear();
  return s;
}

}  // namespace pourlab::view
