#pragma once
// From the liquid world and the task's overlay to the renderer's plain Scene. Private to
// game/view (the Display uses it; tests call it to probe what is drawn).
#include "liquid/liquid.hpp"
#include "render/render.hpp"
#include "view/view.hpp"

namespace pourlab::view {

/// A camera that frames every vessel and tap from the front and above. Computed once per
/// session (the picture must not swim as the held vessel moves).
render::Camera frame_camera(const liquid::World& world);

/// The floor under the scene: the world's floor when it has one, else just under the lowest
/// vessel; wide enough to catch the shadows.
render::Floor frame_floor(const liquid::World& world);

/// The mark's height on its vessel's wall: the level that holds `volume` upright.
double mark_height(const geometry::Shape& shape, double volume);

/// What the window's keys have switched on (the Display keeps them across screens).
struct ViewToggles {
  bool help = false;   // ?: the controls overlay of the overlay's input
  bool debug = false;  // F3: the frame-time split and the overlay's developer figures
  bool console = false;  // F2: the task's print() lines (the author's console)
};

/// Everything drawn this frame. `drawing_ms` is the last frame's draw time for the HUD.
render::Scene build_scene(const liquid::World& world, const Overlay& overlay,
                          const render::Camera& camera, const render::Floor& floor,
                          double drawing_ms, ViewToggles toggles = {});

/// The HUD's text (left panel, right panel, banner) and screens (card, keys, tag, help) for
/// an overlay. A card replaces the left panel and the banner: it says all they would.
void hud_lines(const Overlay& overlay, double drawing_ms, std::size_t particles,
               render::Scene& scene, ViewToggles toggles = {});

}  // namespace pourlab::view
