#pragma once
// The grid of a flow scene's body (channel, dam; docs/flow.md): `--set length=`, `width=`,
// `cell=` read and checked once for both, the cells rounded to the nearest whole number.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "liquid/liquid.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {

/// Sets d.cell, d.nx, d.nz from the options (length along x, width along z, cm); throws
/// InputError naming the scene past 1024 cells along an axis.
inline void read_basin_grid(SceneOptions& o, const std::string& scene, double default_width, liquid::BodyDef& d) {
  const double length = o.number("length", 200.0, 1.0, 2000.0);
  const double width = o.number("width", default_width, 0.1, 2000.0);
  d.cell = o.number("cell", 1.0, 0.05, 100.0);
  d.nx = std::max(1, static_cast<int>(std::lround(length / d.cell)));
  d.nz = std::max(1, static_cast<int>(std::lround(width / d.cell)));
  if (d.nx > 1024 || d.nz > 1024)
    throw InputError(scene + " scene: length / cell and width / cell must be at most 1024 cells each");
}

}  // namespace pourlab::scenes
