#pragma once
// Flat 2D shapes and text as HUD vertices (window pixels, origin top left): what the HUD and
// the screen cards are drawn with. Pure CPU. Private to engine/render.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "render/font.hpp"
#include "render/render.hpp"
#include "render/screen_box.hpp"

namespace pourlab::render {

/// A picture in the 2D layer: the six vertices from `first` (a quad, uv 0..1 over it) are
/// drawn with `image` as their texture instead of the font atlas, in the layer's order (what
/// is painted after them covers them).
struct PictureRun {
  std::size_t first = 0;
  std::shared_ptr<const Image> image;
};

struct Painter {
  const Font& font;
  std::vector<Vertex2D>& out;
  /// Where picture() records its runs; null: pictures are not drawn (the layer is text only).
  std::vector<PictureRun>* pictures = nullptr;
  float wu = 0, wv = 0;  // the atlas' white texel: solid colour

  Painter(const Font& f, std::vector<Vertex2D>& o, std::vector<PictureRun>* p = nullptr)
      : font(f), out(o), pictures(p) {
    font.white_texel(wu, wv);
  }

  void tri(float x0, float y0, float x1, float y1, float x2, float y2, const float c[4]);
  void rect(float x0, float y0, float x1, float y1, const float c[4]);
  void disc(float cx, float cy, float r, const float c[4]);
  void ring(float cx, float cy, float r, float w, const float c[4]);
  /// A straight segment `w` pixels wide (a quad along it).
  void line(float x0, float y0, float x1, float y1, float w, const float c[4]);
  /// `image` stretched over the rectangle (nothing when it is null or pictures are not kept).
  void picture(const std::shared_ptr<const Image>& image, float x0, float y0, float x1, float y1);
  void text(std::string_view s, float x, float y, int size, const float c[4]) { font.add_text(s, x, y, size, c, out); }
  /// A block of lines on a translucent panel; `right` aligns it to the right edge at x.
  void panel(const std::vector<std::string>& lines, float x, float y, bool right, int size);
  /// The box panel() would fill (without drawing).
  ScreenBox panel_box(const std::vector<std::string>& lines, float x, float y, bool right, int size) const;
};

/// `text` broken into lines no wider than `width` pixels at `size`: greedy at spaces and
/// beside wide (CJK) characters, never before closing punctuation; a word wider than the line
/// is cut, between characters, where it stops fitting.
std::vector<std::string> wrap_pixels(const Font& font, const std::string& text, int size, float width);

/// `text` as one line no wider than `width` pixels at `size`: itself when it fits, else cut
/// where wrap_pixels would end its first line, with an ellipsis.
std::string fit_line(const Font& font, const std::string& text, int size, float width);

}  // namespace pourlab::render
