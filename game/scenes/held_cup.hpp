#pragma once
// The one held cup of the `pour` and `carry` scenes, from their `--set shape=` (default a
// 4 x 10 cm cylinder, the reference pour's). Private to game/scenes.
#include <string>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "liquid/liquid.hpp"
#include "scenes/scene.hpp"

namespace pourlab::scenes {

/// A vessel named "cup", held, of the shape `--set shape=` names; throws InputError naming
/// the scene and the bad shape string.
inline liquid::VesselDef held_cup(SceneOptions& o, const std::string& scene) {
  const std::string spec = o.text("shape", "cylinder:r=4,h=10");
  liquid::VesselDef cup = liquid::default_vessel_def();
  cup.name = "cup";
  cup.held = true;
  try {
    cup.shape = geometry::parse_shape(spec);
  } catch (const geometry::GeometryError& e) {
    throw InputError(scene + " scene: --set shape=" + escaped(spec) + ": " + e.what());
  }
  return cup;
}

}  // namespace pourlab::scenes
