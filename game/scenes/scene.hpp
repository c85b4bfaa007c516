#pragma once
// Built-in scenes of `pourlab sim`: a world plus a scripted hand. One file per scene; the
// registry (scene_list.inc) names them, so adding a scene is adding its file and one line
// `POURLAB_SCENE(name)` there. A scene file defines `SceneInfo name_scene_info()`.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "liquid/liquid.hpp"

namespace pourlab::scenes {

/// --seed and the --set KEY=VALUE pairs of the command line, with typed, checked reads.
/// Every read marks its key used; check_all_used() then rejects typos by name.
class SceneOptions {
 public:
  SceneOptions(std::string scene, std::uint64_t seed, std::vector<std::pair<std::string, std::string>> set);
  /// Parses "KEY=VALUE" (throws InputError naming the argument otherwise).
  static std::pair<std::string, std::string> parse_pair(std::string_view arg);

  std::uint64_t seed() const { return seed_; }
  /// The number for key, or `fallback`; throws InputError unless it is finite and in [lo, hi].
  double number(std::string_view key, double fallback, double lo, double hi);
  /// A whole number in [lo, hi].
  long integer(std::string_view key, long fallback, long lo, long hi);
  std::string text(std::string_view key, std::string fallback);
  /// `--set pour=instant|weir`, or `fallback`; a bad name's message names the scene and the key.
  liquid::PourModel pour_model(const std::string& fallback);
  /// Throws InputError for any --set key no read asked for, listing the scene's keys.
  void check_all_used(std::string_view keys) const;

 private:
  const std::string* find(std::string_view key);
  /// "rain scene: --set KEY", the start of a message about that key's value.
  std::string where(std::string_view key) const;
  std::string scene_;
  std::uint64_t seed_;
  std::vector<std::pair<std::string, std::string>> set_;
  std::vector<bool> used_;
};

/// `--set slosh=0|1` (default 1), every scene's: the resting liquid's surface sloshes
/// (liquid::WorldDef::slosh, docs/slosh.md); 0 keeps it level, as before issue 17.
inline bool read_slosh(SceneOptions& o) { return o.integer("slosh", 1, 0, 1) != 0; }
/// The default world with the command's seed, a table top at y = 0 and `--set slosh=`.
inline liquid::WorldDef table_world_def(SceneOptions& o) {
  liquid::WorldDef d = liquid::default_world_def();
  d.seed = o.seed();
  d.has_floor = true;
  d.floor_height = 0.0;
  d.slosh = read_slosh(o);
  return d;
}

class Scene {
 public:
  virtual ~Scene() = default;
  virtual liquid::World& world() = 0;
  /// The scripted hand: sets poses (and taps) for the step that ends at time t (s).
  virtual void before_step(double t) = 0;
  /// Steps `pourlab sim` takes without --steps.
  virtual std::uint64_t default_steps() const = 0;
  /// The vessel the hand holds (its tilt goes to --trace); invalid if none.
  virtual liquid::VesselId held() const = 0;
};

struct SceneInfo {
  std::string name;
  std::string summary;  // one line for --help
  std::string keys;     // its --set keys, "a, b, c"
  std::unique_ptr<Scene> (*make)(SceneOptions&) = nullptr;
};

/// Every built-in scene, in the registry's order.
std::vector<SceneInfo> scene_registry();
/// Builds scene `name`; throws InputError naming the scenes there are if it is unknown, and
/// for bad or unknown --set options.
std::unique_ptr<Scene> make_scene(std::string_view name, SceneOptions& options);

}  // namespace pourlab::scenes
