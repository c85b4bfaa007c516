// The pour models: instant (the paper) and the sharp-crested weir.
#include "liquid/pour_model.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::liquid {

PourOutput instant_outflow(const PourInput& in) {
  PourOutput out;
  out.volume_cc = std::max(0.0, in.excess_cc);
  return out;
}

PourOutput weir_outflow(const PourInput& in) {
  const auto& o = in.orientation;
  const double fy = in.shape->pour_point(o).y();
  // The surface just below the pour point: the area over which the excess stands.
  const double area = in.shape->surface_area(o, fy - 1e-6);
  if (!(area > 1e-6)) return instant_outflow(in);  // mouth down or sideways: it all goes
  PourOutput out;
  const double h = in.excess_cc / area;
  out.head_cm = h;
  // integral_0^h b(z) sqrt(h - z) dz with z = h (1 - s^2): = 2 h^1.5 integral_0^1 b s^2 ds,
  // smooth in s, so 8-point Gauss-Legendre on [0, 1] is plenty.
  static constexpr double kX[8] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355,
                                   0.4082826787521751, 0.5917173212478249, 0.7627662049581645,
                                   0.8983332387068134, 0.9801449282487681};
  static constexpr double kW[8] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436,
                                   0.1813418916891810, 0.1813418916891810, 0.1568533229389436,
                                   0.1111905172266872, 0.0506142681451881};
  double integral = 0;
  for (int i = 0; i < 8; ++i) {
    const double s = kX[i];
    integral += kW[i] * in.shape->lip_width(o, h * (1.0 - s * s)) * s * s;
  }
  const double q = in.discharge_coefficient * std::sqrt(2.0 * in.gravity) * 2.0 * std::pow(h, 1.5) * integral;
  out.volume_cc = std::clamp(q * in.dt, 0.0, in.excess_cc);
  // A lip that reports no width would hold the excess for ever; never let liquid hang.
  if (!(out.volume_cc > 0.0)) out.volume_cc = in.excess_cc;
  out.lip_speed = std::sqrt(in.gravity * h);
  return out;
}

PourOutput pour_outflow(PourModel model, const PourInput& in) {
  return model == PourModel::weir ? weir_outflow(in) : instant_outflow(in);
}

}  // namespace pourlab::liquid
