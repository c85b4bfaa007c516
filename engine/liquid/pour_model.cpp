// The pour models: instant (the paper) and the sharp-crested weir.
#include "liquid/pour_model.hpp"

#include "liquid/lip_flow.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::liquid {

PourOutput instant_outflow(const PourInput& in) {
  PourOutput out;
  out.volume_cc = std::max(0.0, in.excess_cc);
  return out;
}

PourOutput weir_outflow(const PourInput& in) {
  LipFlowStep step;
  step.shape = in.shape;
  step.orientation = in.orientation;
  step.previous_orientation = in.previous_orientation;
  step.excess_cc = in.excess_cc;
  step.dt = in.dt;
  step.params.discharge_coefficient = in.discharge_coefficient;
  step.params.gravity = in.gravity;
  step.params.kinematic_viscosity = in.kinematic_viscosity;
  const LipFlowResult r = lip_outflow(step);
  PourOutput out;
  out.volume_cc = r.volume_cc;
  out.head_cm = r.head_cm;
  out.lip_speed = std::sqrt(in.gravity * r.head_cm);
  return out;
}

PourOutput pour_outflow(PourModel model, const PourInput& in) {
  return model == PourModel::weir ? weir_outflow(in) : instant_outflow(in);
}

}  // namespace pourlab::liquid
