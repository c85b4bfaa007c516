// The `pour` scene (issue 8): one held vessel pivoting about the centre of its rim, upright
// until `start`, then tilted at `rate` deg/s about world z up to `to` deg and held there until
// `until` s -- the schedule of docs/reference/pour_sph_A.csv, so that its --trace can be
// compared with a full fluid solver's pour (tools/pour-compare, docs/pour-realism.md).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "scenes/held_cup.hpp"
#include "scenes/rim_pivot.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr const char* kKeys = "shape, fill, start, rate, to, until, pour, cd, slosh";

class PourScene : public Scene {
 public:
  explicit PourScene(SceneOptions& o) : world_(make_def(o)) {
    liquid::VesselDef cup = held_cup(o, "pour");
    const double upright = cup.shape->capacity(geometry::Orientation{});
    // 300 cc (the reference pour's), or the upright capacity when the vessel holds less
    // (hemisphere:r=5 holds 261.8 cc): the default always fits, as a given fill must.
    const double fill = o.number("fill", std::min(300.0, upright), 0.0, upright);
    start_ = o.number("start", 0.5, 0.0, 3600.0);
    rate_ = o.number("rate", 30.0, 1e-3, 1e5);
    to_ = o.number("to", 90.0, 0.0, 180.0);
    until_ = o.number("until", 5.5, 0.0, 3600.0);
    cup.pour = o.pour_model("weir");
    cup.discharge_coefficient = o.number("cd", liquid::kLipDischargeCoefficient, 1e-3, 2.0);
    // The pivot is the centre of the rim, which the reference cup turns about: the centroid
    // of the mouth polygon in the vessel frame, kept 30 cm up so the stream has room to fall.
    rim_centre_ = rim_centre(*cup.shape);
    cup.contents_cc = {fill};
    cup.pose = pose_at(0);
    cup_ = world_.add_vessel(cup);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override {
    return static_cast<std::uint64_t>(std::llround(until_ / world_.def().dt));
  }
  liquid::VesselId held() const override { return cup_; }
  void before_step(double t) override { world_.set_pose(cup_, pose_at(t)); }

 private:
  static liquid::WorldDef make_def(SceneOptions& o) {
    liquid::WorldDef d = liquid::default_world_def();
    d.slosh = read_slosh(o);
    return d;
  }
  double tilt_deg(double t) const { return std::clamp((t - start_) * rate_, 0.0, to_); }
  /// Rotated by tilt_deg(t) about world z (the mouth tips towards -x), the rim centre fixed.
  geometry::Pose pose_at(double t) const { return tipped_about_rim(tilt_deg(t) * kDegree, pivot_, rim_centre_); }

  liquid::World world_;
  liquid::VesselId cup_;
  geometry::Vec3 rim_centre_ = geometry::Vec3::Zero();  // vessel frame
  geometry::Vec3 pivot_{0.0, 30.0, 0.0};               // world: where the rim centre stays
  double start_ = 0.5, rate_ = 30, to_ = 90, until_ = 5.5;
};

}  // namespace

SceneInfo pour_scene_info() {
  return {"pour",
          "a held vessel (default cylinder:r=4,h=10 with 300 cc, or full when it holds less) turned about its rim centre: upright until "
          "start s, then rate deg/s up to to deg, held until until s; pour=weir|instant, cd = weir Cd, slosh=0|1 "
          "(docs/pour-realism.md)",
          kKeys, [](SceneOptions& o) -> std::unique_ptr<Scene> { return std::make_unique<PourScene>(o); }};
}

}  // namespace pourlab::scenes
