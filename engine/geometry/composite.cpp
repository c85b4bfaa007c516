// stack: composite vessels of analytic parts (see composite.hpp).
#include "geometry/composite.hpp"

#include <string>
#include <vector>

#include "geometry/shape_string.hpp"

namespace pourlab::geometry {

VesselParts stack_parts(std::string_view spec) {
  const std::string where(spec);
  std::string_view body = spec.substr(std::string_view("stack:").size());
  std::vector<std::string_view> items;
  while (true) {
    const std::size_t semi = body.find(';');
    items.push_back(body.substr(0, semi));
    if (semi == std::string_view::npos) break;
    body = body.substr(semi + 1);
  }
  if (items.size() < 2)
    throw GeometryError(where + ": a stack needs at least two parts separated by ';'");
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].starts_with("stack:")) throw GeometryError(where + ": stacks do not nest");
    if (i > 0 && items[i].starts_with("hemisphere"))
      throw GeometryError(where + ": a hemisphere can only be the bottom part of a stack");
    if (items[i].find(':') == std::string_view::npos)
      throw GeometryError(where + ": stack part '" + std::string(items[i]) +
                          "' is not an analytic shape (hemisphere, box, cylinder, frustum)");
  }
  // Pass 1: each part's height about its own centre; pass 2: placed, centred on the stack.
  std::vector<double> dy(items.size());
  double y = 0, first_bottom = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const VesselParts alone = analytic_parts(items[i], spec);
    if (i == 0) first_bottom = alone.bottom, y = alone.bottom;
    dy[i] = y - alone.bottom;
    y += alone.top - alone.bottom;
  }
  const double mid = 0.5 * (first_bottom + y);
  VesselParts out;
  out.describe = "stack:";
  out.axisymmetric = true;
  for (std::size_t i = 0; i < items.size(); ++i) {
    VesselParts p = analytic_parts(items[i], spec, Placement{dy[i] - mid, i == 0});
    if (i == 0) out.bottom = p.bottom;
    out.top = p.top;
    out.describe += (i ? ";" : "") + p.describe;
    for (auto& c : p.cavity) out.cavity.push_back(std::move(c));
    for (auto& c : p.outer) out.outer.push_back(std::move(c));
    out.mouth = std::move(p.mouth);
    out.axisymmetric = out.axisymmetric && p.axisymmetric;
  }
  if (!out.outer.empty() && out.outer.size() != out.cavity.size())
    throw GeometryError(where + ": give every part of a stack a wall, or none");
  return out;
}

}  // namespace pourlab::geometry
