// The `bench` scene (issue 24): a lab bench as an exercise has one - `still` glasses and
// beakers standing in rows at the back (a third of them holding liquid), two taps at the
// front each running into its beaker, and a held jug of 300 cc tipped into a third beaker.
// Only the jug, the three beakers and the streams change; the rest stand still and should
// cost nothing (docs/liquid.md, "Still vessels"): `--set still=0` is the same scene with
// only the vessels that are touched, the measure the sleeping is held to.
#include <algorithm>
#include <string>

#include "core/angles.hpp"
#include "scenes/rim_pivot.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr const char* kKeys = "still, sleep, slosh";

class BenchScene : public Scene {
 public:
  explicit BenchScene(SceneOptions& o) : world_(make_def(o)) {
    const long still = o.integer("still", 36, 0, 9000);
    // The glassware at the back: rows of 12, 14 cm apart, from 40 cm behind the taps.
    const char* const shapes[] = {"cylinder:r=3,h=8,wall=0.2", "cylinder:r=4,h=10,wall=0.3",
                                  "hemisphere:r=5", "cylinder:r=2.5,h=12,wall=0.2"};
    for (long i = 0; i < still; ++i) {
      const auto shape = geometry::parse_shape(shapes[i % 4]);
      liquid::VesselDef v = liquid::default_vessel_def();
      v.name = "glass" + std::to_string(i);
      v.shape = shape;
      v.pose.position = liquid::Vec3(-77.0 + 14.0 * static_cast<double>(i % 12), -shape->lowest({}),
                                     -40.0 - 14.0 * static_cast<double>(i / 12));
      if (i % 3 == 0) v.contents_cc = {0.5 * shape->capacity({})};
      world_.add_vessel(v);
    }
    add_beaker("beaker_left", liquid::Vec3(-40, 0, 0));
    add_beaker("beaker_right", liquid::Vec3(40, 0, 0));
    add_beaker("target", liquid::Vec3(-6, 0, 25));
    for (const double x : {-40.0, 40.0}) {
      liquid::TapDef tap;
      tap.name = x < 0 ? "tap_left" : "tap_right";
      tap.position = liquid::Vec3(x, 40, 0);
      tap.radius = 0.4;
      tap.rate_cc_s = 25.0;
      world_.add_tap(tap);
    }
    liquid::VesselDef jug = liquid::default_vessel_def();
    jug.name = "jug";
    jug.shape = geometry::parse_shape("cylinder:r=4,h=10,wall=0.3");
    jug.held = true;
    jug.contents_cc = {300};
    rim_centre_ = rim_centre(*jug.shape);
    jug.pose = jug_pose(0);
    jug_ = world_.add_vessel(jug);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override { return 720; }  // 6 s
  liquid::VesselId held() const override { return jug_; }
  void before_step(double t) override { world_.set_pose(jug_, jug_pose(t)); }

 private:
  static liquid::WorldDef make_def(SceneOptions& o) {
    liquid::WorldDef d = table_world_def(o);
    // 0: every stage visits every vessel (the same results; to measure the sleeping).
    d.sleep_still_vessels = o.integer("sleep", 1, 0, 1) != 0;
    return d;
  }
  void add_beaker(const std::string& name, const liquid::Vec3& base) {
    liquid::VesselDef v = liquid::default_vessel_def();
    v.name = name;
    v.shape = geometry::parse_shape("cylinder:r=5,h=14,wall=0.3");
    v.pose.position = base + liquid::Vec3(0, -v.shape->lowest({}), 0);
    world_.add_vessel(v);
  }
  /// The jug's mouth centre stays 10 cm above the target's rim while it tips towards -x:
  /// upright for 0.5 s, then 30 deg/s up to 110 deg.
  geometry::Pose jug_pose(double t) const {
    return tipped_about_rim(std::clamp((t - 0.5) * 30.0, 0.0, 110.0) * kDegree, geometry::Vec3(0, 24, 25), rim_centre_);
  }

  liquid::World world_;
  liquid::VesselId jug_;
  geometry::Vec3 rim_centre_ = geometry::Vec3::Zero();  // the jug's, vessel frame
};

}  // namespace

SceneInfo bench_scene_info() {
  return {"bench",
          "a lab bench: --set still=N glasses standing at the back (default 36), two taps each running into a "
          "beaker, a held jug of 300 cc tipped into a third; still=0 is the same scene with only the vessels "
          "touched (docs/liquid.md, \"Still vessels\")",
          kKeys, [](SceneOptions& o) -> std::unique_ptr<Scene> { return std::make_unique<BenchScene>(o); }};
}

}  // namespace pourlab::scenes
