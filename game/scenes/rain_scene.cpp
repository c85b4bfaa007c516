// The `rain` scene: a benchmark (and a test) of the step at scale. `particles` particles
// fall over `vessels` cups (cylinder r = 3, h = 6) standing on a grid 10 cm apart; a wide
// tap 60 cm up keeps the count about steady. The world starts in flight: the particles are
// spread over the fall with the speed of a drop released at the tap.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "core/random.hpp"
#include "core/text_quote.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr double kTop = 60.0;      // the tap's height (cm)
constexpr double kSpacing = 10.0;  // between cups (cm)

class RainScene : public Scene {
 public:
  explicit RainScene(SceneOptions& o) : world_(make_def(o)) {
    const long particles = o.integer("particles", 10000, 0, 20000000);
    const long vessels = o.integer("vessels", 10, 0, 10000);
    const std::string spec = o.text("shape", "cylinder:r=3,h=6");
    std::shared_ptr<const geometry::Shape> cup;
    try {
      cup = geometry::parse_shape(spec);
    } catch (const geometry::GeometryError& e) {
      throw InputError("rain scene: --set shape=" + escaped(spec) + ": " + e.what());
    }
    const long side = std::max(1L, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(vessels)))));
    const double half = 0.5 * kSpacing * static_cast<double>(side - 1);
    for (long i = 0; i < vessels; ++i) {
      liquid::VesselDef v;
      v.name = "cup" + std::to_string(i);
      v.shape = cup;
      v.pose.position = liquid::Vec3(kSpacing * static_cast<double>(i % side) - half, -cup->lowest({}),
                                     kSpacing * static_cast<double>(i / side) - half);
      world_.add_vessel(v);
    }
    radius_ = half + kSpacing;
    // A drop falls from the tap to the table in T = sqrt(2 kTop / g); emitting particles / T
    // per second keeps about `particles` in the air.
    const double g = -world_.def().gravity.y();
    const double fall = std::sqrt(2.0 * kTop / g);
    liquid::TapDef tap;
    tap.name = "rain";
    tap.position = liquid::Vec3(0, kTop, 0);
    tap.radius = radius_;
    tap.rate_cc_s = static_cast<double>(particles) / fall / world_.def().particles_per_cc;
    world_.add_tap(tap);
    // The initial cloud: uniform over the disc, at a time of flight uniform over [0, T) (so
    // it is what the tap would have made), from the scene's own seeded numbers.
    Rng rng(o.seed() * 0x9e3779b97f4a7c15ULL + 1);
    const auto uniform = [&rng] { return rng.uniform(); };
    struct Drop {
      double a, b, tau;
    };
    std::vector<Drop> drops(static_cast<std::size_t>(particles));
    for (Drop& d : drops) {
      do {
        d.a = 2.0 * uniform() - 1.0;
        d.b = 2.0 * uniform() - 1.0;
      } while (d.a * d.a + d.b * d.b > 1.0);
      d.tau = fall * uniform();
    }
    // Oldest first, as a tap would have stored them: the benchmark then measures the world
    // as a running tap leaves it from the first step on.
    std::stable_sort(drops.begin(), drops.end(), [](const Drop& x, const Drop& y) { return x.tau > y.tau; });
    for (const Drop& d : drops)
      world_.emit_particle(liquid::Vec3(radius_ * d.a, kTop - 0.5 * g * d.tau * d.tau, radius_ * d.b),
                           liquid::Vec3(0, -g * d.tau, 0));
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override { return 240; }
  liquid::VesselId held() const override { return {}; }
  void before_step(double) override {}

 private:
  static liquid::WorldDef make_def(SceneOptions& o) {
    liquid::WorldDef d = liquid::default_world_def();
    d.seed = o.seed();
    d.particles_per_cc = o.number("particles_per_cc", 10.0, 0.01, 1000.0);
    d.spread = o.number("spread", 0.0, 0.0, 1.0);
    // 0: every particle takes the general pass (the same motion; to measure the columns).
    d.vertical_columns = o.integer("columns", 1, 0, 1) != 0;
    // 0: every stage visits every vessel (the same results; to measure the sleeping).
    d.sleep_still_vessels = o.integer("sleep", 1, 0, 1) != 0;
    d.slosh = read_slosh(o);
    d.has_floor = true;
    d.floor_height = 0.0;
    return d;
  }

  liquid::World world_;
  double radius_ = 0;
};

std::unique_ptr<Scene> make_rain(SceneOptions& o) { return std::make_unique<RainScene>(o); }

}  // namespace

SceneInfo rain_scene_info() {
  return {"rain", "a benchmark: --set particles=N fall over --set vessels=M cups in a grid",
          "particles, vessels, shape, particles_per_cc, spread, columns, sleep, slosh", &make_rain};
}

}  // namespace pourlab::scenes
