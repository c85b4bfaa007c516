// The `carry` scene (issue 17): a held vessel, full, carried upright over `distance` cm along
// world x: still for 0.5 s, then accelerating at `accel` cm/s^2 for the first half of the way
// and braking at `accel` for the second, then held still for `hold` s. Its sloshing surface
// (docs/slosh.md) washes over the rim when the carry is hard; a gentle one spills nothing.
#include <algorithm>
#include <cmath>

#include "scenes/held_cup.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr const char* kKeys = "shape, fill, accel, distance, hold, pour, slosh";
constexpr double kStart = 0.5;  // s of rest before the carry, so the trace shows the still cup

class CarryScene : public Scene {
 public:
  explicit CarryScene(SceneOptions& o) : world_(table_world_def(o)) {
    liquid::VesselDef cup = held_cup(o, "carry");
    const double upright = cup.shape->capacity(geometry::Orientation{});
    // "Full": 90 % of what it holds upright (1 cm under the brim of the default cup).
    const double fill = o.number("fill", 0.9 * upright, 0.0, upright);
    accel_ = o.number("accel", 100.0, 1e-3, 1e5);
    distance_ = o.number("distance", 40.0, 0.0, 1e4);
    hold_ = o.number("hold", 3.0, 0.0, 3600.0);
    cup.pour = o.pour_model("weir");
    cup.discharge_coefficient = liquid::kLipDischargeCoefficient;
    cup.contents_cc = {fill};
    // Its lowest point 20 cm over the table, so what washes over lands there (spilled).
    start_ = geometry::Vec3(0.0, 20.0 - cup.shape->lowest({}), 0.0);
    cup.pose.position = start_;
    cup_ = world_.add_vessel(cup);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override {
    return static_cast<std::uint64_t>(std::llround((kStart + 2.0 * half_time() + hold_) / world_.def().dt));
  }
  liquid::VesselId held() const override { return cup_; }
  void before_step(double t) override {
    geometry::Pose p;
    p.position = start_ + geometry::Vec3(travelled(t), 0.0, 0.0);
    world_.set_pose(cup_, p);
  }

 private:
  /// Each half of the way at constant acceleration: d/2 = a T^2 / 2.
  double half_time() const { return std::sqrt(distance_ / accel_); }
  /// x along the way at time t: speeding up, then braking, then there.
  double travelled(double t) const {
    const double T = half_time(), u = t - kStart;
    if (u <= 0) return 0.0;
    if (u < T) return 0.5 * accel_ * u * u;
    if (u < 2 * T) {
      const double r = 2 * T - u;
      return distance_ - 0.5 * accel_ * r * r;
    }
    return distance_;
  }

  liquid::World world_;
  liquid::VesselId cup_;
  geometry::Vec3 start_ = geometry::Vec3::Zero();
  double accel_ = 100, distance_ = 40, hold_ = 3;
};

}  // namespace

SceneInfo carry_scene_info() {
  return {"carry",
          "a full held vessel (default cylinder:r=4,h=10 at 90 %) carried upright over distance cm, accelerating "
          "then braking at accel cm/s^2, then held hold s; its sloshing surface spills a hard carry (docs/slosh.md)",
          kKeys, [](SceneOptions& o) -> std::unique_ptr<Scene> { return std::make_unique<CarryScene>(o); }};
}

}  // namespace pourlab::scenes
