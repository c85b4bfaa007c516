#pragma once
// HUD text: UTF-8 drawn from a one-channel glyph atlas at two sizes, as textured quads in
// window pixels. Printable ASCII of the first font is baked up front (stb_truetype); every
// other code point is baked into the atlas' free rows the first time it is measured or
// drawn, from the first font of the list that has it (DejaVu Sans for Latin, Greek and
// Cyrillic; Noto Sans CJK JP for kana and kanji), scaled to the same em. A code point no font
// has, or one that finds the atlas full, is drawn as a hollow box. Private to engine/render.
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
  /// Bakes the first of `ttf_paths` at `small_px` and `large_px` pixel heights; the others
  /// are fallbacks (a .ttc is read at its first face), skipped when missing. Throws
  /// RenderError naming the first font file when it is missing or unreadable.
  Font(const std::vector<std::string>& ttf_paths, float small_px, float large_px);
  Font(const std::string& ttf_path, float small_px, float large_px);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int atlas_width() const;
  int atlas_height() const;
  /// The atlas; it grows glyphs as text is measured or drawn (see revision()).
  const std::vector<unsigned char>& atlas() const;
  /// Counts the glyphs baked after construction: the atlas on the GPU is stale when the
  /// revision it was uploaded at differs.
  unsigned revision() const;
  /// Fonts loaded (the first one and the fallbacks found).
  int fonts_loaded() const;
  /// Line height of a size (0 small, 1 large), pixels.
  float line_height(int size) const;
  /// Width of UTF-8 `text` in pixels (the advance of each code point).
  float width(std::string_view text, int size) const;
  /// Appends the quads of UTF-8 `text` with its top-left corner at (x, y).
  void add_text(std::string_view text, float x, float y, int size, const float rgba[4],
                std::vector<Vertex2D>& out) const;
  /// Whether a font of the list has a glyph for `cp` (false: it is drawn as a box).
  bool covers(char32_t cp) const;
  /// Where in the atlas a solid white texel is (for untextured quads).
  void white_texel(float& u, float& v) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// The HUD's fonts as Debian installs them: DejaVu Sans (fonts-dejavu-core), then Noto Sans
/// CJK (fonts-noto-cjk) for Japanese.
std::vector<std::string> default_font_paths();
/// The first of them, the font that must be there.
std::string default_font_path();

}  // namespace pourlab::render
