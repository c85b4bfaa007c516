// `pourlab sim SCENE`: runs a built-in scene of the liquid world headless and prints the
// ledger, each vessel's volume and level, the state hash and the mean wall time of a step.
// Same scene, seed and binary: the same state_hash, every time (the clock is read only
// here, around world.step(), never inside the world).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/progress.hpp"
#include "liquid/liquid.hpp"
#include "scenes/scene.hpp"

namespace pourlab::app {
namespace {

// --steps at most this: 96 days of simulated time, far past any scene, and a typo such as
// "--steps -1" is refused rather than wrapped to 2^64 - 1 steps.
constexpr std::int64_t kMaxSteps = 1'000'000'000;

struct SimArgs {
  std::string scene;
  std::optional<std::uint64_t> steps;
  std::uint64_t seed = 1;
  std::vector<std::string> set;
  std::string trace;
  bool json = false;
};

/// --trace: one row per rendered frame at 60 frames per simulated second. Written through
/// core/file_io.hpp's AtomicFileWriter: never over a FIFO, directory or symlink, and a write
/// that fails (a full disk, /dev/full) is an error (exit 1) rather than an empty file.
class Trace {
 public:
  Trace(const std::string& path, liquid::World& w, liquid::VesselId held) : world_(w), held_(held) {
    if (path.empty()) return;
    out_.emplace(path, "--trace");
    buffer_ = "t_s,tilt_deg,slosh_deg";  // the held vessel's tilt and its surface's (docs/slosh.md)
    if (w.vessel_count() == 1) {
      buffer_ += ",volume_cc";
    } else {
      for (std::size_t i = 0; i < w.vessel_count(); ++i) buffer_ += "," + w.vessel(w.vessel_id(i)).name + "_cc";
    }
    // A flowing body's volume and deepest cell (docs/flow.md); none without one.
    for (std::size_t i = 0; i < w.body_count(); ++i) {
      const std::string name = w.body(w.body_id(i)).name;
      buffer_ += "," + name + "_cc," + name + "_max_depth_cm";
    }
    buffer_ += "\n";
    row();
  }
  /// After each step: a row whenever the step ended a 1/60 s frame.
  void after_step() {
    if (!out_) return;
    const long frame = static_cast<long>(std::floor(world_.time() * 60.0 + 1e-6));
    if (frame > last_frame_) row();
  }
  /// The rest of the rows written and the file put in place.
  void finish() {
    if (!out_) return;
    out_->write(buffer_);
    buffer_.clear();
    out_->commit();
  }

 private:
  void row() {
    last_frame_ = static_cast<long>(std::floor(world_.time() * 60.0 + 1e-6));
    double tilt = 0, slosh = 0;
    if (held_.valid()) {
      const liquid::VesselState h = world_.vessel(held_);
      tilt = geometry::tilt_angle(h.pose.orientation) * 180.0 / kPi;
      slosh = h.slosh_angle * 180.0 / kPi;
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.6f", world_.time(), tilt, slosh);
    buffer_ += buf;
    for (std::size_t i = 0; i < world_.vessel_count(); ++i) {
      std::snprintf(buf, sizeof buf, ",%.9f", world_.vessel(world_.vessel_id(i)).volume_cc);
      buffer_ += buf;
    }
    for (std::size_t i = 0; i < world_.body_count(); ++i) {
      const liquid::BodyState b = world_.body(world_.body_id(i));
      std::snprintf(buf, sizeof buf, ",%.9f,%.6f", b.volume_cc, b.max_depth);
      buffer_ += buf;
    }
    buffer_ += "\n";
    // One write per 64 KiB, not one per row.
    if (buffer_.size() >= (1u << 16)) {
      out_->write(buffer_);
      buffer_.clear();
    }
  }
  liquid::World& world_;
  liquid::VesselId held_;
  std::optional<AtomicFileWriter> out_;
  std::string buffer_;
  long last_frame_ = -1;
};

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

int run_sim(const SimArgs& a) {
  std::vector<std::pair<std::string, std::string>> set;
  for (const std::string& s : a.set) set.push_back(scenes::SceneOptions::parse_pair(s));
  scenes::SceneOptions options(a.scene, a.seed, set);
  std::unique_ptr<scenes::Scene> scene = scenes::make_scene(a.scene, options);
  liquid::World& world = scene->world();
  const std::uint64_t steps = a.steps.value_or(scene->default_steps());
  Trace trace(a.trace, world, scene->held());
  Progress progress("sim " + a.scene, static_cast<long>(steps));
  double seconds = 0;
  for (std::uint64_t i = 0; i < steps; ++i) {
    scene->before_step(world.time() + world.def().dt);
    const auto t0 = std::chrono::steady_clock::now();
    world.step();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    trace.after_step();
    progress.update(static_cast<long>(i + 1));
  }
  progress.finish();
  trace.finish();
  const liquid::Ledger l = world.ledger();
  const double ms_per_step = steps > 0 ? 1e3 * seconds / static_cast<double>(steps) : 0.0;
  const std::uint64_t hash = world.state_hash();
  if (a.json) {
    nlohmann::json j;
    j["scene"] = a.scene;
    j["seed"] = a.seed;
    j["steps"] = world.step_count();
    j["time_s"] = world.time();
    j["particles"] = world.particles().size();
    const auto& t = l.total;
    j["ledger"] = {{"initial", liquid::to_cc(t.initial)},     {"emitted", liquid::to_cc(t.emitted)},
                   {"in_vessels", liquid::to_cc(t.in_vessels)}, {"in_flight", liquid::to_cc(t.in_flight)},
                   {"drained", liquid::to_cc(t.drained)},     {"spilled", liquid::to_cc(t.spilled)},
                   {"error", liquid::to_cc(t.error())},       {"error_quanta", t.error()}};
    j["vessels"] = nlohmann::json::array();
    for (std::size_t i = 0; i < world.vessel_count(); ++i) {
      const liquid::VesselState v = world.vessel(world.vessel_id(i));
      j["vessels"].push_back({{"name", v.name}, {"volume", v.volume_cc}, {"level", v.level},
                              {"capacity", v.capacity_cc}, {"submerged", v.submerged}});
    }
    // Flowing bodies (docs/flow.md) only where there are any: the JSON of a scene without
    // one is as before issue 19.
    if (world.body_count() > 0) {
      j["ledger"]["in_bodies"] = liquid::to_cc(t.in_bodies);
      j["bodies"] = nlohmann::json::array();
      for (std::size_t i = 0; i < world.body_count(); ++i) {
        const liquid::BodyState b = world.body(world.body_id(i));
        const liquid::BodyFlow& f = l.bodies[i];
        j["bodies"].push_back({{"name", b.name}, {"volume", b.volume_cc}, {"max_depth", b.max_depth},
                               {"substeps", b.substeps}, {"inflow", liquid::to_cc(f.inflow)},
                               {"outflow", liquid::to_cc(f.outflow)}});
      }
    }
    j["state_hash"] = hex(hash);
    j["ms_per_step"] = ms_per_step;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("scene        %s (seed %llu)\n", a.scene.c_str(), static_cast<unsigned long long>(a.seed));
    std::printf("steps        %llu (%.4f s simulated), %zu particles in flight\n",
                static_cast<unsigned long long>(world.step_count()), world.time(), world.particles().size());
    const auto& t = l.total;
    std::printf("ledger (cc)  initial %.6f  emitted %.6f  in_vessels %.6f  in_flight %.6f  drained %.6f  spilled %.6f  error %lld quanta\n",
                liquid::to_cc(t.initial), liquid::to_cc(t.emitted), liquid::to_cc(t.in_vessels),
                liquid::to_cc(t.in_flight), liquid::to_cc(t.drained), liquid::to_cc(t.spilled),
                static_cast<long long>(t.error()));
    const std::size_t shown = std::min<std::size_t>(world.vessel_count(), 20);
    for (std::size_t i = 0; i < shown; ++i) {
      const liquid::VesselState v = world.vessel(world.vessel_id(i));
      std::printf("vessel       %-12s volume %.6f cc  level %.6f cm%s\n", v.name.c_str(), v.volume_cc, v.level,
                  v.submerged ? "  (submerged)" : "");
    }
    if (shown < world.vessel_count()) std::printf("vessel       ... %zu more (--json lists all)\n", world.vessel_count() - shown);
    if (world.body_count() > 0) std::printf("in_bodies    %.6f cc\n", liquid::to_cc(t.in_bodies));
    for (std::size_t i = 0; i < world.body_count(); ++i) {
      const liquid::BodyState b = world.body(world.body_id(i));
      const liquid::BodyFlow& f = l.bodies[i];
      std::printf("body         %-12s volume %.6f cc  max depth %.6f cm  inflow %.6f cc  outflow %.6f cc  %d sub-steps\n",
                  b.name.c_str(), b.volume_cc, b.max_depth, liquid::to_cc(f.inflow), liquid::to_cc(f.outflow), b.substeps);
    }
    std::printf("state_hash   %s\n", hex(hash).c_str());
    std::printf("ms_per_step  %.6f\n", ms_per_step);
  }
  return l.total.error() == 0 ? 0 : 1;
}

}  // namespace

void register_sim(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<SimArgs>();
  std::string scenes_help = "Scenes:\n";
  for (const auto& s : scenes::scene_registry())
    scenes_help += "  " + s.name + ": " + s.summary + "\n    --set keys: " + s.keys + "\n";
  scenes_help +=
      "Prints steps, the ledger (cc), each vessel's volume (cc) and level (cm above its C), each\n"
      "flowing body's volume, deepest cell, inflow and outflow (channel, dam; docs/flow.md), the\n"
      "state hash and ms_per_step (mean wall time of one step). Exit 1 if the ledger does not\n"
      "balance. --trace FILE.csv writes t_s, tilt_deg, slosh_deg of the held vessel and each vessel's volume\n"
      "(volume_cc, or NAME_cc with several vessels) at 60 frames per simulated second.";
  CLI::App* cmd = app.add_subcommand("sim", "run a scene of the liquid world headless (ledger, hash, speed)");
  cmd->footer(scenes_help);
  cmd->add_option("SCENE", args->scene, "scene name (see below)")->required();
  add_whole_option(*cmd, "--steps", args->steps, "steps of 1/120 s to take (default: the scene's)", 0, kMaxSteps);
  add_seed_option(*cmd, args->seed, "seed of the world's random numbers");
  cmd->add_option("--set", args->set, "scene option KEY=VALUE (repeatable)");
  cmd->add_option("--trace", args->trace, "write a CSV trace, one row per 1/60 s frame");
  cmd->add_flag("--json", args->json, "one JSON object instead of the human form");
  cmd->callback([args, &selected] {
    selected.run = [args] { return run_sim(*args); };
    selected.json = &args->json;
  });
}

}  // namespace pourlab::app
