// The `paper` scene: the experiment of docs/model.md section 4 with a scripted hand. A
// hemisphere (r = 5) catches from the tap (r = 3, 24 cc/s = 1 cc per frame at 24 frames/s),
// holds, moves over the 30 cm cube, pours into it by tilting, comes back upright and skims
// from the cube by dipping under its surface and lifting out again.
//
// Units follow the paper where it gives them: gravity 0.1 cm/frame^2 at 24 frames/s is
// 57.6 cm/s^2 (--set gravity=981 for the real thing), N = 10 per cc.
#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {


/// 0 before a, 1 after b, smooth (zero velocity at both ends) in between: a hand's move.
double ease(double t, double a, double b) {
  if (t <= a) return 0.0;
  if (t >= b) return 1.0;
  const double x = (t - a) / (b - a);
  return x * x * (3.0 - 2.0 * x);
}

std::shared_ptr<const geometry::Shape> shape(const std::string& spec) {
  try {
    return geometry::parse_shape(spec);
  } catch (const geometry::GeometryError& e) {
    throw InputError("paper scene: shape " + quote(spec) + ": " + e.what());
  }
}

class PaperScene : public Scene {
 public:
  explicit PaperScene(SceneOptions& o) : world_(make_def(o)) {
    liquid::VesselDef cube;
    cube.name = "cube";
    cube.shape = shape("box:w=30,h=30,d=30");
    cube.pose.position = liquid::Vec3(0, 15, 0);  // standing on the table at y = 0
    cube.contents_cc = {o.number("cube_cc", 30.0 * 30.0 * 12.0, 0.0, 27000.0)};
    cube_ = world_.add_vessel(cube);
    liquid::VesselDef cup;
    cup.name = "hemisphere";
    cup.shape = shape("hemisphere:r=5");
    cup.held = true;
    cup.pose.position = kCatch;
    cup.pour = o.pour_model("instant");
    cup_ = world_.add_vessel(cup);
    liquid::TapDef tap;
    tap.name = "tap";
    tap.position = kCatch + liquid::Vec3(0, 14, 0);
    tap.direction = liquid::Vec3(0, -1, 0);
    tap.radius = 3;
    tap.rate_cc_s = o.number("tap_cc_s", 24.0, 0.0, 1e4);
    tap.on = false;
    tap_ = world_.add_tap(tap);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override { return static_cast<std::uint64_t>(std::llround(18.0 / world_.def().dt)); }
  liquid::VesselId held() const override { return cup_; }

  void before_step(double t) override {
    world_.set_tap(tap_, t >= 0.5 && t < 4.0);  // catch
    // Hold under the tap to 5.5 s; over the cube by 7.5 s; tilt to 110 degrees by 9.5 s
    // (pour); upright again by 12 s; down into the cube's liquid by 14 s (skim); out by 17 s.
    const liquid::Vec3 over_cube(0, kCatch.y(), 0);
    liquid::Vec3 p = kCatch + ease(t, 5.5, 7.5) * (over_cube - kCatch);
    const double tilt = 110.0 * kDegree * (ease(t, 7.5, 9.5) - ease(t, 11.0, 12.0));
    p.y() += ease(t, 12.0, 14.0) * (kSkimY - kCatch.y()) - ease(t, 15.0, 17.0) * (kSkimY - kCatch.y());
    geometry::Pose pose;
    pose.position = p;
    pose.orientation.phi = tilt;
    world_.set_pose(cup_, pose);
  }

 private:
  static liquid::WorldDef make_def(SceneOptions& o) {
    liquid::WorldDef d = liquid::default_world_def();
    d.seed = o.seed();
    d.gravity = liquid::Vec3(0, -o.number("gravity", 57.6, 1.0, 1e4), 0);
    d.particles_per_cc = o.number("particles_per_cc", 10.0, 0.01, 1000.0);
    d.spread = o.number("spread", 0.0, 0.0, 1.0);
    d.slosh = read_slosh(o);
    d.has_floor = true;  // "particles below the fixed vessel are removed": they land on the table
    d.floor_height = 0.0;
    return d;
  }

  static inline const liquid::Vec3 kCatch{-22.0, 38.0, 0.0};  // the hemisphere's rim centre
  static constexpr double kSkimY = 9.0;  // rim 9 cm above the table: under the cube's surface

  liquid::World world_;
  liquid::VesselId cube_, cup_;
  liquid::TapId tap_;
};

std::unique_ptr<Scene> make_paper(SceneOptions& o) { return std::make_unique<PaperScene>(o); }

}  // namespace

SceneInfo paper_scene_info() {
  return {"paper",
          "the paper's experiment: a hemisphere catches from the tap, holds, pours into the cube, skims from it",
          "gravity, particles_per_cc, spread, pour, cube_cc, tap_cc_s, slosh", &make_paper};
}

}  // namespace pourlab::scenes
