#pragma once
// HUD text: DejaVu Sans (fonts-dejavu-core) baked by stb_truetype into a one-channel atlas
// at two sizes; text becomes textured quads in window pixels. Private to engine/render.
#include <string>
#include <string_view>
#include <vector>

namespace pourlab::render {

/// A 2D vertex in window pixels (origin top left) with atlas coordinates and colour.
struct Vertex2D {
  float x, y, u, v;
  float r, g, b, a;
};

class Font {
 public:
  /// Bakes the font at `small_px` and `large_px` pixel heights. Throws RenderError naming the
  /// font file when it is missing or unreadable.
  Font(const std::string& ttf_path, float small_px, float large_px);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int atlas_width() const;
  int atlas_height() const;
  const std::vector<unsigned char>& atlas() const;
  /// Line height of a size (0 small, 1 large), pixels.
  float line_height(int size) const;
  /// Width of `text` in pixels.
  float width(std::string_view text, int size) const;
  /// Appends the quads of `text` with its top-left corner at (x, y).
  void add_text(std::string_view text, float x, float y, int size, const float rgba[4],
                std::vector<Vertex2D>& out) const;
  /// Where in the atlas a solid white texel is (for untextured quads).
  void white_texel(float& u, float& v) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// The DejaVu Sans path Debian installs (fonts-dejavu-core).
std::string default_font_path();

}  // namespace pourlab::render
