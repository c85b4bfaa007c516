// The scene registry (scene_list.inc) and the checked reading of --set options.
#include <charconv>
#include <cmath>

#include "core/errors.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {

#define POURLAB_SCENE(name) SceneInfo name##_scene_info();
#include "scenes/scene_list.inc"
#undef POURLAB_SCENE

std::vector<SceneInfo> scene_registry() {
  return {
#define POURLAB_SCENE(name) name##_scene_info(),
#include "scenes/scene_list.inc"
#undef POURLAB_SCENE
  };
}

std::unique_ptr<Scene> make_scene(std::string_view name, SceneOptions& options) {
  std::string names;
  for (const SceneInfo& s : scene_registry()) {
    if (s.name == name) {
      auto scene = s.make(options);
      options.check_all_used(s.keys);
      return scene;
    }
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError("unknown scene '" + std::string(name) + "', expected one of: " + names);
}

SceneOptions::SceneOptions(std::string scene, std::uint64_t seed,
                           std::vector<std::pair<std::string, std::string>> set)
    : scene_(std::move(scene)), seed_(seed), set_(std::move(set)), used_(set_.size(), false) {}

std::pair<std::string, std::string> SceneOptions::parse_pair(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError("--set " + std::string(arg) + ": expected KEY=VALUE");
  return {std::string(arg.substr(0, eq)), std::string(arg.substr(eq + 1))};
}

const std::string* SceneOptions::find(std::string_view key) {
  const std::string* found = nullptr;
  for (std::size_t i = 0; i < set_.size(); ++i)
    if (set_[i].first == key) {
      used_[i] = true;
      found = &set_[i].second;  // the last one given wins
    }
  return found;
}

double SceneOptions::number(std::string_view key, double fallback, double lo, double hi) {
  const std::string* v = find(key);
  if (!v) return fallback;
  double x = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  const std::string where = scene_ + " scene: --set " + std::string(key) + "=" + *v;
  if (ec != std::errc() || end != v->data() + v->size() || !std::isfinite(x))
    throw InputError(where + ": not a finite number");
  if (x < lo || x > hi)
    throw InputError(where + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

long SceneOptions::integer(std::string_view key, long fallback, long lo, long hi) {
  const std::string* v = find(key);
  if (!v) return fallback;
  long x = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  const std::string where = scene_ + " scene: --set " + std::string(key) + "=" + *v;
  if (ec != std::errc() || end != v->data() + v->size()) throw InputError(where + ": not a whole number");
  if (x < lo || x > hi)
    throw InputError(where + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

std::string SceneOptions::text(std::string_view key, std::string fallback) {
  const std::string* v = find(key);
  return v ? *v : fallback;
}

void SceneOptions::check_all_used(std::string_view keys) const {
  for (std::size_t i = 0; i < set_.size(); ++i)
    if (!used_[i])
      throw InputError(scene_ + " scene: unknown option '" + set_[i].first + "', expected one of: " + std::string(keys));
}

}  // namespace pourlab::scenes
