// The 2D layer (hud_build.hpp).
#include "render/hud_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/painter.hpp"
#include "render/screen_build.hpp"

namespace pourlab::render {

Eigen::Vector2d bubble_offset(const geometry::Orientation& o) {
  const Eigen::Vector3d up = geometry::rotation(o) * Eigen::Vector3d::UnitY();
  // The bubble rises to the high side of the rim, opposite the up axis' lean. Seen from the
  // front camera, world +x is screen right and world +z (towards the viewer) screen down.
  const double full = std::sin(kBubbleFullScaleDeg * std::numbers::pi / 180.0);
  Eigen::Vector2d b(-up.x() / full, -up.z() / full);
  const double n = b.norm();
  if (n > 1.0) b /= n;
  return b;
}

namespace {

// The first candidate that covers nothing to keep clear, else the one covering least.
ScreenBox place(const std::vector<ScreenBox>& candidates, const std::vector<ScreenBox>& keep_clear) {
  ScreenBox best = candidates.front();
  float least = 1e30f;
  for (const auto& c : candidates) {
    float covered = 0;
    for (const auto& k : keep_clear) covered += c.overlap(k);
    if (covered < least) {
      least = covered;
      best = c;
    }
    if (covered <= 0) break;
  }
  return best;
}

ScreenBox moved(const ScreenBox& b, float x0, float y0) { return {x0, y0, x0 + b.x1 - b.x0, y0 + b.y1 - b.y0}; }

}  // namespace

ScreenBox mark_label_box(const ScreenLabel& l, const Font& font) {
  const float tw = font.width(l.text, 0), lh = font.line_height(0);
  return {l.x + 4, l.y - lh * 0.5f - 2, l.x + tw + 12, l.y + lh * 0.5f + 2};
}

std::vector<ScreenBox> keep_clear_boxes(const Scene& scene, const std::vector<ScreenBox>& vessel_boxes) {
  std::vector<ScreenBox> out;
  for (std::size_t i = 0; i < scene.vessels.size() && i < vessel_boxes.size(); ++i) {
    bool target = scene.vessels[i].held;
    for (const auto& m : scene.marks) target = target || m.vessel == static_cast<int>(i);
    if (target && !vessel_boxes[i].empty()) out.push_back(vessel_boxes[i]);
  }
  return out;
}

std::vector<ScreenBox> build_hud(const Scene& scene, int width, int height, const Font& font,
                                 const std::vector<ScreenLabel>& labels, std::vector<Vertex2D>& out,
                                 const std::vector<ScreenBox>& vessels_clear, std::vector<PictureRun>* pictures) {
  std::vector<ScreenBox> drawn;
  // The panels keep off the marks' labels too (the "200 cc" is what the trainee pours to);
  // a card keeps off the vessels first and off the labels where it can (a large card may
  // have no place clear of both).
  std::vector<ScreenBox> keep_clear = vessels_clear, label_boxes;
  for (const auto& l : labels)
    if (!l.printed && !l.cue && !l.text.empty()) label_boxes.push_back(mark_label_box(l, font));
  keep_clear.insert(keep_clear.end(), label_boxes.begin(), label_boxes.end());
  Painter p(font, out);
  const float W = static_cast<float>(width), H = static_cast<float>(height);

  for (const auto& l : labels) {
    const float bg[4] = {1.0f, 1.0f, 1.0f, 0.75f};
    const float fg[4] = {0.55f, 0.08f, 0.05f, 1.0f};
    const float tw = font.width(l.text, 0);
    const float lh = font.line_height(0);
    if (l.cue) {
      // A ring that grows from the mouth and fades, over a steady one: the eye finds it in
      // the corner of vision while it follows the running stream.
      const float amber[4] = {1.0f, 0.80f, 0.30f, 0.95f};
      const float fade[4] = {1.0f, 0.80f, 0.30f, 0.85f * (1 - l.phase)};
      const float r0 = std::clamp(H * 0.022f, 10.0f, 24.0f);
      p.ring(l.x, l.y, r0, 2.5f, amber);
      p.ring(l.x, l.y, r0 * (1 + 1.2f * l.phase), 2.0f, fade);
      if (!l.text.empty()) {
        const float pill[4] = {0.07f, 0.08f, 0.11f, 0.85f};
        const float x0 = l.x + r0 * 2.3f + 6, y0 = l.y - lh * 0.5f - 3;
        p.rect(x0, y0, x0 + tw + 16, y0 + lh + 6, pill);
        p.rect(x0, y0, x0 + 3, y0 + lh + 6, amber);
        font.add_text(l.text, x0 + 9, y0 + 3, 0, amber, out);
      }
      continue;
    }
    if (l.printed) {  // white with a dark halo, like enamel print read against any background
      const float halo[4] = {0.0f, 0.0f, 0.0f, 0.55f}, ink[4] = {0.97f, 0.97f, 0.95f, 1.0f};
      font.add_text(l.text, l.x + 5, l.y - lh * 0.5f + 1, 0, halo, out);
      font.add_text(l.text, l.x + 4, l.y - lh * 0.5f, 0, ink, out);
      continue;
    }
    const ScreenBox b = mark_label_box(l, font);
    p.rect(b.x0, b.y0, b.x1, b.y1, bg);
    font.add_text(l.text, l.x + 8, l.y - lh * 0.5f, 0, fg, out);
  }

  // The keys' bar along the bottom edge is not a place for panels.
  const float bottom = H - (scene.footer.empty() ? 0.0f : font.line_height(0) + 12);
  const ScreenBox right = p.panel_box(scene.hud_right, W - 10, 10, true, 0);
  if (!scene.hud_left.empty()) {
    // Top left as it always was; else bottom left, top right (under the frame times), bottom right.
    const ScreenBox b = p.panel_box(scene.hud_left, 10, 10, false, 0);
    const float w = b.x1 - b.x0, h = b.y1 - b.y0;
    const ScreenBox at = place({b, moved(b, 10, bottom - h - 10), moved(b, W - w - 10, right.empty() ? 10 : right.y1 + 8),
                                moved(b, W - w - 10, bottom - h - 10)},
                               keep_clear);
    p.panel(scene.hud_left, at.x0, at.y0, false, 0);
    drawn.push_back(at);
  }
  if (!right.empty()) {
    p.panel(scene.hud_right, W - 10, 10, true, 0);
    drawn.push_back(right);
  }
  if (!scene.console.empty()) {
    // Long prints are cut to a third of the window: the console is a glance, the terminal has it all.
    std::vector<std::string> lines;
    for (const auto& l : scene.console) {
      const auto wrapped = wrap_pixels(font, l, 0, std::max(200.0f, W / 3));
      lines.push_back(wrapped.empty() ? std::string() : wrapped.front());
    }
    const ScreenBox b = p.panel_box(lines, 10, 0, false, 0);
    const float h = b.y1 - b.y0, w = b.x1 - b.x0;
    std::vector<ScreenBox> avoid = keep_clear;  // and the task's panel
    avoid.insert(avoid.end(), drawn.begin(), drawn.end());
    const ScreenBox at = place({moved(b, 10, bottom - h - 10), moved(b, W - w - 10, bottom - h - 10)}, avoid);
    p.panel(lines, at.x0, at.y0, false, 0);
    drawn.push_back(at);
  }

  if (scene.level.shown) {
    const float r = std::clamp(H * 0.09f, 30.0f, 90.0f);
    // Bottom right as it always was, else bottom left; the dial and its tilt line above it.
    const float lh = font.line_height(0);
    const ScreenBox br{W - 2 * r - 24, bottom - 2 * r - 24 - lh - 4, W - 24, bottom - 24};
    const ScreenBox at = place({br, moved(br, 24, br.y0)}, keep_clear);
    drawn.push_back(at);
    const float cx = at.x0 + r, cy = at.y1 - r;
    const double tilt = geometry::tilt_angle(scene.level.orientation) * 180.0 / std::numbers::pi;
    const float face[4] = {0.08f, 0.1f, 0.1f, 0.7f};
    const float rim[4] = {0.9f, 0.9f, 0.9f, 0.9f};
    const float mark[4] = {0.9f, 0.9f, 0.9f, 0.6f};
    p.disc(cx, cy, r, face);
    p.ring(cx, cy, r, 2.0f, rim);
    const float tol = static_cast<float>(r * kLevelToleranceDeg / kBubbleFullScaleDeg);
    const float bubble_r = std::max(tol, r * 0.16f);
    p.ring(cx, cy, bubble_r + 2.0f, 1.5f, mark);
    p.rect(cx - r, cy - 0.75f, cx + r, cy + 0.75f, mark);
    p.rect(cx - 0.75f, cy - r, cx + 0.75f, cy + r, mark);
    const Eigen::Vector2d b = bubble_offset(scene.level.orientation) * (r - bubble_r);
    const float ok[4] = {0.3f, 0.9f, 0.35f, 0.95f};
    const float warn[4] = {0.98f, 0.75f, 0.2f, 0.95f};
    const float bad[4] = {0.95f, 0.3f, 0.25f, 0.95f};
    const float* c = tilt < kLevelToleranceDeg ? ok : (tilt < 4 * kLevelToleranceDeg ? warn : bad);
    p.disc(cx + static_cast<float>(b.x()), cy + static_cast<float>(b.y()), bubble_r, c);
    char text[48];
    std::snprintf(text, sizeof text, "tilt %.1f deg", tilt);
    const float fg[4] = {0.96f, 0.96f, 0.94f, 1.0f};
    font.add_text(text, cx - font.width(text, 0) * 0.5f, cy - r - font.line_height(0) - 4, 0,
                  fg, out);
  }

  if (!scene.banner.empty()) {
    const float tw = font.width(scene.banner, 1);
    const float lh = font.line_height(1);
    const float x = (W - tw) * 0.5f, y = H * 0.42f;
    const float bg[4] = {0.05f, 0.06f, 0.08f, 0.75f};
    const float fg[4] = {1.0f, 0.92f, 0.55f, 1.0f};
    p.rect(x - 16, y - 10, x + tw + 16, y + lh + 10, bg);
    font.add_text(scene.banner, x, y, 1, fg, out);
  }
  if (const ScreenBox card = build_screens(scene, width, height, font, out, vessels_clear, pictures, label_boxes); !card.empty())
    drawn.push_back(card);
  if (scene.alert) {
    // Over everything (nothing matters more while the input is gone), at the top below the
    // tag ("DEMO"); moved down under the task's panels when it would cover their text,
    // unless that covers more of the panels, the vessels or runs off the screen.
    const float top = scene.tag.empty() ? 10 : 10 + font.line_height(1) + 14;
    std::vector<Vertex2D> trial;
    const ScreenBox at_top = build_alert(*scene.alert, width, height, font, trial, top);
    float below = top;
    for (const auto& d : drawn)
      if (d.x1 > at_top.x0 && d.x0 < at_top.x1 && d.y0 < at_top.y1) below = std::max(below, d.y1 + 8);
    const auto cost = [&](float y) {
      const ScreenBox b = moved(at_top, at_top.x0, y);
      float c = std::max(0.0f, b.y1 - bottom) * (b.x1 - b.x0) * 4;
      for (const auto& d : drawn) c += 2 * b.overlap(d);  // covered text is lost text
      for (const auto& k : keep_clear) c += b.overlap(k);
      return c;
    };
    const float y = below > top && cost(below) < cost(top) ? below : top;
    drawn.push_back(build_alert(*scene.alert, width, height, font, out, y));
  }
  return drawn;
}

}  // namespace pourlab::render
