// The `channel` scene (issue 19; docs/flow.md): a flowing body -- a straight channel fed by a
// spring at its upstream end, over a smooth crest to a free overfall at the other -- and
// optionally a cloud of dye let into the spring for half a second, carried downstream by the
// flow. No vessel: the body and its ledger are the scene.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/basin_grid.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {
namespace {

constexpr const char* kKeys = "length, width, cell, rate, crest, dye, seconds, slosh";

class ChannelScene : public Scene {
 public:
  explicit ChannelScene(SceneOptions& o) : world_(table_world_def(o)) {
    liquid::BodyDef d;
    read_basin_grid(o, "channel", 10.0, d);
    const double cell = d.cell;
    const double rate = o.number("rate", 1000.0, 0.0, 1e6);
    const double crest = o.number("crest", 2.0, 0.0, 100.0);
    dye_cc_ = o.number("dye", 0.0, 0.0, 1e6);
    seconds_ = o.number("seconds", 20.0, 0.0, 3600.0);
    d.name = "channel";
    const double len = d.nx * cell, wid = d.nz * cell;
    // The crest rises over the middle fifth as half a cosine (a smooth bed: an abrupt step
    // loses energy in the scheme, docs/flow.md "Weir") and stays up to the brink.
    d.bed.resize(static_cast<std::size_t>(d.nx) * d.nz);
    for (int j = 0; j < d.nz; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const double x = (i + 0.5) * cell, f = std::clamp((x - 0.5 * len) / (0.2 * len), 0.0, 1.0);
        d.bed[static_cast<std::size_t>(i) + static_cast<std::size_t>(d.nx) * j] =
            crest * 0.5 * (1.0 - std::cos(std::numbers::pi * f));
      }
    // Full to the crest's top at the start, so it runs at once.
    d.contents.push_back({{0.0, len, 0.0, wid}, crest, 0});
    const liquid::BodyRegion spring{0.0, std::max(cell, 0.025 * len), 0.0, wid};
    d.inflows.push_back({"spring", spring, rate, 0, true});
    if (dye_cc_ > 0.0) {
      dye_ = world_.add_kind(liquid::LiquidKind{"dye", {0.8f, 0.1f, 0.2f}});
      d.inflows.push_back({"dye", spring, 0.0, dye_, false});
    }
    d.outflows.push_back({liquid::BodySide::x_max});
    body_ = world_.add_body(d);
  }

  liquid::World& world() override { return world_; }
  std::uint64_t default_steps() const override {
    return static_cast<std::uint64_t>(std::llround(seconds_ / world_.def().dt));
  }
  liquid::VesselId held() const override { return {}; }
  /// The dye runs from 1 s to 1.5 s at dye / 0.5 cc/s.
  void before_step(double t) override {
    if (dye_cc_ <= 0.0) return;
    const bool on = t > 1.0 && t <= 1.5 + 1e-9;
    world_.set_body_inflow(body_, 1, on, dye_cc_ / 0.5);
  }

 private:
  liquid::World world_;
  liquid::BodyId body_;
  liquid::KindId dye_ = 0;
  double dye_cc_ = 0, seconds_ = 20;
};

}  // namespace

SceneInfo channel_scene_info() {
  return {"channel",
          "a flowing body (docs/flow.md): a channel length x width cm of cell cm cells fed rate cc/s by a spring at x = 0, "
          "over a smooth crest crest cm high to a free overfall at x = length; dye=CC lets that much dye into the spring "
          "from 1 to 1.5 s; seconds of simulated time",
          kKeys, [](SceneOptions& o) -> std::unique_ptr<Scene> { return std::make_unique<ChannelScene>(o); }};
}

}  // namespace pourlab::scenes
