#pragma once
// The 2D layer of a frame in window pixels: text panels, the bubble level of the held
// vessel, labels beside marks and the banner. Pure CPU (testable without GL). Private.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "render/font.hpp"
#include "render/painter.hpp"
#include "render/render.hpp"
#include "render/screen_box.hpp"

namespace pourlab::render {

/// A label at a window position (pixels, origin top left), e.g. beside a mark.
struct ScreenLabel {
  float x = 0, y = 0;
  std::string text;
  bool printed = false;  // a graduation's number, printed on the glass: no box, quieter
  bool cue = false;      // the next tap's cue: a pulsing ring at (x, y) and the text beside it
  float phase = 0;       // the cue's pulse, 0..1
};

/// Appends the whole 2D layer for `scene` at width x height. The task's panel and the bubble
/// level go to the first of their places (a corner) that covers none of `keep_clear` (the
/// vessels' screen boxes; the held and marked ones count most) nor a mark's label among
/// `labels`; the card keeps off `keep_clear` only. Returns the boxes drawn (the task's panel,
/// the frame times, the console, the bubble level, then a card and a lost input's banner),
/// for tests. Pictures (the menu's) go to `pictures` as runs of `out` (null: not drawn).
std::vector<ScreenBox> build_hud(const Scene& scene, int width, int height, const Font& font,
                                 const std::vector<ScreenLabel>& labels, std::vector<Vertex2D>& out,
                                 const std::vector<ScreenBox>& keep_clear = {},
                                 std::vector<PictureRun>* pictures = nullptr);

/// What the HUD keeps its panels off: the screen boxes of the held vessel and of every vessel
/// with a mark (the target), from the frame's boxes of all vessels (same order as the scene's).
/// build_hud adds the marks' labels (mark_label_box) for its panels.
std::vector<ScreenBox> keep_clear_boxes(const Scene& scene, const std::vector<ScreenBox>& vessel_boxes);

/// The box a mark's label fills on the screen (its white tag), as build_hud draws it.
ScreenBox mark_label_box(const ScreenLabel& label, const Font& font);

/// Where the bubble sits, as a fraction of the indicator's radius (x right, y down on the
/// screen): opposite the lean of the vessel's up axis, i.e. towards the rim's high side,
/// full scale at kBubbleFullScaleDeg of tilt and clamped to the rim.
Eigen::Vector2d bubble_offset(const geometry::Orientation& o);
constexpr double kBubbleFullScaleDeg = 15.0;
/// Tilt (degrees) under which the indicator shows "level" (green).
constexpr double kLevelToleranceDeg = 2.0;

}  // namespace pourlab::render
