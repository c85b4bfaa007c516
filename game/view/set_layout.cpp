// Where a scene set stands around the world (scene_builder.hpp, fit_set).
#include <algorithm>

#include "view/scene_builder.hpp"

namespace pourlab::view {

namespace {
// The counter reaches this far past every vessel and tap, and the splashback stands this
// far behind the taps (their risers stand between: set_build.cpp).
constexpr double kFrontMarginCm = 3, kBackMarginCm = 8, kBehindTapsCm = 24;
// The sink reaches this far to either side of the taps' mouths and in front and behind them.
constexpr double kSinkSideCm = 10, kSinkDepthCm = 9;
// The counter runs this far to either side of the floor's middle: beyond any picture's edge.
constexpr double kCounterHalfCm = 200;
}  // namespace

render::SetKind set_kind(std::string_view name) {
  if (name == "lab") return render::SetKind::lab;
  if (name == "kitchen") return render::SetKind::kitchen;
  return render::SetKind::none;
}

render::SetDraw fit_set(const liquid::World& world, std::string_view name, const render::Floor& floor,
                        const std::vector<Place>& places) {
  render::SetDraw s;
  s.kind = set_kind(name);
  if (s.kind == render::SetKind::none) return s;
  double front = -1e30, back = 1e30;
  for (std::size_t i = 0; i < world.vessel_count(); ++i) {
    const auto id = world.vessel_id(i);
    const double z = world.vessel(id).pose.position.z(), r = world.shape(id).radius();
    front = std::max(front, z + r);
    back = std::min(back, z - r - kBackMarginCm);
  }
  for (const auto& p : places) {  // a place lies on the counter: it reaches in front of it
    front = std::max(front, p.position.z() + p.radius);
    back = std::min(back, p.position.z() - p.radius - kBackMarginCm);
  }
  double sx0 = 1e30, sz0 = 1e30, sx1 = -1e30, sz1 = -1e30;
  for (std::size_t i = 0; i < world.tap_count(); ++i) {
    const auto t = world.tap(world.tap_id(i));
    front = std::max(front, t.position.z());
    back = std::min(back, t.position.z() - kBehindTapsCm);
    sx0 = std::min(sx0, t.position.x() - kSinkSideCm);
    sx1 = std::max(sx1, t.position.x() + kSinkSideCm);
    sz0 = std::min(sz0, t.position.z() - kSinkDepthCm);
    sz1 = std::max(sz1, t.position.z() + kSinkDepthCm);
  }
  if (front < back) front = back = floor.centre.y();  // nothing in the world: around the floor
  s.front_z = front + kFrontMarginCm;
  s.back_z = std::min(back, s.front_z - 30);
  s.x0 = floor.centre.x() - kCounterHalfCm;
  s.x1 = floor.centre.x() + kCounterHalfCm;
  // Under the taps, kept inside the counter top.
  if (sx0 < sx1) s.sink = {sx0, std::max(sz0, s.back_z + 4), sx1, std::min(sz1, s.front_z - 3)};
  return s;
}

}  // namespace pourlab::view
