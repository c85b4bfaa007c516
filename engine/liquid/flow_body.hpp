#pragma once
// A flowing body (issue 19; docs/flow.md): the shallow-water equations over a regular grid
// of square cells, solved by a first-order finite-volume scheme -- the HLL flux (Harten,
// Lax and van Leer 1983) with the hydrostatic reconstruction of Audusse et al. (2004, "A fast
// and stable well-balanced scheme with hydrostatic reconstruction for shallow water flows")
// at each face, so a lake at rest over an uneven bed stays at rest and a dry bed higher
// than the water is a wall. Private to engine/liquid; the world owns its bodies by value.
//
// The liquid is integer quanta per cell and kind (the ledger's unit): each sub-step's face
// fluxes are rounded to quanta and moved from one cell to the other, so a body neither
// makes nor loses a quantum, and a cell never gives more than it holds (a donor's outgoing
// faces are scaled down together when they would), so no depth is ever negative. The
// momenta (h u, h w) are doubles: they carry no liquid.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::liquid {

/// Depth (cm) below which a cell is dry: its momentum is dropped (a velocity from a
/// thousandth of a micron of water is noise over noise).
inline constexpr double kBodyDryDepth = 1e-4;
/// No depth-averaged speed exceeds this (cm/s; 10 m/s, far above any kitchen's or lab's
/// flow): a bound on the sub-steps a thin front can ask for.
inline constexpr double kBodyMaxSpeed = 1000.0;
/// Courant number of the sub-steps: dt_sub (a_x + a_z) / dx <= this, a = |u| + sqrt(g h)
/// over the cells (docs/flow.md, "Stability").
inline constexpr double kBodyCourant = 0.9;

/// Scales the momentum (hu, hw) of a cell h deep down to kBodyMaxSpeed if it is faster.
inline void cap_speed(double& hu, double& hw, double h) {
  const double s2 = hu * hu + hw * hw, cap = kBodyMaxSpeed * h;
  if (s2 > cap * cap) {
    const double f = cap / std::sqrt(s2);
    hu *= f;
    hw *= f;
  }
}

struct FlowBody {
  BodyDef def;        // as given, checked by World::add_body
  int nx = 0, nz = 0;
  double cell = 1.0, area = 1.0;  // cm, cm^2
  std::size_t kinds = 1;
  std::vector<std::uint8_t> open;  // per cell: 1 a cell of the basin, 0 a wall (round pots)
  bool all_open = true;            // no wall cells: every inner face is between two cells
  std::vector<double> bed;         // per cell: bed height above the floor (cm)
  std::vector<Quanta> q;           // [cell * kinds + kind]; invariant: sums to total per cell
  std::vector<Quanta> total;       // per cell
  std::vector<double> hu, hw;      // momentum per cell (cm^2/s)
  std::array<bool, 4> outflow{};   // per BodySide: its edge faces are a brink
  struct Inflow {
    BodyInflow def;
    std::vector<std::uint32_t> cells;  // the region's open cells, ascending
    Quanta per_step = 0;               // quanta a step at its rate
  };
  std::vector<Inflow> inflows;
  std::vector<Quanta> inflow_by_kind, outflow_by_kind;  // over the world's life
  std::vector<Quanta> caught_by_kind;                    // particles that joined it, ditto
  std::vector<Quanta> drawn_by_kind;                     // taken by vessels dipped in it, ditto
  int substeps = 0;                                      // the last step's
  double top = 0;  // world y of its highest surface (or bed where dry), after the last step

  // Scratch of a sub-step (not state: rebuilt every sub-step, left out of the hash).
  std::vector<double> h, celerity, u, w;  // per cell (celerity = sqrt(g h))
  std::vector<double> fx, fz;             // per face: 5 doubles (mass, normal and tangential
                                          //   momentum seen from each side)
  std::vector<Quanta> mx, mz;             // per face: quanta moved (+ along the axis)
  std::vector<Quanta> out;                // per cell: quanta its faces want to give

  std::size_t cell_index(int i, int j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j; }
  double depth(std::size_t c) const { return static_cast<double>(total[c]) * 1e-9 / area; }
  /// The cell over world (x, z), or -1 outside the grid or on a wall cell.
  long cell_at(double x, double z) const;
  void add_kind();
  /// Sets `top` from the cells (after a step, and when made).
  void find_top();
};

/// Builds a body from a checked definition: the mask, the bed and the initial contents
/// (Quanta per kind added to `initial`).
FlowBody make_flow_body(const BodyDef& def, std::size_t kinds, double dt, std::vector<Quanta>& initial);

/// Advances the body by dt under gravity g (cm/s^2, > 0, along -y) in as many sub-steps as
/// its stability condition asks; what leaves over its brinks is added to `drained` per kind
/// (and to its outflow_by_kind); its inflows' quanta to `emitted`.
void step_flow_body(FlowBody& b, double dt, double g, std::vector<Quanta>& emitted, std::vector<Quanta>& drained);

}  // namespace pourlab::liquid
