// A flowing body's step (flow_body.hpp; docs/flow.md derives the scheme and its stability
// condition): sub-steps of a first-order finite-volume scheme for the shallow-water
// equations, whose mass moves in whole quanta.
#include "liquid/flow_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace pourlab::liquid {

namespace {

/// What crosses one face in a sub-step, per unit width and time: mass (cm^2/s, + along the
/// face's axis), the normal momentum flux as each side sees it (they differ by the
/// hydrostatic reconstruction's correction where the beds differ) and the tangential.
struct FaceFlux {
  double mass = 0, normal_l = 0, normal_r = 0, tangential = 0;
};

/// One side of a face: depth, bed, the velocity normal to the face (+ along its axis) and
/// along it, and sqrt(g h).
struct Side {
  double h, b, un, ut, c;
};

/// The HLL flux (Harten, Lax and van Leer 1983) between l and r with the hydrostatic
/// reconstruction (Audusse et al. 2004): both depths are cut to the higher bed,
/// h* = max(0, h + b - max(bl, br)), the flux is taken between the cut states, and each
/// side's normal flux gets back the pressure of the part cut off, g (h^2 - h*^2) / 2, which is
/// what keeps a lake at rest over a step at rest and makes a dry bed higher than the water a
/// wall. The wave speeds are Toro's two-rarefaction estimates ("Shock-Capturing Methods for
/// Free-Surface Shallow Flows", 2001), and against a dry side the exact front speed u + 2c:
/// with Rusanov's single speed max(|u| + c) the front of a dam break on a dry bed lagged
/// Ritter's by 13-16 % at every grid size (docs/flow.md). The tangential velocity is carried
/// upwind by the mass flux.
[[gnu::always_inline]] inline FaceFlux hll(const Side& l, const Side& r, double g) {
  FaceFlux f;
  double hl = l.h, hr = r.h, cl = l.c, cr = r.c;
  if (l.b != r.b) {
    const double top = std::max(l.b, r.b);
    hl = std::max(0.0, l.h + l.b - top);
    hr = std::max(0.0, r.h + r.b - top);
    cl = std::sqrt(g * hl);
    cr = std::sqrt(g * hr);
  }
  if (hl == 0.0 && hr == 0.0) {
    f.normal_l = 0.5 * g * l.h * l.h;
    f.normal_r = 0.5 * g * r.h * r.h;
    return f;
  }
  double sl, sr;
  if (hr == 0.0) {
    sl = l.un - cl;
    sr = l.un + 2.0 * cl;
  } else if (hl == 0.0) {
    sl = r.un - 2.0 * cr;
    sr = r.un + cr;
  } else {
    const double us = 0.5 * (l.un + r.un) + cl - cr;
    const double cs = 0.5 * (cl + cr) + 0.25 * (l.un - r.un);
    sl = std::min(l.un - cl, us - cs);
    sr = std::max(r.un + cr, us + cs);
  }
  const double ql = hl * l.un, qr = hr * r.un;
  const double nl = ql * l.un + 0.5 * g * hl * hl, nr = qr * r.un + 0.5 * g * hr * hr;
  double n;
  if (sl >= 0.0) {
    f.mass = ql;
    n = nl;
  } else if (sr <= 0.0) {
    f.mass = qr;
    n = nr;
  } else {
    const double k = 1.0 / (sr - sl);
    f.mass = (sr * ql - sl * qr + sl * sr * (hr - hl)) * k;
    n = (sr * nl - sl * nr + sl * sr * (qr - ql)) * k;
  }
  f.normal_l = n + 0.5 * g * (l.h * l.h - hl * hl);
  f.normal_r = n + 0.5 * g * (r.h * r.h - hr * hr);
  f.tangential = f.mass > 0.0 ? f.mass * l.ut : f.mass * r.ut;
  return f;
}

/// A wall: the mirror state (the same depth, the normal velocity reversed) on the far side,
/// so no mass crosses (0.5 (h u - h u) is exactly 0) and the pressure holds the liquid.
/// `outward` is +1 for a wall beyond the cell along the axis, -1 before it.
FaceFlux wall(const Side& s, double g, double outward) {
  const Side m{s.h, s.b, -s.un, s.ut, s.c};
  FaceFlux f = outward > 0 ? hll(s, m, g) : hll(m, s, g);
  f.mass = 0.0;
  f.tangential = 0.0;
  f.normal_l = f.normal_r = outward > 0 ? f.normal_l : f.normal_r;
  return f;
}

/// A brink: the basin's edge where the liquid falls freely. Over a free overfall the flow
/// turns critical (Froude number 1) at the edge: with the specific energy
/// E = h + u^2 / (2 g) of the edge cell (u its velocity towards the edge, if any), the
/// depth there is h_b = 2 E / 3 and the speed sqrt(g h_b) -- the broad-crested weir's
/// section (docs/flow.md, "Weir"). A supercritical flow (u >= sqrt(g h)) leaves as it is.
/// The momentum it carries out is that flux times the cell's velocity towards the edge plus
/// the pressure of the brink's depth, g h_b^2 / 2: a uniform critical flow passes unchanged,
/// and liquid at rest by the edge is drawn towards it.
FaceFlux brink(const Side& s, double g, double outward) {
  FaceFlux f;
  const double un = outward * s.un;  // towards the edge
  if (s.h < kBodyDryDepth) {
    f.normal_l = f.normal_r = 0.5 * g * s.h * s.h;
    return f;
  }
  const double towards = std::max(un, 0.0);
  double hb = s.h, ub = towards;
  if (towards * towards < g * s.h) {
    hb = (2.0 / 3.0) * (s.h + towards * towards / (2.0 * g));
    ub = std::sqrt(g * hb);
  }
  const double out = hb * ub;
  f.mass = outward * out;
  f.normal_l = f.normal_r = out * towards + 0.5 * g * hb * hb;
  f.tangential = f.mass * s.ut;
  return f;
}

Quanta to_face_quanta(double mass, double width_dt) {
  // Rounded half up (floor, not llround: a call per face at 128 x 128); any fixed rule
  // keeps the ledger exact, since each face's quanta leave one cell for the other.
  return static_cast<Quanta>(std::floor(mass * width_dt * static_cast<double>(kQuantaPerCc) + 0.5));
}

/// floor(a * b / c) for 0 <= a, b and c > 0, without overflow.
Quanta mul_div(Quanta a, Quanta b, Quanta c) {
  return static_cast<Quanta>(static_cast<__int128>(a) * b / c);
}

class SubStep {
 public:
  SubStep(FlowBody& b, double g, std::vector<Quanta>& drained) : b_(b), g_(g), drained_(drained) {}

  /// The cells' depths and velocities; returns a_x + a_z, the largest |u| + c and |w| + c.
  double read_cells() {
    const std::size_t n = b_.total.size();
    double ax = 0, az = 0;
    for (std::size_t c = 0; c < n; ++c) {
      const double h = b_.depth(c), cw = std::sqrt(g_ * h);
      b_.h[c] = h;
      b_.celerity[c] = cw;
      if (h < kBodyDryDepth) {
        b_.u[c] = b_.w[c] = 0.0;
        ax = std::max(ax, cw);
        az = std::max(az, cw);
        continue;
      }
      const double u = b_.hu[c] / h, w = b_.hw[c] / h;
      b_.u[c] = u;
      b_.w[c] = w;
      ax = std::max(ax, std::abs(u) + cw);
      az = std::max(az, std::abs(w) + cw);
    }
    return ax + az;
  }

  void run(double dt) {
    faces();
    move_mass(dt);
    move_momentum(dt);
  }

 private:
  Side x_side(std::size_t c) const { return {b_.h[c], b_.bed[c], b_.u[c], b_.w[c], b_.celerity[c]}; }
  Side z_side(std::size_t c) const { return {b_.h[c], b_.bed[c], b_.w[c], b_.u[c], b_.celerity[c]}; }
  void store(std::vector<double>& to, std::size_t f, const FaceFlux& x) {
    double* p = &to[4 * f];
    p[0] = x.mass;
    p[1] = x.normal_l;
    p[2] = x.normal_r;
    p[3] = x.tangential;
  }

  /// Every face's flux: between two open cells, a wall, or a brink on an outflow side.
  void faces() {
    const int nx = b_.nx, nz = b_.nz;
    for (int j = 0; j < nz; ++j) {
      for (int i = 0; i <= nx; ++i) {
        const std::size_t f = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx + 1) * j;
        if (b_.all_open && i > 0 && i < nx) {  // the usual face: between two cells of the basin
          store(b_.fx, f, hll(x_side(b_.cell_index(i - 1, j)), x_side(b_.cell_index(i, j)), g_));
          continue;
        }
        const bool l_open = i > 0 && b_.open[b_.cell_index(i - 1, j)];
        const bool r_open = i < nx && b_.open[b_.cell_index(i, j)];
        FaceFlux x;
        if (l_open && r_open) {
          x = hll(x_side(b_.cell_index(i - 1, j)), x_side(b_.cell_index(i, j)), g_);
        } else if (l_open) {
          const Side s = x_side(b_.cell_index(i - 1, j));
          x = (i == nx && b_.outflow[static_cast<int>(BodySide::x_max)]) ? brink(s, g_, 1.0) : wall(s, g_, 1.0);
        } else if (r_open) {
          const Side s = x_side(b_.cell_index(i, j));
          x = (i == 0 && b_.outflow[static_cast<int>(BodySide::x_min)]) ? brink(s, g_, -1.0) : wall(s, g_, -1.0);
        }
        store(b_.fx, f, x);
      }
    }
    for (int j = 0; j <= nz; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
        if (b_.all_open && j > 0 && j < nz) {
          store(b_.fz, f, hll(z_side(b_.cell_index(i, j - 1)), z_side(b_.cell_index(i, j)), g_));
          continue;
        }
        const bool l_open = j > 0 && b_.open[b_.cell_index(i, j - 1)];
        const bool r_open = j < nz && b_.open[b_.cell_index(i, j)];
        FaceFlux z;
        if (l_open && r_open) {
          z = hll(z_side(b_.cell_index(i, j - 1)), z_side(b_.cell_index(i, j)), g_);
        } else if (l_open) {
          const Side s = z_side(b_.cell_index(i, j - 1));
          z = (j == nz && b_.outflow[static_cast<int>(BodySide::z_max)]) ? brink(s, g_, 1.0) : wall(s, g_, 1.0);
        } else if (r_open) {
          const Side s = z_side(b_.cell_index(i, j));
          z = (j == 0 && b_.outflow[static_cast<int>(BodySide::z_min)]) ? brink(s, g_, -1.0) : wall(s, g_, -1.0);
        }
        store(b_.fz, f, z);
      }
    }
  }

  /// Rounds each face's mass to quanta, scales a donor's outgoing faces down together where
  /// they would take more than it holds, and moves the quanta (per kind in proportion to
  /// the donor's contents at the start of the sub-step). Exact: every quantum leaves one
  /// account for another.
  void move_mass(double dt) {
    const int nx = b_.nx, nz = b_.nz;
    const double width_dt = b_.cell * dt;
    std::fill(b_.out.begin(), b_.out.end(), 0);
    // Each face's quanta, and its donor's sum: the cell on the side the mass leaves (none
    // for a brink's outside).
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i <= nx; ++i) {
        const std::size_t f = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx + 1) * j;
        const Quanta m = to_face_quanta(b_.fx[4 * f], width_dt);
        b_.mx[f] = m;
        if (m > 0 && i > 0) b_.out[b_.cell_index(i - 1, j)] += m;
        if (m < 0 && i < nx) b_.out[b_.cell_index(i, j)] -= m;
      }
    for (int j = 0; j <= nz; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t f = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
        const Quanta m = to_face_quanta(b_.fz[4 * f], width_dt);
        b_.mz[f] = m;
        if (m > 0 && j > 0) b_.out[b_.cell_index(i, j - 1)] += m;
        if (m < 0 && j < nz) b_.out[b_.cell_index(i, j)] -= m;
      }
    // Scale where a donor would go below zero (a front or a draining cell).
    bool short_of = false;
    for (std::size_t c = 0; c < b_.out.size(); ++c) short_of |= b_.out[c] > b_.total[c];
    if (short_of) scale_faces();
    if (b_.kinds == 1) {
      move_one_kind();
    } else {
      move_kinds();
    }
  }

  void scale_faces() {
    const int nx = b_.nx, nz = b_.nz;
    const auto scale = [&](Quanta& m, std::size_t donor) {
      const Quanta want = b_.out[donor], have = b_.total[donor];
      if (want <= have) return;
      m = m > 0 ? mul_div(m, have, want) : -mul_div(-m, have, want);
    };
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i <= nx; ++i) {
        Quanta& m = b_.mx[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx + 1) * j];
        if (m > 0 && i > 0) scale(m, b_.cell_index(i - 1, j));
        if (m < 0 && i < nx) scale(m, b_.cell_index(i, j));
      }
    for (int j = 0; j <= nz; ++j)
      for (int i = 0; i < nx; ++i) {
        Quanta& m = b_.mz[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j];
        if (m > 0 && j > 0) scale(m, b_.cell_index(i, j - 1));
        if (m < 0 && j < nz) scale(m, b_.cell_index(i, j));
      }
  }

  /// The faces of cell (i, j) in a fixed order -- left, right, below, above -- as
  /// (the face's quanta, +1 if positive quanta leave the cell, the neighbour or -1).
  template <class F>
  void for_faces(int i, int j, F&& f) {
    const int nx = b_.nx, nz = b_.nz;
    const std::size_t row = static_cast<std::size_t>(nx + 1) * j;
    f(b_.mx[static_cast<std::size_t>(i) + row], -1, i > 0 ? static_cast<long>(b_.cell_index(i - 1, j)) : -1);
    f(b_.mx[static_cast<std::size_t>(i) + 1 + row], 1, i + 1 < nx ? static_cast<long>(b_.cell_index(i + 1, j)) : -1);
    f(b_.mz[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j], -1,
      j > 0 ? static_cast<long>(b_.cell_index(i, j - 1)) : -1);
    f(b_.mz[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * (j + 1)], 1,
      j + 1 < nz ? static_cast<long>(b_.cell_index(i, j + 1)) : -1);
  }

  void move_one_kind() {
    // Signed face by face: a positive face's quanta go from the cell before it to the one
    // after, a negative one's back. Beyond the grid's edge (only a brink lets mass through
    // there) they are drained. No cell passes below zero even between two faces: all it
    // gives is at most what it holds (the scaling above).
    std::vector<Quanta>& total = b_.total;
    const int nx = b_.nx, nz = b_.nz;
    Quanta out = 0;
    for (int j = 0; j < nz; ++j) {
      const std::size_t row = static_cast<std::size_t>(nx + 1) * j;
      const std::size_t first = b_.cell_index(0, j);
      for (int i = 1; i < nx; ++i) {
        const Quanta m = b_.mx[row + static_cast<std::size_t>(i)];
        total[first + static_cast<std::size_t>(i) - 1] -= m;
        total[first + static_cast<std::size_t>(i)] += m;
      }
      const Quanta lo = b_.mx[row], hi = b_.mx[row + static_cast<std::size_t>(nx)];
      total[first] += lo;  // lo <= 0: only a brink passes mass, outwards
      total[first + static_cast<std::size_t>(nx) - 1] -= hi;
      out += hi - lo;
    }
    for (int j = 1; j < nz; ++j)
      for (int i = 0; i < nx; ++i) {
        const Quanta m = b_.mz[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j];
        total[b_.cell_index(i, j - 1)] -= m;
        total[b_.cell_index(i, j)] += m;
      }
    for (int i = 0; i < nx; ++i) {
      const Quanta lo = b_.mz[static_cast<std::size_t>(i)];
      const Quanta hi = b_.mz[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * nz];
      total[b_.cell_index(i, 0)] += lo;
      total[b_.cell_index(i, nz - 1)] -= hi;
      out += hi - lo;
    }
    drained_[0] += out;
    b_.outflow_by_kind[0] += out;
    // q is total with one kind: step_flow_body copies it back once a step.
  }

  void move_kinds() {
    const std::size_t nk = b_.kinds;
    // The donors' contents at the start: each face's kinds are split from these, so a
    // cell's receipts this sub-step never count as something it can give.
    start_ = b_.q;
    start_total_ = b_.total;
    for (int j = 0; j < b_.nz; ++j)
      for (int i = 0; i < b_.nx; ++i) {
        const std::size_t c = b_.cell_index(i, j);
        if (!b_.open[c] || start_total_[c] == 0) continue;
        // The cell's outgoing faces each take floor(m * q_k / total) of kind k; the few
        // quanta that leaves of each kind's share go out with its last outgoing face, so
        // no kind gives more than it had (sum of floors <= its share <= q_k).
        const Quanta have = start_total_[c];
        Quanta leaving_total = 0;
        share_.assign(nk, 0);
        for_faces(i, j, [&](Quanta m, int sign, long) { leaving_total += std::max<Quanta>(0, sign * m); });
        if (leaving_total == 0) continue;
        // The cell's split of all it gives, per kind (floor plus the largest remainders).
        Quanta given = 0;
        for (std::size_t k = 0; k < nk; ++k) {
          share_[k] = mul_div(leaving_total, start_[c * nk + k], have);
          given += share_[k];
        }
        for (std::size_t k = 0; given < leaving_total && k < nk; ++k) {
          if (share_[k] < start_[c * nk + k]) {
            ++share_[k];
            ++given;
          }
        }
        left_ = share_;
        int faces_left = 0;
        for_faces(i, j, [&](Quanta m, int sign, long) { faces_left += sign * m > 0; });
        for_faces(i, j, [&](Quanta m, int sign, long other) {
          const Quanta leaving = sign * m;
          if (leaving <= 0) return;
          const bool last = --faces_left == 0;
          for (std::size_t k = 0; k < nk; ++k) {
            const Quanta part = last ? left_[k] : mul_div(leaving, share_[k], leaving_total);
            if (part == 0) continue;
            left_[k] -= part;
            b_.q[c * nk + k] -= part;
            b_.total[c] -= part;
            if (other >= 0) {
              b_.q[static_cast<std::size_t>(other) * nk + k] += part;
              b_.total[static_cast<std::size_t>(other)] += part;
            } else {
              drained_[k] += part;
              b_.outflow_by_kind[k] += part;
            }
          }
        });
      }
  }

  /// Momentum: the divergence of the faces' momentum fluxes; then a cell gone dry loses its
  /// momentum and no speed passes kBodyMaxSpeed.
  void move_momentum(double dt) {
    const int nx = b_.nx;
    const double k = dt / b_.cell;
    for (int j = 0; j < b_.nz; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = b_.cell_index(i, j);
        if (!b_.open[c]) continue;
        const double* l = &b_.fx[4 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(nx + 1) * j)];
        const double* r = l + 4;
        const double* lo = &b_.fz[4 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j)];
        const double* hi = &b_.fz[4 * (static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * (j + 1))];
        // A face's normal_l is what the cell before it sees, normal_r the cell after it.
        double hu = b_.hu[c] - k * (r[1] - l[2]) - k * (hi[3] - lo[3]);
        double hw = b_.hw[c] - k * (hi[1] - lo[2]) - k * (r[3] - l[3]);
        const double h = b_.depth(c);
        if (h < kBodyDryDepth) {
          hu = hw = 0.0;
        } else {
          cap_speed(hu, hw, h);
        }
        b_.hu[c] = hu;
        b_.hw[c] = hw;
      }
  }

  FlowBody& b_;
  double g_;
  std::vector<Quanta>& drained_;
  std::vector<Quanta> start_, start_total_, share_, left_;
};

void add_inflows(FlowBody& b, std::vector<Quanta>& emitted) {
  for (FlowBody::Inflow& in : b.inflows) {
    if (!in.def.on || in.per_step == 0 || in.cells.empty()) continue;
    // Split evenly; the remainder quanta to the first cells, so it is exact every step.
    const auto n = static_cast<Quanta>(in.cells.size());
    const Quanta each = in.per_step / n, extra = in.per_step % n;
    for (std::size_t s = 0; s < in.cells.size(); ++s) {
      const Quanta add = each + (static_cast<Quanta>(s) < extra ? 1 : 0);
      const std::size_t c = in.cells[s];
      b.q[c * b.kinds + in.def.kind] += add;
      b.total[c] += add;
    }
    emitted[in.def.kind] += in.per_step;
    b.inflow_by_kind[in.def.kind] += in.per_step;
  }
}

}  // namespace

long FlowBody::cell_at(double x, double z) const {
  const double fi = std::floor((x - def.origin.x()) / cell), fj = std::floor((z - def.origin.z()) / cell);
  if (!(fi >= 0 && fj >= 0 && fi < nx && fj < nz)) return -1;
  const std::size_t c = cell_index(static_cast<int>(fi), static_cast<int>(fj));
  return open[c] ? static_cast<long>(c) : -1;
}

void FlowBody::add_kind() {
  const std::size_t cells = total.size();
  std::vector<Quanta> nq(cells * (kinds + 1), 0);
  for (std::size_t c = 0; c < cells; ++c)
    for (std::size_t k = 0; k < kinds; ++k) nq[c * (kinds + 1) + k] = q[c * kinds + k];
  q = std::move(nq);
  ++kinds;
  inflow_by_kind.push_back(0);
  outflow_by_kind.push_back(0);
  caught_by_kind.push_back(0);
  drawn_by_kind.push_back(0);
}

void FlowBody::find_top() {
  double t = -1e300;
  for (std::size_t c = 0; c < total.size(); ++c)
    if (open[c]) t = std::max(t, bed[c] + depth(c));
  top = def.origin.y() + t;
}

FlowBody make_flow_body(const BodyDef& def, std::size_t kinds, double dt, std::vector<Quanta>& initial) {
  FlowBody b;
  b.def = def;
  b.nx = def.nx;
  b.nz = def.nz;
  b.cell = def.cell;
  b.area = def.cell * def.cell;
  b.kinds = kinds;
  const std::size_t n = static_cast<std::size_t>(def.nx) * static_cast<std::size_t>(def.nz);
  b.open.assign(n, 1);
  b.bed = def.bed.empty() ? std::vector<double>(n, 0.0) : def.bed;
  const auto centre = [&](int i, int j) {
    return std::pair{def.origin.x() + (i + 0.5) * def.cell, def.origin.z() + (j + 0.5) * def.cell};
  };
  if (def.round) {
    const double ax = 0.5 * def.nx * def.cell, az = 0.5 * def.nz * def.cell;
    for (int j = 0; j < def.nz; ++j)
      for (int i = 0; i < def.nx; ++i) {
        const auto [x, z] = centre(i, j);
        const double dx = (x - def.origin.x() - ax) / ax, dz = (z - def.origin.z() - az) / az;
        b.open[b.cell_index(i, j)] = dx * dx + dz * dz <= 1.0 ? 1 : 0;
      }
  }
  const auto inside = [&](const BodyRegion& r, int i, int j) {
    const auto [x, z] = centre(i, j);
    return x >= r.x0 && x <= r.x1 && z >= r.z0 && z <= r.z1;
  };
  b.q.assign(n * kinds, 0);
  b.total.assign(n, 0);
  b.hu.assign(n, 0.0);
  b.hw.assign(n, 0.0);
  for (const BodyFill& f : def.contents)
    for (int j = 0; j < def.nz; ++j)
      for (int i = 0; i < def.nx; ++i) {
        const std::size_t c = b.cell_index(i, j);
        if (!b.open[c] || !inside(f.where, i, j)) continue;
        const double depth = f.level - b.bed[c];
        if (depth <= 0.0) continue;
        // Liquid already there (an earlier fill) is topped up to the level, not added to.
        const Quanta want = to_quanta(depth * b.area);
        if (want <= b.total[c]) continue;
        const Quanta add = want - b.total[c];
        b.q[c * kinds + f.kind] += add;
        b.total[c] += add;
        initial[f.kind] += add;
      }
  for (const BodyOutflow& o : def.outflows) b.outflow[static_cast<int>(o.side)] = true;
  for (const BodyInflow& in : def.inflows) {
    FlowBody::Inflow s;
    s.def = in;
    for (int j = 0; j < def.nz; ++j)
      for (int i = 0; i < def.nx; ++i)
        if (b.open[b.cell_index(i, j)] && inside(in.where, i, j)) s.cells.push_back(static_cast<std::uint32_t>(b.cell_index(i, j)));
    s.per_step = to_quanta(in.rate_cc_s * dt);
    b.inflows.push_back(std::move(s));
  }
  b.inflow_by_kind.assign(kinds, 0);
  b.outflow_by_kind.assign(kinds, 0);
  b.caught_by_kind.assign(kinds, 0);
  b.drawn_by_kind.assign(kinds, 0);
  b.h.assign(n, 0.0);
  b.celerity.assign(n, 0.0);
  b.all_open = std::all_of(b.open.begin(), b.open.end(), [](std::uint8_t o) { return o != 0; });
  b.u.assign(n, 0.0);
  b.w.assign(n, 0.0);
  b.fx.assign(4 * static_cast<std::size_t>(def.nx + 1) * def.nz, 0.0);
  b.fz.assign(4 * static_cast<std::size_t>(def.nx) * (def.nz + 1), 0.0);
  b.mx.assign(static_cast<std::size_t>(def.nx + 1) * def.nz, 0);
  b.mz.assign(static_cast<std::size_t>(def.nx) * (def.nz + 1), 0);
  b.out.assign(n, 0);
  b.find_top();
  return b;
}

void step_flow_body(FlowBody& b, double dt, double g, std::vector<Quanta>& emitted, std::vector<Quanta>& drained) {
  add_inflows(b, emitted);
  SubStep s(b, g, drained);
  // The stability condition (docs/flow.md): dt_sub (a_x + a_z) <= kBodyCourant dx, a the
  // largest |u| + sqrt(g h) along each axis, read again before every sub-step; the rest of
  // the step is split into equal sub-steps of at most that, and the last takes exactly
  // what is left, so the sub-steps add up to dt.
  double left = dt;
  b.substeps = 0;
  for (;;) {
    const double a = s.read_cells();
    const double limit = a > 0.0 ? kBodyCourant * b.cell / a : left;
    const double parts = std::ceil(left / limit - 1e-12);
    const bool last = parts <= 1.0;
    const double sub = last ? left : left / parts;
    s.run(sub);
    ++b.substeps;
    if (last) break;
    left -= sub;
  }
  if (b.kinds == 1) b.q = b.total;
  b.find_top();
}

}  // namespace pourlab::liquid
