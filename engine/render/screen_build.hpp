#pragma once
// The screens of a frame's 2D layer, over the HUD: the card (start, result), the keys along
// the bottom edge, the session's tag ("DEMO") and the controls overlay. Pure CPU (tests lay
// cards out without GL). Private to engine/render.
#include <vector>

#include "render/font.hpp"
#include "render/painter.hpp"
#include "render/render.hpp"

namespace pourlab::render {

/// Appends the menu, card, footer, tag and help of `scene` at width x height; the card goes
/// where it covers `keep_clear` (the held and target vessels) least, and among the places
/// that cover none of them, where it covers `avoid` (the marks' labels) least. Returns the
/// card's box (empty when the scene has no card). The menu's pictures go to `pictures`
/// (null: not drawn).
ScreenBox build_screens(const Scene& scene, int width, int height, const Font& font, std::vector<Vertex2D>& out,
                        const std::vector<ScreenBox>& keep_clear = {}, std::vector<PictureRun>* pictures = nullptr,
                        const std::vector<ScreenBox>& avoid = {});

/// Appends the lost input's banner at `top`: a panel centred across the screen with an
/// amber stripe and warning sign, the headline large, the reason and the note wrapped.
/// Returns its box. (build_hud places it: at the top, below the tag and clear of the panels.)
ScreenBox build_alert(const Alert& alert, int width, int height, const Font& font, std::vector<Vertex2D>& out,
                      float top = 10);

}  // namespace pourlab::render
