// Font baking with stb_truetype (font.hpp).
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>

#include "render/font.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <unordered_map>

#include "core/utf8.hpp"
#include "render/render.hpp"

namespace pourlab::render {

namespace {
constexpr int kAtlas = 1024;
constexpr int kFirst = 32;  // printable ASCII, baked up front
constexpr int kCount = 95;

std::vector<unsigned char> read_ttf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), {});
  if (!in.good() && !in.eof()) ttf.clear();
  return ttf;
}

// Free atlas rows glyphs are baked into on demand, filled like stbtt_BakeFontBitmap fills
// its rectangle: left to right in rows as high as their tallest glyph, a texel apart.
struct Shelf {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the rectangle
  int x = 1, y = 0, bottom = 0;        // where the next glyph goes; the row's lowest texel
  bool place(int w, int h, int& gx, int& gy) {
    if (x + w + 1 >= x1) {
      y = bottom;
      x = x0 + 1;
    }
    if (y + h + 1 >= y1 || x + w + 1 >= x1) return false;
    gx = x;
    gy = y;
    x += w + 1;
    bottom = std::max(bottom, y + h + 1);
    return true;
  }
};
}  // namespace

struct Font::Impl {
  struct Face {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
    std::array<float, 2> scale{};  // per size, so that every face has the first one's em
  };
  std::vector<unsigned char> atlas = std::vector<unsigned char>(kAtlas * kAtlas, 0);
  std::vector<Face> faces;
  std::array<std::array<stbtt_bakedchar, kCount>, 2> ascii{};
  std::array<stbtt_bakedchar, 2> box{};  // the missing glyph, per size
  std::unordered_map<std::uint64_t, stbtt_bakedchar> baked;  // (size, code point) -> glyph
  std::array<Shelf, 2> spare{};
  std::array<float, 2> px{};
  unsigned revision = 0;

  bool place(int size, int w, int h, int& gx, int& gy) {
    return spare[size].place(w, h, gx, gy) || spare[1 - size].place(w, h, gx, gy);
  }

  // A hollow rectangle on the baseline, half an em wide: visibly "a character is missing here".
  stbtt_bakedchar bake_box(int size) {
    const float p = px[size];
    const int w = static_cast<int>(std::lround(p * 0.45f)), h = static_cast<int>(std::lround(p * 0.7f));
    const int line = std::max(1, static_cast<int>(std::lround(p / 18.0f)));
    int gx = 0, gy = 0;
    stbtt_bakedchar c{};
    if (!place(size, w, h, gx, gy)) return c;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (x < line || y < line || x >= w - line || y >= h - line) atlas[(gy + y) * kAtlas + gx + x] = 255;
    const float side = std::round(p * 0.06f);
    c = {static_cast<unsigned short>(gx), static_cast<unsigned short>(gy), static_cast<unsigned short>(gx + w),
         static_cast<unsigned short>(gy + h), side, static_cast<float>(-h), static_cast<float>(w) + 2 * side};
    return c;
  }

  // Bakes `cp` from the first face that has it; the box when none does or the atlas is full.
  stbtt_bakedchar bake(char32_t cp, int size) {
    for (Face& f : faces) {
      const int g = stbtt_FindGlyphIndex(&f.info, static_cast<int>(cp));
      if (g == 0) continue;
      const float s = f.scale[size];
      int advance = 0, lsb = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      stbtt_GetGlyphHMetrics(&f.info, g, &advance, &lsb);
      stbtt_GetGlyphBitmapBox(&f.info, g, s, s, &x0, &y0, &x1, &y1);
      int gx = 0, gy = 0;
      if (!place(size, x1 - x0, y1 - y0, gx, gy)) return box[size];
      stbtt_MakeGlyphBitmap(&f.info, atlas.data() + gy * kAtlas + gx, x1 - x0, y1 - y0, kAtlas, s, s, g);
      ++revision;
      return {static_cast<unsigned short>(gx), static_cast<unsigned short>(gy),
              static_cast<unsigned short>(gx + x1 - x0), static_cast<unsigned short>(gy + y1 - y0),
              static_cast<float>(x0), static_cast<float>(y0), s * static_cast<float>(advance)};
    }
    return box[size];
  }

  const stbtt_bakedchar& glyph(char32_t cp, int size) {
    // ASCII control characters keep their old '?' (they are never meant to be drawn).
    if (cp < 0x80) return ascii[size][(cp >= kFirst && cp < kFirst + kCount) ? cp - kFirst : '?' - kFirst];
    const std::uint64_t key = (static_cast<std::uint64_t>(size) << 32) | cp;
    auto it = baked.find(key);
    if (it == baked.end()) it = baked.emplace(key, bake(cp, size)).first;
    return it->second;
  }
};

std::vector<std::string> default_font_paths() {
  return {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc"};
}
std::string default_font_path() { return default_font_paths().front(); }

Font::Font(const std::string& ttf_path, float small_px, float large_px)
    : Font(std::vector<std::string>{ttf_path}, small_px, large_px) {}

Font::Font(const std::vector<std::string>& ttf_paths, float small_px, float large_px) : impl_(new Impl) {
  const std::string& first = ttf_paths.empty() ? std::string() : ttf_paths.front();
  std::vector<unsigned char> ttf = ttf_paths.empty() ? std::vector<unsigned char>{} : read_ttf(first);
  if (ttf.empty()) {
    delete impl_;
    throw RenderError(first + ": cannot read the HUD font (install fonts-dejavu-core)");
  }
  impl_->px = {small_px, large_px};
  // Small glyphs in the top half of the atlas, large ones in the bottom half; what ASCII
  // leaves free in each half takes the glyphs baked later.
  const int half = kAtlas / 2;
  for (int s = 0; s < 2; ++s) {
    const int top = s * half;
    const int rows = stbtt_BakeFontBitmap(ttf.data(), 0, impl_->px[s], impl_->atlas.data() + top * kAtlas, kAtlas,
                                          half, kFirst, kCount, impl_->ascii[s].data());
    if (rows <= 0) {
      delete impl_;
      throw RenderError(first + ": not a TrueType font stb_truetype can read");
    }
    for (auto& c : impl_->ascii[s]) {  // make glyph rows relative to the whole atlas
      c.y0 = static_cast<unsigned short>(c.y0 + top);
      c.y1 = static_cast<unsigned short>(c.y1 + top);
    }
    // The last rows of the atlas hold the white texel (below), kept clear of glyphs.
    Shelf& f = impl_->spare[s];
    f.x0 = 0;
    f.x1 = kAtlas;
    f.y0 = f.y = f.bottom = top + rows;
    f.y1 = s == 0 ? half : kAtlas - 3;
    f.x = 1;
  }
  for (std::size_t i = 0; i < ttf_paths.size(); ++i) {
    Impl::Face face;
    face.data = i == 0 ? std::move(ttf) : read_ttf(ttf_paths[i]);
    const int offset = face.data.empty() ? -1 : stbtt_GetFontOffsetForIndex(face.data.data(), 0);
    if (offset < 0 || !stbtt_InitFont(&face.info, face.data.data(), offset)) continue;  // a fallback not installed
    impl_->faces.push_back(std::move(face));
  }
  if (impl_->faces.empty()) {
    delete impl_;
    throw RenderError(first + ": not a TrueType font stb_truetype can read");
  }
  // The first face's scale for a pixel height, and the em that gives: the fallbacks take the
  // same em, so a kana stands as tall as an 'M' beside it.
  stbtt_fontinfo& lead = impl_->faces.front().info;
  for (int s = 0; s < 2; ++s) {
    const float lead_scale = stbtt_ScaleForPixelHeight(&lead, impl_->px[s]);
    const float em_px = lead_scale / stbtt_ScaleForMappingEmToPixels(&lead, 1.0f);
    for (auto& f : impl_->faces) f.scale[s] = stbtt_ScaleForMappingEmToPixels(&f.info, em_px);
    impl_->faces.front().scale[s] = lead_scale;
  }
  // A 2x2 block of white in the bottom-right corner for solid quads.
  for (int y = kAtlas - 2; y < kAtlas; ++y)
    for (int x = kAtlas - 2; x < kAtlas; ++x) impl_->atlas[y * kAtlas + x] = 255;
  for (int s = 0; s < 2; ++s) impl_->box[s] = impl_->bake_box(s);
}

Font::~Font() { delete impl_; }

int Font::atlas_width() const { return kAtlas; }
int Font::atlas_height() const { return kAtlas; }
const std::vector<unsigned char>& Font::atlas() const { return impl_->atlas; }
unsigned Font::revision() const { return impl_->revision; }
int Font::fonts_loaded() const { return static_cast<int>(impl_->faces.size()); }
float Font::line_height(int size) const { return impl_->px[size] * 1.25f; }

void Font::white_texel(float& u, float& v) const {
  u = (kAtlas - 1.0f) / kAtlas;
  v = (kAtlas - 1.0f) / kAtlas;
}

bool Font::covers(char32_t cp) const {
  for (auto& f : impl_->faces)
    if (stbtt_FindGlyphIndex(&f.info, static_cast<int>(cp)) != 0) return true;
  return false;
}

float Font::width(std::string_view text, int size) const {
  float w = 0;
  for (std::size_t i = 0; i < text.size();) w += impl_->glyph(next_code_point(text, i), size).xadvance;
  return w;
}

void Font::add_text(std::string_view text, float x, float y, int size, const float rgba[4],
                    std::vector<Vertex2D>& out) const {
  float cx = x;
  float cy = y + impl_->px[size] * 0.8f;  // baseline below the top edge
  for (std::size_t i = 0; i < text.size();) {
    const stbtt_bakedchar& g = impl_->glyph(next_code_point(text, i), size);
    // stbtt_GetBakedQuad wants the atlas height of the part baked; we pass the full atlas
    // and glyph rows already offset, so texture coordinates come out right.
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(&g, kAtlas, kAtlas, 0, &cx, &cy, &q, 1);
    const Vertex2D a{q.x0, q.y0, q.s0, q.t0, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D b{q.x1, q.y0, q.s1, q.t0, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D c{q.x1, q.y1, q.s1, q.t1, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D d{q.x0, q.y1, q.s0, q.t1, rgba[0], rgba[1], rgba[2], rgba[3]};
    out.insert(out.end(), {a, b, c, a, c, d});
  }
}

}  // namespace pourlab::render
