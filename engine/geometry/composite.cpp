// stack: composite vessels of analytic parts (see composite.hpp).
#include "geometry/composite.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "geometry/revolved.hpp"
#include "geometry/shape_string.hpp"

namespace pourlab::geometry {
namespace {

// Shoulders: where a round part is wider than the round part standing on it, its top
// annulus is open to the inside and, with the parts' walls alone, would have no wall above
// it. The lower part's wall closes it the way a box's bottom is closed: its outer body goes
// T higher (a frustum's side continued; a bowl gets a ring of its outer radius). The upper
// part's outer body then overlaps that extension over [joint, joint + T]; the overlap -- a
// frustum, the narrower of the two there -- is recorded so that v+ counts it once. A joint
// where the two outer bodies cross inside that band, or a box part, keeps no shoulder wall.
void add_shoulder_walls(VesselParts& out, const std::vector<double>& walls) {
  std::unique_ptr<ConvexPart> ring;
  for (std::size_t i = 0; i + 1 < out.cavity.size(); ++i) {
    const auto* lc = dynamic_cast<const RevolvedPart*>(out.cavity[i].get());
    const auto* uc = dynamic_cast<const RevolvedPart*>(out.cavity[i + 1].get());
    const auto* lo = dynamic_cast<const RevolvedPart*>(out.outer[i].get());
    const auto* uo = dynamic_cast<const RevolvedPart*>(out.outer[i + 1].get());
    if (!lc || !uc || !lo || !uo) continue;
    const double y = lc->top(), T = walls[i];
    const double tol = 1e-9 * std::max(1.0, lc->radius_at(y));
    if (!(T > 0) || !(uc->radius_at(uc->bottom()) < lc->radius_at(y) - tol)) continue;
    // The extension's radius over [y, y + T], and the band both outer bodies share.
    const double e0 = lo->radius_at(y);
    const double e1 = lc->is_bowl() ? e0 : lo->radius_at(y + T);
    const double top = std::min(y + T, uo->top());
    const double f = (top - y) / T;  // the extension's radius at `top` by interpolation
    const double et = e0 + f * (e1 - e0);
    const double u0 = uo->radius_at(y), ut = uo->radius_at(top);
    if (!(e1 > 0)) continue;  // a cone closing within T: leave the shoulder as it is
    std::unique_ptr<ConvexPart> overlap;
    if (u0 <= e0 && ut <= et) overlap = std::make_unique<RevolvedPart>(RevolvedPart::frustum(y, top, u0, ut));
    else if (u0 >= e0 && ut >= et) overlap = std::make_unique<RevolvedPart>(RevolvedPart::frustum(y, top, e0, et));
    else continue;
    if (lc->is_bowl()) ring = std::make_unique<RevolvedPart>(RevolvedPart::frustum(y, y + T, e0, e0));
    else
      out.outer[i] = std::make_unique<RevolvedPart>(
          RevolvedPart::frustum(lo->bottom(), y + T, lo->radius_at(lo->bottom()), e1));
    out.outer_overlap.push_back(std::move(overlap));
  }
  // A bowl is only ever the bottom part; its ring goes right after it, so that the top
  // part's outer body stays the last one (drawn open at the mouth).
  if (ring) out.outer.insert(out.outer.begin() + 1, std::move(ring));
}

}  // namespace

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
  std::vector<double> walls;  // per part
  out.describe = "stack:";
  out.axisymmetric = true;
  for (std::size_t i = 0; i < items.size(); ++i) {
    VesselParts p = analytic_parts(items[i], spec, Placement{dy[i] - mid, i == 0});
    if (i == 0) out.bottom = p.bottom;
    out.top = p.top;
    out.describe += (i ? ";" : "") + p.describe;
    walls.push_back(p.wall);
    for (auto& c : p.cavity) out.cavity.push_back(std::move(c));
    for (auto& c : p.outer) out.outer.push_back(std::move(c));
    out.mouth = std::move(p.mouth);
    out.axisymmetric = out.axisymmetric && p.axisymmetric;
  }
  if (!out.outer.empty() && out.outer.size() != out.cavity.size())
    throw GeometryError(where + ": give every part of a stack a wall, or none");
  if (!out.outer.empty()) add_shoulder_walls(out, walls);
  return out;
}

}  // namespace pourlab::geometry
