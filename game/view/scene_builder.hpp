#pragma once
// From the liquid world and the task's overlay to the renderer's plain Scene. Private to
// game/view (the Display uses it; tests call it to probe what is drawn).
#include "liquid/liquid.hpp"
#include "render/render.hpp"
#include "view/view.hpp"

namespace pourlab::view {

/// A camera that frames every vessel, tap and place from the front and above. Computed once
/// per session (the picture must not swim as the held vessel moves).
render::Camera frame_camera(const liquid::World& world, const std::vector<Place>& places = {});

/// The floor under the scene: the world's floor when it has one, else just under the lowest
/// vessel; wide enough to catch the shadows, centred on the vessels, taps and places.
render::Floor frame_floor(const liquid::World& world, const std::vector<Place>& places = {});

/// The set an exercise names (Overlay::set): "lab", "kitchen"; anything else is none (the
/// task runtime refuses other names before they get here).
render::SetKind set_kind(std::string_view name);
/// The set fitted around the world: the counter top is the floor plane, its front edge just
/// in front of every vessel and tap, the splashback behind the taps' risers, a sink under
/// the taps. Computed once per session with the camera (it must not move with the cup).
render::SetDraw fit_set(const liquid::World& world, std::string_view name, const render::Floor& floor,
                        const std::vector<Place>& places = {});

/// The mark's height on its vessel's wall: the level that holds `volume` upright.
double mark_height(const geometry::Shape& shape, double volume);

/// A vessel's graduations every `step` cc: the heights that hold step, 2 step, ... upright,
/// up to its capacity, each labelled with its volume when there are at most five of them,
/// else every second one (the others are minor ticks).
render::GraduationDraw graduation_draw(const geometry::Shape& shape, int vessel, double step);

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

/// The scene of `world` alone, for a picture of it (Display::picture): the camera, floor and
/// set a session would frame, the overlay's marks and graduations without their labels (at a
/// thumbnail's size text would cover the glass), and nothing of the 2D layer.
render::Scene picture_scene(const liquid::World& world, const Overlay& overlay);

/// The HUD's text (left panel, right panel, banner) and screens (card, keys, tag, help) for
/// an overlay. A card replaces the left panel and the banner: it says all they would.
void hud_lines(const Overlay& overlay, double drawing_ms, std::size_t particles,
               render::Scene& scene, ViewToggles toggles = {});

}  // namespace pourlab::view
