#pragma once
// Fixed scenes for the rendering tests and the render benchmark (a benchmark scene is also
// a test scene). Vessels are simple meshed cylinders made here, so the renderer's tests
// depend only on the Shape interface, not on a particular shape implementation.
#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <numbers>

#include "render/render.hpp"

namespace pourlab::render::testing {

/// An upright-axis cylinder of radius r and height h about C, open at the top, with an
/// optional wall. Only what drawing needs is exact (meshes, rim, radius); the volume
/// functions are the upright ones, which is all these scenes use.
class MeshCylinder final : public geometry::Shape {
 public:
  MeshCylinder(double r, double h, double wall, int segments = 48) : r_(r), h_(h), wall_(wall) {
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * std::numbers::pi * i / segments;
      rim_.emplace_back(r * std::cos(a), h / 2, -r * std::sin(a));
    }
    cavity_ = make(r, -h / 2, h / 2, segments);
    outer_ = wall > 0 ? make(r + wall, -h / 2 - wall, h / 2, segments) : cavity_;
  }
  std::string describe() const override { return "test-cylinder"; }
  double radius() const override { return std::hypot(r_ + wall_, h_ / 2 + wall_); }
  double volume(const geometry::Orientation&, double H) const override {
    return std::numbers::pi * r_ * r_ * std::clamp(H + h_ / 2, 0.0, h_);
  }
  double level(const geometry::Orientation&, double V) const override {
    return -h_ / 2 + std::clamp(V, 0.0, capacity({})) / (std::numbers::pi * r_ * r_);
  }
  double surface_area(const geometry::Orientation&, double) const override {
    return std::numbers::pi * r_ * r_;
  }
  double capacity(const geometry::Orientation&) const override {
    return std::numbers::pi * r_ * r_ * h_;
  }
  geometry::Vec3 pour_point(const geometry::Orientation&) const override { return {r_, h_ / 2, 0}; }
  double lowest(const geometry::Orientation&) const override { return -h_ / 2; }
  double volume_outer(const geometry::Orientation& o, double H) const override { return volume(o, H); }
  double capacity_outer(const geometry::Orientation& o) const override { return capacity(o); }
  double lowest_outer(const geometry::Orientation&) const override { return -h_ / 2 - wall_; }
  double lip_width(const geometry::Orientation&, double) const override { return 0; }
  const std::vector<geometry::Vec3>& rim() const override { return rim_; }
  bool inside_cavity(const geometry::Vec3&) const override { return false; }
  bool inside_outer(const geometry::Vec3&) const override { return false; }
  const geometry::Mesh& cavity_mesh() const override { return cavity_; }
  const geometry::Mesh& outer_mesh() const override { return outer_; }

 private:
  // Side and bottom, outward-facing counter-clockwise.
  static geometry::Mesh make(double r, double y0, double y1, int n) {
    geometry::Mesh m;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      m.vertices.emplace_back(r * std::cos(a), y0, -r * std::sin(a));
      m.vertices.emplace_back(r * std::cos(a), y1, -r * std::sin(a));
    }
    const int centre = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, y0, 0);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
      m.triangles.push_back({b0, b1, t1});
      m.triangles.push_back({b0, t1, t0});
      m.triangles.push_back({centre, b1, b0});
    }
    return m;
  }
  double r_, h_, wall_;
  std::vector<geometry::Vec3> rim_;
  geometry::Mesh cavity_, outer_;
};

/// The shapes of the scenes (they must outlive the Scene, which points at them).
struct Shapes {
  MeshCylinder cup{4, 12, 0.2};
  MeshCylinder basin{12, 8, 0.4};
  MeshCylinder ladle{3, 4, 0.15};
};

/// The catch scene: a held cup (r 4, h 12, C at y 10, so its bottom is at 4) under a tap at
/// y 40 whose stream of `particles` droplets falls onto it, holding `cup_volume` cc with a
/// mark at 400 cc; a basin of two liquids beside it with a ladle dipped in.
inline Scene catch_scene(const Shapes& s, int particles, double cup_volume = 250) {
  Scene sc;
  sc.kind_colours = {{0.25f, 0.5f, 0.95f}, {0.95f, 0.55f, 0.15f}};
  VesselDraw cup;
  cup.shape = &s.cup;
  cup.pose.position = {0, 10, 0};
  cup.volume = cup_volume;
  cup.level = s.cup.level({}, cup_volume);
  cup.mix = {1.0};
  cup.held = true;
  sc.vessels.push_back(cup);

  VesselDraw basin;
  basin.shape = &s.basin;
  basin.pose.position = {22, 4.4, -6};
  basin.volume = 2000;
  basin.level = s.basin.level({}, 2000);
  basin.mix = {0.5, 0.5};
  basin.dipped = {2};
  sc.vessels.push_back(basin);

  VesselDraw ladle;
  ladle.shape = &s.ladle;
  ladle.pose.position = {24, 4.4 + s.basin.level({}, 2000) + 1.0, -5};
  ladle.pose.orientation.theta = 0.1;
  ladle.volume = 5;
  ladle.level = -1.5;
  ladle.mix = {0.5, 0.5};
  sc.vessels.push_back(ladle);

  sc.marks.push_back({0, s.cup.level({}, 400), "400 ml"});
  sc.taps.push_back({{0, 40, 0}, {0, -1, 0}, 0.8, 0});

  // The stream: from the nozzle down to the liquid surface, a gently wavering column; the
  // positions are a fixed function of the index (no random numbers in a test scene).
  const double top = 39.5, bottom = 10 + cup.level;
  for (int i = 0; i < particles; ++i) {
    const double t = (i + 0.5) / particles;
    const double y = top - t * (top - bottom);
    const double a = i * 2.399963;  // golden angle: an even spread around the axis
    const double rr = 0.45 * std::sqrt(std::fmod(i * 0.618034, 1.0));
    sc.particles.emplace_back(static_cast<float>(rr * std::cos(a)), static_cast<float>(y),
                              static_cast<float>(rr * std::sin(a)));
    sc.kinds.push_back(0);
  }
  sc.particle_radius = droplet_radius(10);
  sc.floor = {0.0, {8, -4}, 45};
  sc.camera = {{4, 36, 52}, {6, 11, -2}, 40};
  sc.level.shown = true;
  sc.level.orientation = {0.05, 0.02, 0};
  sc.hud_left = {"Catch the stream", "Hold the cup under the tap and fill it to the mark.",
                 "time 12.3 / 60 s", "cup 250 ml / 400 ml"};
  sc.hud_right = {"input 0.10 ms", "simulation 1.20 ms", "script 0.05 ms", "drawing 9.80 ms"};
  return sc;
}

/// The catch scene in a set: the counter top at the floor (y 0) from a splashback at z -28
/// to a front edge at z 16, a sink under the tap (the view fits the same around a world:
/// game/view/set_layout.cpp).
inline Scene set_scene(const Shapes& s, SetKind kind, int particles = 2000) {
  Scene sc = catch_scene(s, particles);
  sc.set.kind = kind;
  sc.set.back_z = -28;
  sc.set.front_z = 16;
  sc.set.sink = {-10, -9, 10, 9};
  return sc;
}

}  // namespace pourlab::render::testing
