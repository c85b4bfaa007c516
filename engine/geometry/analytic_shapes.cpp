// The analytic vessels (see analytic_shapes.hpp).
#include "geometry/analytic_shapes.hpp"

#include <cmath>

#include "geometry/polyhedron.hpp"
#include "geometry/revolved.hpp"

namespace pourlab::geometry {

VesselParts hemisphere_parts(double r, double wall, Placement at) {
  VesselParts p;
  p.cavity.push_back(std::make_unique<RevolvedPart>(RevolvedPart::bowl(at.dy, r)));
  if (wall > 0)
    p.outer.push_back(std::make_unique<RevolvedPart>(RevolvedPart::bowl(at.dy, r + wall)));
  p.mouth = Mouth::circle(at.dy, r);
  p.axisymmetric = true;
  p.bottom = at.dy - r;
  p.top = at.dy;
  return p;
}

VesselParts box_parts(double w, double h, double d, double wall, Placement at) {
  VesselParts p;
  const Vec3 half(w / 2, h / 2, d / 2);
  const Vec3 shift(0, at.dy, 0);
  constexpr int kTop = 3;  // ConvexPolyhedron::box numbers its faces -x, +x, -y, +y, -z, +z
  auto cavity = std::make_unique<ConvexPolyhedron>(ConvexPolyhedron::box(shift - half, shift + half));
  cavity->set_open_face(kTop);
  p.cavity.push_back(std::move(cavity));
  if (wall > 0) {
    const Vec3 lo(-half.x() - wall, -half.y() - (at.bottom_wall ? wall : 0), -half.z() - wall);
    const Vec3 hi(half.x() + wall, half.y(), half.z() + wall);
    auto outer = std::make_unique<ConvexPolyhedron>(ConvexPolyhedron::box(shift + lo, shift + hi));
    outer->set_open_face(kTop);
    p.outer.push_back(std::move(outer));
  }
  // The top face, counter-clockwise seen from above.
  const double y = at.dy + half.y();
  p.mouth = Mouth::polygon({{half.x(), y, half.z()},
                            {half.x(), y, -half.z()},
                            {-half.x(), y, -half.z()},
                            {-half.x(), y, half.z()}});
  p.bottom = at.dy - half.y();
  p.top = y;
  return p;
}

VesselParts frustum_parts(double r0, double r1, double h, double wall, Placement at) {
  VesselParts p;
  const double y0 = at.dy - h / 2, y1 = at.dy + h / 2;
  p.cavity.push_back(std::make_unique<RevolvedPart>(RevolvedPart::frustum(y0, y1, r0, r1)));
  if (wall > 0) {
    // A side of slope k = dr/dy moved out by `wall` along its normal gains wall sqrt(1+k^2)
    // of radius at every height; continued down to the outer bottom.
    const double k = (r1 - r0) / h;
    const double e = wall * std::sqrt(1 + k * k);
    const double drop = at.bottom_wall ? wall : 0;
    p.outer.push_back(std::make_unique<RevolvedPart>(
        RevolvedPart::frustum(y0 - drop, y1, r0 + e - k * drop, r1 + e)));
  }
  p.mouth = Mouth::circle(y1, r1);
  p.axisymmetric = true;
  p.bottom = y0;
  p.top = y1;
  return p;
}

}  // namespace pourlab::geometry
