#pragma once
// Lip flow (issue 8): how fast a tilted vessel pours what it holds above its capacity.
//
// The paper pours the whole excess V - Vm in one step (17)-(18). Real water leaves over the
// lip at a finite rate set by the head h of liquid standing above the pour point F: the
// sharp-crested weir law (docs/model.md section 5) over a crest whose width at height z above F
// is the mouth's chord w(z) (geometry::Shape::lip_width: a circle's chord, a box's edge):
//
//   Q(h) = Cd sqrt(2 g) integral_0^h w(z) sqrt(h - z) dz.                              (W)
//
// The head is what the excess needs to stand above F inside the vessel closed by the plane
// of its mouth: h solves S(h) = V - Vm, where S(h) is the volume of that closed cavity
// between the levels F.y and F.y + h (the liquid piles up in the cavity, bounded by the
// walls and the mouth, not on a flat plane over F). The vessel's motion enters through
// Vm(t): tilting lowers the lip, which adds to the excess at dVm/dt; the model pours it
// back at Q. Nothing else is needed to reproduce a full fluid solver's pour of a 4 x 10 cm
// cup (docs/pour-realism.md): the lag behind the capacity curve, the late start (Q ~ h^2
// on a round lip, so the first 20 cc over capacity leave at a few cc/s) and the 80 cc
// still held at 90 degrees all follow from (W). The liquid's own inertia is small here:
// the first sloshing mode of a 4 cm cup has omega = sqrt(1.84 g / R) = 21 rad/s, so the
// surface settles in ~0.05 s and no lag term is added.
//
// Parameters (both physical, both with defaults):
// * Cd, the discharge coefficient. 0.58-0.62 for a textbook sharp crest with the head
//   measured far upstream. Our head is the *mean* height of the excess (a flat surface),
//   while a flowing surface slopes down to the lip, so the upstream head is higher than the
//   mean and the effective Cd is larger; kLipDischargeCoefficient is fitted to the reference
//   pour (the only fitted number; docs/pour-realism.md gives the fit and the textbook 0.6).
// * g, gravity (cm/s^2).
//
// Conservation: lip_outflow() returns an amount in [0, excess]; the caller moves exactly
// that from the vessel to particles, so the model can neither make nor lose liquid.
#include <array>
#include <optional>
#include <vector>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"

namespace pourlab::liquid {

// kLipDischargeCoefficient (liquid.hpp) is the Cd fitted to the reference pour
// (docs/pour-realism.md, tools/pour-compare).

struct LipFlowParams {
  double discharge_coefficient = kLipDischargeCoefficient;  // Cd of (W), > 0
  double gravity = 981.0;                                   // |g| (cm/s^2), > 0
  /// The liquid's kinematic viscosity (cm^2/s). Cd is fitted on water, so it holds water's
  /// own losses; a more viscous liquid pours through (W) in series with a viscous film
  /// (weir_discharge), which takes the viscosity beyond water's.
  double kinematic_viscosity = kWaterKinematicViscosity;
};

/// The liquid standing above the pour point at one orientation: S(dz), the volume of the
/// cavity closed by its mouth's plane between the levels F.y and F.y + dz, and its inverse.
/// Built from the shape's cavity mesh and rim (the Shape API clamps v at the pour point, so
/// it cannot give S). Construction splits the triangles once; each S is then a pass over the
/// few triangles that reach above F.y.
class LipHead {
 public:
  LipHead(const geometry::Shape& shape, const geometry::Orientation& o);
  /// S(dz) in cc: 0 for dz <= 0, non-decreasing, continuous.
  double volume(double dz) const;
  /// h with S(h) = excess (0 for excess <= 0). Past the closed cavity's top, the rest stands
  /// over the mouth's horizontal projection. Monotone in excess; never NaN.
  double head(double excess_cc) const;

 private:
  double closed_volume_below(double level) const;  // the closed cavity below world level
  geometry::Vec3 up_;             // world up in the vessel frame
  double pour_level_ = 0;         // F.y (world axes, relative to C)
  double top_ = 0;                // highest point of the closed cavity above F.y
  double spill_area_ = 0;         // horizontal projection of the mouth (cm^2), > 0
  double below_det_ = 0;          // sums over triangles wholly below F.y (see .cpp)
  geometry::Vec3 below_normals_ = geometry::Vec3::Zero();
  /// A triangle reaching above F.y, with its vertices' heights along up_ computed once
  /// here rather than in every one of the head solver's volume evaluations (the hot loop of
  /// a weir pour).
  struct UpperTriangle {
    std::array<geometry::Vec3, 3> vertex;
    std::array<double, 3> height;  // up_.dot(vertex[i])
  };
  std::vector<UpperTriangle> upper_;
  double base_volume_ = 0;        // closed_volume_below(F.y)
  double top_volume_ = 0;         // volume(top_), the bound of head()'s bracket
};

/// (W): the rate (cc/s) over the lip at head h (cm). 0 for h <= 0; non-decreasing in h.
/// The low-Reynolds correction: a liquid more viscous than water also has to run as a
/// film down the lip, and a gravity-driven film of thickness h carries q = g h^3 / (3 nu) per
/// unit width (Nusselt's film flow); the two in series, 1/Q = 1/Q_W + 1/Q_film with
/// Q_film = g w(h) h^3 / (3 (nu - nu_water)), so water pours exactly as (W) and honey (nu ~
/// 70 cm^2/s) at a few per cent of it (docs/slosh.md, "Liquid kinds").
double weir_discharge(const geometry::Shape& shape, const geometry::Orientation& o, double head_cm,
                      const LipFlowParams& params);

/// One fixed step of the overflow stage.
struct LipFlowStep {
  const geometry::Shape* shape = nullptr;
  geometry::Orientation orientation;  // at the end of the step
  /// At the start of the step. With it, the excess the step's tilt creates (Vm before minus
  /// Vm after) arrives linearly over the step instead of all at its start, which keeps the
  /// poured volume independent of dt to second order.
  std::optional<geometry::Orientation> previous_orientation;
  double excess_cc = 0;  // V + U - Vm at the end orientation, before this step's outflow
  double dt = 1.0 / 120.0;
  LipFlowParams params;
};

struct LipFlowResult {
  double volume_cc = 0;  // to pour this step, in [0, max(0, excess)]
  double head_cm = 0;    // head of the excess over the pour point
  double rate_cc_s = 0;  // Q at that head
};

/// Integrates dE/dt = (excess the tilt creates)/dt - Q(h(E)) over the step (4 midpoint
/// substeps; the orientation is held at the step's end) and returns what left.
LipFlowResult lip_outflow(const LipFlowStep& step);

}  // namespace pourlab::liquid
