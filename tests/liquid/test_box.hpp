#pragma once
// A test double of geometry::Shape: an open-topped box, UPRIGHT ONLY, with closed forms
// (v = w d (H + h/2), capacity w h d, pour point at the middle of the +x edge). Tests that
// tilt use the real shapes of parse_shape; this one pins the liquid world's arithmetic to
// numbers one can check by hand.
#include <algorithm>
#include <cmath>
#include <memory>

#include "geometry/geometry.hpp"

namespace pourlab::liquid::testing {

using geometry::Mesh;
using geometry::Orientation;
using geometry::Vec3;

class TestBox : public geometry::Shape {
 public:
  TestBox(double w, double h, double d) : w_(w), h_(h), d_(d) {
    rim_ = {Vec3(-w / 2, h / 2, -d / 2), Vec3(-w / 2, h / 2, d / 2), Vec3(w / 2, h / 2, d / 2),
            Vec3(w / 2, h / 2, -d / 2)};
    // Five faces (no lid), two triangles each.
    const double x = w / 2, y = h / 2, z = d / 2;
    mesh_.vertices = {Vec3(-x, -y, -z), Vec3(x, -y, -z), Vec3(x, -y, z), Vec3(-x, -y, z),
                      Vec3(-x, y, -z),  Vec3(x, y, -z),  Vec3(x, y, z),  Vec3(-x, y, z)};
    mesh_.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 1}, {1, 5, 6}, {1, 6, 2},
                       {2, 6, 7}, {2, 7, 3}, {3, 7, 4}, {3, 4, 0}};
  }
  std::string describe() const override { return "testbox"; }
  double radius() const override { return 0.5 * std::sqrt(w_ * w_ + h_ * h_ + d_ * d_); }
  double volume(const Orientation&, double H) const override {
    return w_ * d_ * std::clamp(H + h_ / 2, 0.0, h_);
  }
  double level(const Orientation&, double V) const override {
    return std::clamp(V, 0.0, w_ * h_ * d_) / (w_ * d_) - h_ / 2;
  }
  double surface_area(const Orientation&, double H) const override {
    return (H > -h_ / 2 && H < h_ / 2) ? w_ * d_ : 0.0;
  }
  double capacity(const Orientation&) const override { return w_ * h_ * d_; }
  Vec3 pour_point(const Orientation&) const override { return Vec3(w_ / 2, h_ / 2, 0); }
  double lowest(const Orientation&) const override { return -h_ / 2; }
  double volume_outer(const Orientation& o, double H) const override { return volume(o, H); }
  double capacity_outer(const Orientation& o) const override { return capacity(o); }
  double lowest_outer(const Orientation& o) const override { return lowest(o); }
  double lip_width(const Orientation&, double dz) const override { return dz > 0 ? d_ : 0.0; }
  const std::vector<Vec3>& rim() const override { return rim_; }
  bool inside_cavity(const Vec3& p) const override {
    return std::abs(p.x()) <= w_ / 2 && std::abs(p.z()) <= d_ / 2 && p.y() >= -h_ / 2 && p.y() <= h_ / 2;
  }
  bool inside_outer(const Vec3& p) const override { return inside_cavity(p); }
  const Mesh& cavity_mesh() const override { return mesh_; }
  const Mesh& outer_mesh() const override { return mesh_; }

 private:
  double w_, h_, d_;
  std::vector<Vec3> rim_;
  Mesh mesh_;
};

inline std::shared_ptr<const geometry::Shape> test_box(double w, double h, double d) {
  return std::make_shared<TestBox>(w, h, d);
}

}  // namespace pourlab::liquid::testing
