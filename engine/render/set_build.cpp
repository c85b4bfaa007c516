// The scene sets' boxes and the taps' bodies (set_build.hpp).
#include "render/set_build.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::render {

namespace {

using V = Eigen::Vector3d;

// Cabinet columns this wide, from the counter's middle outwards, each a drawer over a door.
constexpr double kColumnCm = 50;

void add_cabinets(const SetDraw& s, double y, Triangles& out, std::array<int, kSetParts>& first,
                  std::array<int, kSetParts>& count) {
  auto begin = [&](SetPart p) { first[static_cast<int>(p)] = static_cast<int>(out.size()); };
  auto end = [&](SetPart p) {
    const int k = static_cast<int>(p);
    count[k] = static_cast<int>(out.size()) - first[k];
  };
  const double fz = s.front_z;
  const double mid = 0.5 * (s.x0 + s.x1);
  const int half_columns = static_cast<int>(std::ceil(0.5 * (s.x1 - s.x0) / kColumnCm));
  begin(SetPart::door);
  for (int c = -half_columns; c < half_columns; ++c) {
    const double xa = std::max(s.x0, mid + c * kColumnCm) + 0.4, xb = std::min(s.x1, mid + (c + 1) * kColumnCm) - 0.4;
    if (!(xa < xb)) continue;
    add_box(V(xa, y - 18, fz - 2.2), V(xb, y - kCounterEdgeCm - 0.6, fz - 0.4), out);  // drawer
    add_box(V(xa, y - 90, fz - 2.2), V(xb, y - 18.8, fz - 0.4), out);                   // door
  }
  end(SetPart::door);
  begin(SetPart::steel);
  for (int c = -half_columns; c < half_columns; ++c) {
    const double xa = mid + c * kColumnCm, xb = xa + kColumnCm;
    if (xb <= s.x0 || xa >= s.x1) continue;
    const double xm = 0.5 * (xa + xb);
    add_cylinder(V(xm - 8, y - 11, fz + 0.6), V(xm + 8, y - 11, fz + 0.6), 0.5, 8, out);
    const double xh = (c % 2 == 0) ? xb - 5 : xa + 5;  // doors hinge in pairs
    add_cylinder(V(xh, y - 40, fz + 0.6), V(xh, y - 26, fz + 0.6), 0.5, 8, out);
  }
  // The sink's rim: a thin steel frame standing proud of the counter top.
  if (!s.sink.empty()) {
    const Sink& k = s.sink;
    constexpr double w = 1.2, h = 0.35;
    add_box(V(k.x0 - w, y, k.z0 - w), V(k.x1 + w, y + h, k.z0), out);
    add_box(V(k.x0 - w, y, k.z1), V(k.x1 + w, y + h, k.z1 + w), out);
    add_box(V(k.x0 - w, y, k.z0), V(k.x0, y + h, k.z1), out);
    add_box(V(k.x1, y, k.z0), V(k.x1 + w, y + h, k.z1), out);
  }
  end(SetPart::steel);
}

}  // namespace

void add_set_boxes(const SetDraw& s, double y, Triangles& out, std::array<int, kSetParts>& first,
                   std::array<int, kSetParts>& count) {
  first.fill(static_cast<int>(out.size()));
  count.fill(0);
  if (s.kind == SetKind::none) return;
  auto part = [&](SetPart p, auto&& build) {
    const int k = static_cast<int>(p);
    first[k] = static_cast<int>(out.size());
    build();
    count[k] = static_cast<int>(out.size()) - first[k];
  };
  const double bz = s.back_z, fz = s.front_z;
  part(SetPart::splashback, [&] { add_box(V(s.x0, y - 0.5, bz - 3), V(s.x1, y + kSplashbackCm, bz), out); });
  part(SetPart::wall, [&] { add_box(V(s.x0, y + kSplashbackCm, bz - 3), V(s.x1, y + 250, bz), out); });
  // The front edge stops just under the top, so its top face never fights the floor's.
  part(SetPart::edge, [&] { add_box(V(s.x0, y - kCounterEdgeCm, fz - 2), V(s.x1, y - 0.02, fz), out); });
  part(SetPart::carcass, [&] { add_box(V(s.x0, y - 95, fz - 4), V(s.x1, y - kCounterEdgeCm, fz - 2), out); });
  add_cabinets(s, y, out, first, count);
}

void add_tap_body(const TapDraw& t, const SetDraw& s, double y, Triangles& out) {
  const V dir = t.direction.norm() > 0 ? t.direction.normalized() : V(0, -1, 0);
  const V top = t.position - dir * std::max(3.0, 2.0 * t.radius);  // the nozzle's top
  const double r = std::max(0.8, 1.4 * t.radius);
  // The riser stands behind the nozzle, short of the splashback; the arm reaches over.
  const double arm = std::clamp(top.z() - s.back_z - 4.0, 3.0, 12.0);
  const V base(top.x(), y, top.z() - arm);
  const double head = top.y() + 2.0 * r + 1.0;
  constexpr int seg = 16;
  add_cylinder(base, base + V(0, 1.2, 0), 2.6, seg, out);
  add_cylinder(base, V(base.x(), head, base.z()), r, seg, out);
  add_cylinder(V(base.x(), head, base.z() - r), V(top.x(), head, top.z() + r), r, seg, out);
  add_cylinder(V(top.x(), head, top.z()), top, r, seg, out);
  add_cylinder(top, t.position, std::max(0.7, t.radius + 0.25), seg, out);
  // A lever low on the riser, pointing right and forward, where a hand would turn it.
  add_cylinder(V(base.x(), y + 7, base.z()), V(base.x() + 4.5, y + 8.5, base.z() + 2), 0.5, 8, out);
}

}  // namespace pourlab::render
