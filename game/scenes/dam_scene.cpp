// The `dam` scene (issue 19; docs/flow.md): a dam break in a closed rectangular basin -- depth
// cm of water behind a dam at a fraction `dam` of the length, `tail` cm beyond it (0: a dry
// bed), released at t = 0 -- the closed form's case (Ritter's solution while the waves are
// clear of the walls) and the flowing body's benchmark.
#include <algorithm>
#include <cmath>

#include "scenes/basin_grid.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr const char* kKeys = "length, width, cell, depth, tail, dam, round, seconds, slosh";

class DamScene : public Scene {
 public:
  explicit DamScene(SceneOptions& o) : world_(table_world_def(o)) {
    liquid::BodyDef d;
    read_basin_grid(o, "dam", 20.0, d);
    const double cell = d.cell;
    const double depth = o.number("depth", 10.0, 0.0, 1000.0);
    const double tail = o.number("tail", 0.0, 0.0, 1000.0);
    const double dam = o.number("dam", 0.5, 0.0, 1.0);
    const bool round = o.integer("round", 0, 0, 1) != 0;
    seconds_ = o.number("seconds", 2.0, 0.0, 3600.0);
    d.name = "basin";
    d.round = round;
    const double len = d.nx * cell, wid = d.nz * cell;
    d.contents.push_back({{0.0, dam * len, 0.0, wid}, depth, 0});
    if (tail > 0.0) d.contents.push_back({{dam * len, len, 0.0, wid}, tail, 0});
    world_.add_body(d);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override {
    return static_cast<std::uint64_t>(std::llround(seconds_ / world_.def().dt));
  }
  liquid::VesselId held() const override { return {}; }
  void before_step(double) override {}

 private:
  liquid::World world_;
  double seconds_ = 2;
};

}  // namespace

SceneInfo dam_scene_info() {
  return {"dam",
          "a dam break in a closed basin (docs/flow.md): length x width cm of cell cm cells, depth cm of water behind a dam "
          "at the fraction dam of the length, tail cm beyond it (0: dry), round=1 for a round pot; seconds of simulated time",
          kKeys, [](SceneOptions& o) -> std::unique_ptr<Scene> { return std::make_unique<DamScene>(o); }};
}

}  // namespace pourlab::scenes
