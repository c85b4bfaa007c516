// The scene registry (scene_list.inc) and the checked reading of --set options.
#include "core/errors.hpp"
#include "core/strict_number.hpp"
#include "core/text_quote.hpp"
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
  throw InputError("unknown scene " + quote(name) + ", expected one of: " + names);
}

SceneOptions::SceneOptions(std::string scene, std::uint64_t seed,
                           std::vector<std::pair<std::string, std::string>> set)
    : scene_(std::move(scene)), seed_(seed), set_(std::move(set)), used_(set_.size(), false) {}

std::pair<std::string, std::string> SceneOptions::parse_pair(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError("--set " + quote(arg) + ": expected KEY=VALUE");
  return {std::string(arg.substr(0, eq)), std::string(arg.substr(eq + 1))};
}

std::string SceneOptions::where(std::string_view key) const {
  return escaped(scene_) + " scene: --set " + escaped(key);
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
  // core/strict_number.hpp: "rain scene: --set gravity: 'nan' is not a finite number".
  return parse_double_in(*v, where(key), lo, hi);
}

long SceneOptions::integer(std::string_view key, long fallback, long lo, long hi) {
  const std::string* v = find(key);
  if (!v) return fallback;
  return static_cast<long>(parse_int(*v, where(key), lo, hi));
}

std::string SceneOptions::text(std::string_view key, std::string fallback) {
  const std::string* v = find(key);
  return v ? *v : fallback;
}

liquid::PourModel SceneOptions::pour_model(const std::string& fallback) {
  const std::string* v = find("pour");
  try {
    return liquid::parse_pour_model(v ? *v : fallback);
  } catch (const InputError& e) {  // "invalid pour model 'x'" alone did not say it came from --set pour
    throw InputError(where("pour") + ": " + e.what());
  }
}

void SceneOptions::check_all_used(std::string_view keys) const {
  for (std::size_t i = 0; i < set_.size(); ++i)
    if (!used_[i])
      throw InputError(escaped(scene_) + " scene: unknown option " + quote(set_[i].first) + ", expected one of: " + std::string(keys));
}

}  // namespace pourlab::scenes
