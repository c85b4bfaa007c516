#pragma once
// How much of a vessel's excess over its capacity leaves in one step (17)-(18). One small
// function per model behind pour_outflow_cc(), the only call the overflow stage makes, so a
// refined lip-flow model (issue 8) replaces one function without touching the stage.
#include <optional>

#include "geometry/geometry.hpp"
#include "liquid/liquid.hpp"

namespace pourlab::liquid {

struct PourInput {
  const geometry::Shape* shape = nullptr;
  geometry::Orientation orientation;
  std::optional<geometry::Orientation> previous_orientation;  // at the step's start (lip flow)
  double excess_cc = 0;          // V + U - Vm > 0
  double gravity = 981;          // |g| (cm/s^2)
  double dt = 1.0 / 120.0;
  double discharge_coefficient = 0.6;
  double kinematic_viscosity = kWaterKinematicViscosity;  // cm^2/s (lip_flow.hpp)
};

struct PourOutput {
  double volume_cc = 0;   // to pour this step, in [0, excess]
  double head_cm = 0;     // liquid height above the pour point (0 for instant)
  double lip_speed = 0;   // speed of the flow over the lip (cm/s): sqrt(g h)
};

/// The paper: the whole excess at once.
PourOutput instant_outflow(const PourInput& in);
/// Sharp-crested weir over a lip of width b(z) at height z above the pour point:
///   Q = Cd sqrt(2 g) integral_0^h b(z) sqrt(h - z) dz,
/// which for a rectangular lip is the textbook Cd (2/3) b sqrt(2 g) h^1.5: the lip flow
/// model of liquid/lip_flow.hpp (issue 8), with the head from the cavity closed by its mouth.
PourOutput weir_outflow(const PourInput& in);
/// Dispatch on the vessel's model.
PourOutput pour_outflow(PourModel model, const PourInput& in);

}  // namespace pourlab::liquid
