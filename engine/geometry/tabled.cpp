// tabled(): v, h and the surface area from tables built at load time over orientation and
// level, interpolated (the paper's plan). What is tabled is the cavity as a CLOSED body --
// smooth in orientation -- while the mouth's clamp (the pour point F, a min over the rim
// with kinks in orientation) is applied exactly at query time.
//
// Orientation enters only through u = world up in the vessel frame.
// * Round vessels depend on u.y alone: a 1-D grid over u.y in [-1, 1]. Per node, two 1-D
//   tables with cubic Hermite interpolation on exact slopes: the level H(t) at
//   t = sqrt(V / V_closed) uniform (the sqrt spreads the nodes where a pointed or round
//   bottom makes H change fast), slope dH/dt = 2 t V_closed / A; and the volume V(s) at
//   s = (H - lowest) / (highest - lowest) uniform, slope dV/ds = A x span. Linear in u.y.
// * Other vessels depend on the whole unit vector, gridded by the octahedral map
//   (|x| + |y| + |z| = 1 unfolded onto the square [-1, 1]^2, no trigonometry), GRADED
//   towards the six axis directions (warp() below): flat faces make V(u, H) singular --
//   conical in (u, H) -- where a face is level, and a box's or cup's bottom and mouth are
//   level upright, a box's sides lying on a side; there the cells shrink to ~(2/grid)^2. Per node only the level table H(t); v inverts the interpolated H(t)
//   (a binary search over t, then the cell's cubic), so v and h agree. Why not a volume
//   table at a level normalised per node, as for round vessels: the lowest point's height
//   is kinked in u wherever the lowest vertex changes, which put a first-order error (in
//   the grid spacing) along those lines; H(t) at fixed t is smooth there.
// Across nodes: bilinear (octahedral) or linear (u.y). The build measures the error against
// the exact shape on a sample and doubles the resolution until within tolerance, or gives
// the exact shape back when 16 MB would not do.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/geometry.hpp"
#include "geometry/level_solver.hpp"  // hermite_root
#include "geometry/vessel.hpp"

namespace pourlab::geometry {
namespace {

constexpr std::size_t kMaxBytes = 16u << 20;
// Flat-faced vessels tipped so far that world up is within kExactTipped (u.y) of the
// vessel's horizontal (past 70 degrees) are answered by the exact shape: where a face is
// level V(u, H) is conical, and a cup's slanted sides are level at 84 degrees, where it
// holds little; no grid converges fast there. A measured choice (docs/geometry.md): the
// worst table errors sat there; the benchmark's queries (tilts to 60 degrees) never reach it.
constexpr double kExactTipped = 0.34;

struct Corner {
  int node;
  double weight;
};
struct Corners {
  std::array<Corner, 4> c;
  int n;
  double l1 = 1;  // octahedral grid: the query's |u|_1, and u
  Vec3 u = Vec3::UnitY();
};

// The point on the octahedron |x| + |y| + |z| = 1 of square coordinates (sx, sz): the
// upper half inside the diamond |sx| + |sz| <= 1, the lower half folded out to the corners.
Vec3 octahedron_point(double sx, double sz) {
  const double y = 1 - std::abs(sx) - std::abs(sz);
  if (y >= 0) return {sx, y, sz};
  return {(1 - std::abs(sz)) * (sx < 0 ? -1 : 1), y, (1 - std::abs(sx)) * (sz < 0 ? -1 : 1)};
}

double hermite(double y0, double d0, double y1, double d1, double x) {
  const double x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * y0 + (x3 - 2 * x2 + x) * d0 + (-2 * x3 + 3 * x2) * y1 + (x3 - x2) * d1;
}
double hermite_slope(double y0, double d0, double y1, double d1, double x) {
  const double x2 = x * x;
  return (6 * x2 - 6 * x) * y0 + (3 * x2 - 4 * x + 1) * d0 + (-6 * x2 + 6 * x) * y1 + (3 * x2 - 2 * x) * d1;
}

class TabledShape final : public Shape {
 public:
  TabledShape(std::shared_ptr<const Vessel> exact, int grid, int levels)
      : exact_(std::move(exact)), round_(exact_->axisymmetric()), grid_(grid), levels_(levels) {
    total_ = exact_->closed_volume();
    stride_ = node_floats(round_, levels_);
    for (int i = 0; i < grid_; ++i) square_.push_back(warp(-1 + 2.0 * i / (grid_ - 1)));
    for (int i = 0; i + 1 < grid_; ++i) inverse_width_.push_back(1 / (square_[i + 1] - square_[i]));
    if (!round_) {
      // Buckets no wider than the narrowest cell (8 / (grid - 1)^2 at the centre): each
      // bucket knows the cell its start lies in, and a query steps at most once from it.
      buckets_ = 2 * (grid_ - 1) * (grid_ - 1);
      for (int b = 0, i = 0; b <= buckets_; ++b) {
        const double p = -1 + 2.0 * b / buckets_;
        while (i < grid_ - 2 && square_[i + 1] <= p) ++i;
        bucket_cell_.push_back(i);
      }
    }
    inverse_total_ = 1 / total_;
    const int nodes = round_ ? grid_ : grid_ * grid_;
    nodes_ = nodes;
    if (round_) {
      data_.assign(static_cast<std::size_t>(nodes) * stride_, 0.0f);
      for (int k = 0; k < nodes; ++k) build_node(node_up(k), &data_[static_cast<std::size_t>(k) * stride_]);
    } else {
      // Level-major: a query reads two levels of four neighbouring nodes, which then sit
      // in a few cache lines (and pages) instead of four nodes' whole tables apart.
      data_.assign(static_cast<std::size_t>(nodes) * 2, 0.0f);
      levels_data_.assign(static_cast<std::size_t>(nodes) * 5 * (levels_ + 1), 0.0f);
      std::vector<float> one(stride_);
      for (int k = 0; k < nodes; ++k) {
        build_node(node_up(k), one.data());
        data_[2 * k] = one[0], data_[2 * k + 1] = one[1];
        for (int i = 0; i <= levels_; ++i)
          std::copy_n(one.data() + 2 + 5 * i, 5, &levels_data_[(static_cast<std::size_t>(i) * nodes + k) * 5]);
      }
    }
  }

  /// Floats per node: lowest, highest, the level table and (round vessels) the volume table.
  static int node_floats(bool round, int levels) { return 2 + (round ? 4 : 5) * (levels + 1); }
  std::size_t bytes() const {
    return (data_.size() + levels_data_.size()) * sizeof(float) + bucket_cell_.size() * sizeof(int) +
           (square_.size() + inverse_width_.size()) * sizeof(double) + sizeof(*this);
  }
  int grid() const { return grid_; }
  int levels() const { return levels_; }

  std::string describe() const override { return exact_->describe(); }
  double radius() const override { return exact_->radius(); }
  double volume(const Orientation& o, double H) const override {
    check(o);
    return volume_up(up_in_vessel(o), H);
  }
  double level(const Orientation& o, double V) const override {
    check(o);
    return level_up(up_in_vessel(o), V);
  }
  double surface_area(const Orientation& o, double H) const override {
    check(o);
    return surface_area_up(up_in_vessel(o), H);
  }
  double capacity(const Orientation& o) const override {
    check(o);
    return capacity_up(up_in_vessel(o));
  }
  Vec3 pour_point(const Orientation& o) const override { return exact_->pour_point(o); }
  double lowest(const Orientation& o) const override { return exact_->lowest(o); }
  double volume_outer(const Orientation& o, double H) const override { return exact_->volume_outer(o, H); }
  double capacity_outer(const Orientation& o) const override { return exact_->capacity_outer(o); }
  double lowest_outer(const Orientation& o) const override { return exact_->lowest_outer(o); }
  double lip_width(const Orientation& o, double dz) const override { return exact_->lip_width(o, dz); }
  const std::vector<Vec3>& rim() const override { return exact_->rim(); }
  bool inside_cavity(const Vec3& p) const override { return exact_->inside_cavity(p); }
  bool inside_outer(const Vec3& p) const override { return exact_->inside_outer(p); }
  const Mesh& cavity_mesh() const override { return exact_->cavity_mesh(); }
  const Mesh& outer_mesh() const override { return exact_->outer_mesh(); }

  double volume_up(const Vec3& u, double H) const override {
    check_up(u, H);
    const Corners c = corners(u);
    const double top = exact_->pour_height(u);
    return below(u, c, std::min(H, top));
  }
  double capacity_up(const Vec3& u) const override {
    check_up(u, 0);
    return below(u, corners(u), exact_->pour_height(u));
  }
  double lowest_up(const Vec3& u) const override { return exact_->lowest_up(u); }
  double surface_area_up(const Vec3& u, double H) const override {
    check_up(u, H);
    if (exact_here(u)) return exact_->surface_area_up(u, H);
    const Corners c = corners(u);
    if (H > exact_->pour_height(u)) return 0;
    double area = 0;
    closed_volume(c, H, &area);
    return std::max(0.0, area);
  }
  double level_up(const Vec3& u, double V) const override {
    check_up(u, V);
    if (exact_here(u)) return exact_->level_up(u, V);
    const Corners c = corners(u);
    const double top = exact_->pour_height(u);
    if (V <= 0) {  // the lowest point (or the pour point below it: nothing held)
      double lo = 0;
      for (int i = 0; i < c.n; ++i) lo += c.c[i].weight * node(c.c[i].node)[0];
      return std::min(lo, top);
    }
    // Level table at t(V / V_closed); V >= Vm comes out at or above the pour point, which
    // clamps it (no capacity lookup needed).
    const double t = volume_to_t(std::min(V * inverse_total_, 1.0)) * levels_;
    const int k = std::min(static_cast<int>(t), levels_ - 1);
    const double x = t - k;
    double H = 0;
    if (round_) {
      for (int i = 0; i < c.n; ++i) {
        const float* d = node(c.c[i].node) + 2 + 2 * k;
        H += c.c[i].weight * hermite(d[0], d[1], d[2], d[3], x);
      }
    } else {
      // H = |u|_1 sum w (G - G_lin / 2) + u . sum w c / 2 (see build_node).
      const double x2 = x * x, x3 = x2 * x;
      const double b0 = 2 * x3 - 3 * x2 + 1, b1 = x3 - 2 * x2 + x, b2 = 3 * x2 - 2 * x3, b3 = x3 - x2;
      double g = 0, cx = 0, cy = 0, cz = 0;
      for (int i = 0; i < c.n; ++i) {
        const float* d = level_at(c.c[i].node, k);
        const float* e = level_at(c.c[i].node, k + 1);
        const double w = c.c[i].weight, w0 = w * (1 - x), w1 = w * x;
        g += w * (b0 * d[0] + b1 * d[1] + b2 * e[0] + b3 * e[1]) - 0.5 * (w0 * d[0] + w1 * e[0]);
        cx += w0 * d[2] + w1 * e[2];
        cy += w0 * d[3] + w1 * e[3];
        cz += w0 * d[4] + w1 * e[4];
      }
      H = c.l1 * g + 0.5 * (u.x() * cx + u.y() * cy + u.z() * cz);
    }
    // At or above the pour point (V >= Vm, or a mouth at or below the bottom: F.y).
    return std::min(H, top);
  }

 private:
  static void check(const Orientation& o) {
    if (!std::isfinite(o.theta) || !std::isfinite(o.phi) || !std::isfinite(o.psi))
      throw GeometryError("orientation is not finite (NaN or infinity)");
  }
  static void check_up(const Vec3& u, double x) {
    if (!u.allFinite() || !std::isfinite(x) || std::abs(u.squaredNorm() - 1) > 1e-9)
      throw GeometryError("tabled shape: argument is not finite, or up is not a unit vector");
  }
  // The tabled volume below H, and exactly 0 where H is at or below the cavity's lowest
  // point (a mouth sideways or down holds nothing, not an interpolation's crumb). The exact
  // lowest point is only looked up when the tables say the volume is small.
  double below(const Vec3& u, const Corners& c, double H) const {
    if (exact_here(u)) return exact_->volume_up(u, H);
    const double v = std::clamp(closed_volume(c, H, nullptr), 0.0, total_);
    if (v < 0.05 * total_ && H <= exact_->lowest_closed(u) + 1e-9 * exact_->radius()) return 0;
    return v;
  }
  bool exact_here(const Vec3& u) const { return !round_ && u.y() < kExactTipped; }
  // Round: node k's whole record. Octahedral: node k's [lowest, highest]; level_at(k, i)
  // its (G, dG/dt, c) at level i.
  const float* node(int k) const { return &data_[static_cast<std::size_t>(k) * (round_ ? stride_ : 2)]; }
  const float* level_at(int k, int i) const {
    return &levels_data_[(static_cast<std::size_t>(i) * nodes_ + k) * 5];
  }

  // Node layout: [lowest, highest, (H, dH/dt) x (levels+1)] and, for round vessels,
  // (V, dV/ds) x (levels+1). Slopes are per table step.
  void build_node(const Vec3& u, float* out) const {
    const double lo = exact_->lowest_closed(u), hi = exact_->highest_closed(u);
    const double span = hi - lo;
    out[0] = static_cast<float>(lo);
    out[1] = static_cast<float>(hi);
    float* lv = out + 2;
    if (round_) {
      float* vv = out + 2 + 2 * (levels_ + 1);
      for (int i = 0; i <= levels_; ++i) {
        const double s = static_cast<double>(i) / levels_;
        const double H = lo + s * span;
        const Cut c = exact_->cut_closed(u, H);
        // One-sided slopes at the ends (a flat bottom's area jumps there).
        const double h_area = i == 0 ? lo + 1e-9 * span : i == levels_ ? hi - 1e-9 * span : H;
        const double area = exact_->cut_closed(u, h_area).area;
        vv[2 * i] = static_cast<float>(i == levels_ ? total_ : c.volume);
        vv[2 * i + 1] = static_cast<float>(area * span / levels_);
      }
    }
    // Level table by the exact bracketed solver on the closed body.
    std::vector<double> H(levels_ + 1), slope(levels_ + 1);
    for (int i = 0; i <= levels_; ++i) {
      const double t = static_cast<double>(i) / levels_;
      if (i == 0) H[i] = lo;
      else if (i == levels_) H[i] = hi;
      else H[i] = exact_->level_closed(u, t_to_volume(t) * total_);
      const double area = i == 0 || i == levels_ ? 0 : exact_->cut_closed(u, H[i]).area;
      slope[i] = area > 0 ? t_to_volume_slope(t) * total_ / area / levels_ : -1;
    }
    // Fritsch-Carlson: slopes within [0, 3 x the smaller neighbouring secant] keep every
    // cell's cubic monotone (so the interpolated H(t) is monotone and v can invert it);
    // where the exact slope is unbounded (a pointed bottom, the ends) the secant is used.
    for (int i = 0; i <= levels_; ++i) {
      const double before = i > 0 ? H[i] - H[i - 1] : H[i + 1] - H[i];
      const double after = i < levels_ ? H[i + 1] - H[i] : before;
      const double limit = 3 * std::min(before, after);
      if (!(slope[i] >= 0)) slope[i] = std::min(before, after);
      slope[i] = std::min(slope[i], limit);
    }
    if (round_) {
      for (int i = 0; i <= levels_; ++i) {
        lv[2 * i] = static_cast<float>(H[i]);
        lv[2 * i + 1] = static_cast<float>(slope[i]);
      }
      return;
    }
    // Octahedral: per level the 1-homogeneous level G(p) = |p| H(p / |p|) at the node's
    // octahedron point p = u / |u|_1, its slope in t, and its gradient c, which is the lid's
    // centroid (exact, from the cut; where a part cannot say, the node's lowest point -- a
    // plain interpolation -- and the ends take their neighbour's). Interpolating
    // G_k + (1/2) c_k . (p - p_k) with bilinear weights w_k in the square coordinates (in
    // which p is linear within a cell) cancels bilinear interpolation's second-order error
    // (the linear extrapolations from the corners err by the same amount the other way),
    // and since c lies on its own plane, c_k . p_k = G_k at the levels (Euler), so that
    // with G Hermite in t and c linear in t (whose c . p_k is then G's linear interpolant)
    //   h = |u|_1 sum w_k G(p) = |u|_1 sum w_k (G_k - G_k,lin / 2) + u . sum w_k c_k / 2
    // -- no corner points per query.
    const double scale = 1 / (std::abs(u.x()) + std::abs(u.y()) + std::abs(u.z()));
    // At the ends the lid is a point or a level face: its centroid is the limit from inside.
    // Each c is put exactly on its plane (u . c = H), which the Euler form relies on;
    // without a centroid, c = H u makes both halves of h the plain interpolation.
    std::vector<Vec3> grad(levels_ + 1, Vec3::Zero());
    for (int i = 0; i <= levels_; ++i) {
      const double at = i == 0 ? lo + 1e-7 * span : i == levels_ ? hi - 1e-7 * span : H[i];
      Vec3 c;
      if (!exact_->lid_centroid_closed(u, at, c) || !c.allFinite()) c = H[i] * u;
      grad[i] = c + (H[i] - u.dot(c)) * u;
    }
    for (int i = 0; i <= levels_; ++i) {
      float* d = lv + 5 * i;
      d[0] = static_cast<float>(H[i] * scale);
      d[1] = static_cast<float>(slope[i] * scale);
      for (int k = 0; k < 3; ++k) d[2 + k] = static_cast<float>(grad[i][k]);
    }
  }

  // Interpolated closed-body volume at level H (and its slope dV/dH when asked).
  double closed_volume(const Corners& c, double H, double* area) const {
    return round_ ? volume_from_volume_table(c, H, area) : volume_from_level_table(c, H, area);
  }

  double volume_from_volume_table(const Corners& c, double H, double* area) const {
    double v = 0, a = 0;
    for (int i = 0; i < c.n; ++i) {
      const float* d = node(c.c[i].node);
      const double lo = d[0], hi = d[1];
      const double w = c.c[i].weight;
      if (H <= lo) continue;
      if (H >= hi) {
        v += w * total_;
        continue;
      }
      const double s = (H - lo) / (hi - lo) * levels_;
      const int k = std::min(static_cast<int>(s), levels_ - 1);
      const double x = s - k;
      const float* t = d + 2 + 2 * (levels_ + 1) + 2 * k;
      v += w * hermite(t[0], t[1], t[2], t[3], x);
      if (area) a += w * hermite_slope(t[0], t[1], t[2], t[3], x) * levels_ / (hi - lo);
    }
    if (area) *area = a;
    return v;
  }

  // The inverse of the interpolated level table: it is one piecewise cubic Hermite in t
  // (the corners' knots weighted), monotone, so a binary search finds H's cell and the
  // cell's cubic gives t; V = t^2 V_closed and dV/dH = 2 t V_closed / (dH/dt).
  double volume_from_level_table(const Corners& c, double H, double* area) const {
    // Knot i of the interpolated level (as in level_up) and, for the cell [i, i + 1], its
    // slopes per table step at both ends (the gradient term is linear across the cell).
    auto knot = [&](int i) {
      double g = 0, cu = 0;
      for (int k = 0; k < c.n; ++k) {
        const float* n = level_at(c.c[k].node, i);
        g += c.c[k].weight * n[0];
        cu += c.c[k].weight * (n[2] * c.u.x() + n[3] * c.u.y() + n[4] * c.u.z());
      }
      return 0.5 * (c.l1 * g + cu);
    };
    if (area) *area = 0;
    if (H <= knot(0)) return 0;
    if (H >= knot(levels_)) return total_;
    int a = 0, b = levels_;  // knot(a) < H < knot(b)
    while (b - a > 1) {
      const int m = (a + b) / 2;
      (knot(m) <= H ? a : b) = m;
    }
    double d0 = 0, d1 = 0;
    for (int k = 0; k < c.n; ++k) {
      const float* n = level_at(c.c[k].node, a);
      const float* m = level_at(c.c[k].node, a + 1);
      // The linear parts' slope per cell: (u . dc - |u|_1 dG) / 2.
      const double lin = 0.5 * ((m[2] - n[2]) * c.u.x() + (m[3] - n[3]) * c.u.y() + (m[4] - n[4]) * c.u.z() -
                                c.l1 * (m[0] - n[0]));
      d0 += c.c[k].weight * (c.l1 * n[1] + lin);
      d1 += c.c[k].weight * (c.l1 * m[1] + lin);
    }
    const double h0 = knot(a), h1 = knot(b);
    const double x = hermite_root(h0, d0, h1, d1, H);
    const double t = (a + x) / levels_;
    if (area) {
      const double dh_dt = hermite_slope(h0, d0, h1, d1, x) * levels_;
      *area = dh_dt > 0 ? t_to_volume_slope(t) * total_ / dh_dt : 0;
    }
    return t_to_volume(t) * total_;
  }

  // The level table's coordinate t in [0, 1] for the volume fraction y = V / V_closed.
  // Round vessels: t = sqrt(y), nodes dense where the bottom (pointed or round) makes H
  // change fast. Others: y = 2 t^2 below t = 1/2 and 1 - 2 (1 - t)^2 above, dense at BOTH
  // ends: a flat top (a box's or cup's mouth, level upright) makes H(y) kinked within a
  // band of y of the tilt's order just below y = 1, which the top cells must resolve as
  // the bottom cells resolve the flat bottom's band.
  double volume_to_t(double y) const {
    if (round_) return std::sqrt(y);
    return y <= 0.5 ? std::sqrt(0.5 * y) : 1 - std::sqrt(0.5 * (1 - y));
  }
  double t_to_volume(double t) const {
    if (round_) return t * t;
    return t <= 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t);
  }
  double t_to_volume_slope(double t) const {
    if (round_) return 2 * t;
    return t <= 0.5 ? 4 * t : 4 * (1 - t);
  }

  // The grid cell i with square_[i] <= p < square_[i + 1] (the last for p = 1).
  int cell_of(double p) const {
    int i = bucket_cell_[static_cast<std::size_t>((p + 1) * 0.5 * buckets_)];
    while (i < grid_ - 2 && square_[i + 1] <= p) ++i;
    return i;
  }

  // The octahedral square coordinate of grid coordinate q in [-1, 1]: graded
  // quadratically towards 0 and +-1 (p = 2 q^2 for q <= 1/2, 1 - 2 (1 - q)^2 above, odd;
  // C1), so that the cells are smallest at the six axis directions -- upright, upside
  // down, and lying on each side -- where a box's (or an axis-aligned mesh's) faces are
  // level and V(u, H) is conical.
  static double warp(double q) {
    const double a = std::abs(q);
    return std::copysign(a <= 0.5 ? 2 * a * a : 1 - 2 * (1 - a) * (1 - a), q);
  }

  Vec3 node_up(int k) const {
    if (round_) {
      const double y = -1 + 2.0 * k / (grid_ - 1);
      return {std::sqrt(std::max(0.0, 1 - y * y)), y, 0};
    }
    return octahedron_point(square_[k % grid_], square_[k / grid_]).normalized();
  }

  Corners corners(const Vec3& u) const {
    Corners out{};
    if (round_) {
      const double g = (std::clamp(u.y(), -1.0, 1.0) + 1) * 0.5 * (grid_ - 1);
      const int i = std::min(static_cast<int>(g), grid_ - 2);
      const double x = g - i;
      out.c[0] = {i, 1 - x};
      out.c[1] = {i + 1, x};
      out.n = 2;
      return out;
    }
    const double l1 = std::abs(u.x()) + std::abs(u.y()) + std::abs(u.z());
    const double r1 = 1 / l1;
    double px = u.x() * r1, pz = u.z() * r1;  // the octahedron point's x and z
    if (u.y() < 0) {
      const double fx = (1 - std::abs(pz)) * (px < 0 ? -1 : 1);
      const double fz = (1 - std::abs(px)) * (pz < 0 ? -1 : 1);
      px = fx, pz = fz;
    }
    px = std::clamp(px, -1.0, 1.0), pz = std::clamp(pz, -1.0, 1.0);
    const int i = cell_of(px), j = cell_of(pz);
    // Weights bilinear in the square coordinates themselves (not the graded grid's), so
    // that within a cell the octahedron point, and the gradient term, are linear.
    const double x0 = square_[i], z0 = square_[j];
    const double x = std::clamp((px - x0) * inverse_width_[i], 0.0, 1.0);
    const double z = std::clamp((pz - z0) * inverse_width_[j], 0.0, 1.0);
    out.c[0] = {j * grid_ + i, (1 - x) * (1 - z)};
    out.c[1] = {j * grid_ + i + 1, x * (1 - z)};
    out.c[2] = {(j + 1) * grid_ + i, (1 - x) * z};
    out.c[3] = {(j + 1) * grid_ + i + 1, x * z};
    out.n = 4;
    out.l1 = l1;
    out.u = u;
    return out;
  }

  std::shared_ptr<const Vessel> exact_;
  bool round_;
  int grid_, levels_;
  int stride_ = 0;  // floats per node
  int nodes_ = 0;
  std::vector<float> levels_data_;  // octahedral: level-major (G, dG/dt, c) records
  // Octahedral grid: square coordinate of grid line i, and 1 / the width of cell i; the
  // cell of each of `buckets_` equal buckets' start over [-1, 1].
  std::vector<double> square_, inverse_width_;
  int buckets_ = 0;
  std::vector<int> bucket_cell_;
  double inverse_total_ = 1;
  double total_ = 0;
  std::vector<float> data_;
};

}  // namespace

TableError table_error(const Shape& table, const Shape& exact, int samples, unsigned seed) {
  // Random orientations and volumes; the level's error is measured as the volume it puts
  // under the surface, relative to the capacity at that orientation's upright (the scale
  // liquid is counted in); the volume's error directly.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-3.1416, 3.1416), unit(0, 1);
  const double scale = exact.capacity({});
  TableError e;
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const Orientation o{angle(rng), angle(rng), angle(rng)};
    const double vm = exact.capacity(o);
    const double V = unit(rng) * vm;
    const double err_h = std::abs(exact.volume(o, table.level(o, V)) - V) / scale;
    const double lo = exact.lowest(o), top = exact.pour_point(o).y();
    const double H = lo + unit(rng) * (top - lo);
    const double err_v = std::abs(table.volume(o, H) - exact.volume(o, H)) / scale;
    const double err_c = std::abs(table.capacity(o) - vm) / scale;
    e.max = std::max({e.max, err_h, err_v, err_c});
    sum += err_h + err_v;
  }
  e.mean = samples > 0 ? sum / (2.0 * samples) : 0;
  return e;
}

std::shared_ptr<const Shape> tabled_at(std::shared_ptr<const Shape> exact, int grid, int levels,
                                       std::size_t* bytes) {
  auto vessel = std::dynamic_pointer_cast<const Vessel>(exact);
  if (!vessel) throw GeometryError("tabled: only the engine's exact shapes can be tabled");
  if (grid < 2 || levels < 1) throw GeometryError("tabled: grid must be >= 2 and levels >= 1");
  auto t = std::make_shared<TabledShape>(vessel, grid, levels);
  if (bytes) *bytes = t->bytes();
  return t;
}

std::shared_ptr<const Shape> tabled(std::shared_ptr<const Shape> exact, double tolerance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    throw GeometryError("tabled: tolerance must be a finite number >= 0");
  auto vessel = std::dynamic_pointer_cast<const Vessel>(exact);
  // Below 1e-7 the tables' float storage alone would not do; exact is then the answer.
  if (!vessel || tolerance < 1e-7) return exact;
  const bool round = vessel->axisymmetric();
  // Round: 64 nodes over u.y and 16 levels, doubling both until 16 MB. Otherwise odd grids
  // (upright is a node), finer until the last that fits in 16 MB (121 x 121 x 48 levels).
  std::vector<std::pair<int, int>> steps;
  if (round) {
    for (int grid = 64, levels = 16; grid <= (1 << 20); grid *= 2, levels *= 2) steps.push_back({grid, levels});
  } else {
    steps = {{17, 32}, {33, 64}, {65, 64}, {97, 64}, {121, 48}};
  }
  for (const auto& [grid, levels] : steps) {
    const std::size_t nodes = round ? grid : static_cast<std::size_t>(grid) * grid;
    const std::size_t bytes = nodes * TabledShape::node_floats(round, levels) * sizeof(float);
    if (bytes > kMaxBytes) break;  // tables would not pay
    auto t = tabled_at(exact, grid, levels, nullptr);
    if (table_error(*t, *exact, 400, 1).max <= tolerance) return t;
  }
  return exact;
}

}  // namespace pourlab::geometry
