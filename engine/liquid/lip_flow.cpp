// Lip flow: the weir law over the mouth's chord, with the head from the cavity closed by its
// mouth (see lip_flow.hpp for the model and its parameters).
#include "liquid/lip_flow.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/angles.hpp"

namespace pourlab::liquid {

using geometry::Vec3;

namespace {

// 12-point Gauss-Legendre on [-1, 1] (nodes, weights).
constexpr double kNodes[12][2] = {
    {-0.98156063424671924, 0.047175336386508462}, {-0.9041172563704748, 0.10693932599531818},
    {-0.76990267419430469, 0.16007832854334633},  {-0.58731795428661748, 0.20316742672306584},
    {-0.36783149899818018, 0.23349253653835458},  {-0.12523340851146891, 0.24914704581340288},
    {0.12523340851146894, 0.24914704581340288},   {0.36783149899818018, 0.23349253653835458},
    {0.58731795428661748, 0.20316742672306584},   {0.76990267419430469, 0.16007832854334633},
    {0.9041172563704748, 0.10693932599531818},    {0.98156063424671924, 0.047175336386508462}};

constexpr int kSubsteps = 4;

/// 6 x the signed volume of the tetrahedron (p, a, b, c).
double det6(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (a - p).dot((b - p).cross(c - p));
}

}  // namespace

// ---- the head: the closed cavity above F.y ---------------------------------------------
//
// Volume below a plane of a closed, outward-oriented triangle mesh (docs/model.md section 5):
// clip each face to the half-space u.p <= level and sum the tetrahedra it spans with a point
// P on the plane (the lid through P then spans none). For the faces wholly below F.y the sum
// is linear in P, because det(a-P, b-P, c-P) = det(a, b, c) - P.(a x b + b x c + c x a), so
// those are summed once here into below_det_ and below_normals_.

LipHead::LipHead(const geometry::Shape& shape, const geometry::Orientation& o)
    : up_(geometry::rotation(o).transpose() * Vec3::UnitY()), pour_level_(shape.pour_point(o).y()) {
  const geometry::Mesh& mesh = shape.cavity_mesh();
  const std::vector<Vec3>& rim = shape.rim();
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const std::array<double, 3> height{up_.dot(a), up_.dot(b), up_.dot(c)};
    const double hi = std::max({height[0], height[1], height[2]});
    if (hi <= pour_level_) {
      below_det_ += a.dot(b.cross(c));
      below_normals_ += a.cross(b) + b.cross(c) + c.cross(a);
    } else {
      upper_.push_back({{a, b, c}, height});
      top_ = std::max(top_, hi - pour_level_);
    }
  };
  for (const auto& t : mesh.triangles) add(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  // The lid over the mouth: a fan from the rim's centroid. The rim runs counter-clockwise
  // seen from outside (+y for an upright vessel), so the fan faces outward like the walls.
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : rim) centre += p;
  if (!rim.empty()) centre /= static_cast<double>(rim.size());
  Vec3 area_vector = Vec3::Zero();
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const Vec3& a = rim[i];
    const Vec3& b = rim[(i + 1) % rim.size()];
    add(centre, a, b);
    area_vector += 0.5 * (a - centre).cross(b - centre);
  }
  // Past the top of the closed cavity (an upright vessel filled over its brim) the rest of
  // the excess stands over the mouth as seen from above. Never less than a thousandth of the
  // mouth, so a sideways mouth still gives a finite head.
  spill_area_ = std::max(std::abs(up_.dot(area_vector)), 1e-3 * area_vector.norm());
  if (!(spill_area_ > 0)) spill_area_ = 1e-6;
  base_volume_ = closed_volume_below(pour_level_);
  top_volume_ = volume(top_);
}

double LipHead::closed_volume_below(double level) const {
  const Vec3 p = level * up_;  // a point on the plane u.x = level
  double sum = below_det_ - p.dot(below_normals_);
  for (const auto& [tri, height] : upper_) {
    double s[3];
    for (int i = 0; i < 3; ++i) s[i] = height[i] - level;
    // Sutherland-Hodgman against s <= 0: at most four vertices survive.
    Vec3 poly[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (s[i] <= 0) poly[n++] = tri[i];
      if ((s[i] <= 0) != (s[j] <= 0)) poly[n++] = tri[i] + (s[i] / (s[i] - s[j])) * (tri[j] - tri[i]);
    }
    for (int k = 1; k + 1 < n; ++k) sum += det6(p, poly[0], poly[k], poly[k + 1]);
  }
  return sum / 6.0;
}

double LipHead::volume(double dz) const {
  if (!(dz > 0)) return 0;
  const double over_top = std::max(0.0, dz - top_);
  const double inside = closed_volume_below(pour_level_ + std::min(dz, top_)) - base_volume_;
  return std::max(0.0, inside) + over_top * spill_area_;
}

double LipHead::head(double excess_cc) const {
  if (!(excess_cc > 0)) return 0;
  const double at_top = top_volume_;
  if (excess_cc >= at_top) return top_ + (excess_cc - at_top) / spill_area_;
  // S is continuous and non-decreasing on [0, top]: regula falsi with the Illinois fix keeps
  // a bracket, so it always converges; stop at 1e-9 cm or 1e-12 relative in volume.
  double lo = 0, hi = top_, f_lo = -excess_cc, f_hi = at_top - excess_cc;
  int side = 0;
  double x = hi;
  for (int it = 0; it < 100 && hi - lo > 1e-9; ++it) {
    x = (f_hi - f_lo) > 0 ? hi - f_hi * (hi - lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double f = volume(x) - excess_cc;
    if (std::abs(f) <= 1e-12 * std::max(1.0, excess_cc)) return x;
    if (f < 0) {
      lo = x;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = x;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  return x;
}

// ---- the weir law -------------------------------------------------------------------------
//
// (W) with z = h sin^2(t), t in [0, pi/2]: dz = 2 h sin t cos t dt and sqrt(h - z) =
// sqrt(h) cos t, so Q = Cd sqrt(2 g) 2 h^1.5 integral_0^{pi/2} w(h sin^2 t) sin t cos^2 t dt.
// A round lip's chord grows like sqrt(z) = sqrt(h) sin t, so the integrand is smooth at both
// ends and 12 Gauss points are exact to ~1e-6. Check: w = b gives the textbook
// Cd (2/3) b sqrt(2 g) h^1.5, since integral sin t cos^2 t = 1/3.

double weir_discharge(const geometry::Shape& shape, const geometry::Orientation& o, double head_cm,
                      const LipFlowParams& params) {
  if (!(head_cm > 0)) return 0;
  const double half = 0.25 * kPi;  // t = half (x + 1)
  double integral = 0;
  for (const auto& [x, w] : kNodes) {
    const double t = half * (x + 1.0);
    const double st = std::sin(t), ct = std::cos(t);
    integral += w * half * shape.lip_width(o, head_cm * st * st) * st * ct * ct;
  }
  const double weir = params.discharge_coefficient * std::sqrt(2.0 * params.gravity) * 2.0 * head_cm *
                      std::sqrt(head_cm) * integral;
  const double extra_nu = params.kinematic_viscosity - kWaterKinematicViscosity;
  if (!(extra_nu > 0) || !(weir > 0)) return weir;
  const double film = params.gravity * shape.lip_width(o, head_cm) * head_cm * head_cm * head_cm / (3.0 * extra_nu);
  return film > 0 ? weir * film / (weir + film) : 0.0;
}

// ---- one step -----------------------------------------------------------------------------

LipFlowResult lip_outflow(const LipFlowStep& step) {
  LipFlowResult out;
  if (!(step.excess_cc > 0) || step.shape == nullptr || !(step.dt > 0)) return out;
  const geometry::Shape& shape = *step.shape;
  const LipHead head(shape, step.orientation);
  auto rate = [&](double excess) {
    return excess > 0 ? weir_discharge(shape, step.orientation, head.head(excess), step.params) : 0.0;
  };
  // The excess this step's tilt created, Vm(start) - Vm(end), arrives at a steady rate over
  // the step (negative when the vessel rights itself: the excess shrinks by itself).
  const double created = step.previous_orientation
                             ? shape.capacity(*step.previous_orientation) - shape.capacity(step.orientation)
                             : 0.0;
  const double source = created / step.dt;
  const double h = step.dt / kSubsteps;
  double excess = step.excess_cc - created;  // at the start of the step
  double poured = 0;
  for (int k = 0; k < kSubsteps; ++k) {
    const double mid = excess + 0.5 * h * (source - rate(excess));
    const double q = rate(mid);
    excess += h * (source - q);
    poured += h * q;
  }
  out.volume_cc = std::clamp(poured, 0.0, step.excess_cc);
  // A lip that reports no width (a degenerate mesh) would hold the excess for ever: never
  // let liquid hang over the lip.
  if (!(rate(step.excess_cc) > 0)) out.volume_cc = step.excess_cc;
  const double left = step.excess_cc - out.volume_cc;
  out.head_cm = head.head(left);
  out.rate_cc_s = rate(left);
  return out;
}

}  // namespace pourlab::liquid
