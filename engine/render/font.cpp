// Font baking with stb_truetype (font.hpp).
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>

#include "render/font.hpp"

#include <array>
#include <fstream>
#include <iterator>

#include "render/render.hpp"

namespace pourlab::render {

namespace {
constexpr int kAtlas = 1024;
constexpr int kFirst = 32;  // printable ASCII
constexpr int kCount = 95;
}  // namespace

struct Font::Impl {
  std::vector<unsigned char> atlas = std::vector<unsigned char>(kAtlas * kAtlas, 0);
  std::array<std::array<stbtt_bakedchar, kCount>, 2> chars{};
  std::array<float, 2> px{};
  std::array<int, 2> top{};  // atlas row where each size starts
};

std::string default_font_path() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

Font::Font(const std::string& ttf_path, float small_px, float large_px) : impl_(new Impl) {
  std::ifstream in(ttf_path, std::ios::binary);
  std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), {});
  if (!in.good() && !in.eof()) ttf.clear();
  if (ttf.empty()) {
    delete impl_;
    throw RenderError(ttf_path + ": cannot read the HUD font (install fonts-dejavu-core)");
  }
  impl_->px = {small_px, large_px};
  // Small glyphs in the top half of the atlas, large ones in the bottom half.
  const int half = kAtlas / 2;
  for (int s = 0; s < 2; ++s) {
    impl_->top[s] = s * half;
    const int rows = stbtt_BakeFontBitmap(ttf.data(), 0, impl_->px[s],
                                          impl_->atlas.data() + s * half * kAtlas, kAtlas, half,
                                          kFirst, kCount, impl_->chars[s].data());
    if (rows == 0) {
      delete impl_;
      throw RenderError(ttf_path + ": not a TrueType font stb_truetype can read");
    }
    for (auto& c : impl_->chars[s]) {  // make glyph rows relative to the whole atlas
      c.y0 = static_cast<unsigned short>(c.y0 + impl_->top[s]);
      c.y1 = static_cast<unsigned short>(c.y1 + impl_->top[s]);
    }
  }
  // A 2x2 block of white in the bottom-right corner for solid quads.
  for (int y = kAtlas - 2; y < kAtlas; ++y)
    for (int x = kAtlas - 2; x < kAtlas; ++x) impl_->atlas[y * kAtlas + x] = 255;
}

Font::~Font() { delete impl_; }

int Font::atlas_width() const { return kAtlas; }
int Font::atlas_height() const { return kAtlas; }
const std::vector<unsigned char>& Font::atlas() const { return impl_->atlas; }
float Font::line_height(int size) const { return impl_->px[size] * 1.25f; }

void Font::white_texel(float& u, float& v) const {
  u = (kAtlas - 1.0f) / kAtlas;
  v = (kAtlas - 1.0f) / kAtlas;
}

float Font::width(std::string_view text, int size) const {
  float w = 0;
  for (unsigned char ch : text) {
    const int i = (ch >= kFirst && ch < kFirst + kCount) ? ch - kFirst : '?' - kFirst;
    w += impl_->chars[size][i].xadvance;
  }
  return w;
}

void Font::add_text(std::string_view text, float x, float y, int size, const float rgba[4],
                    std::vector<Vertex2D>& out) const {
  float cx = x;
  float cy = y + impl_->px[size] * 0.8f;  // baseline below the top edge
  for (unsigned char ch : text) {
    const int i = (ch >= kFirst && ch < kFirst + kCount) ? ch - kFirst : '?' - kFirst;
    // stbtt_GetBakedQuad wants the atlas height of the part baked; we pass the full atlas
    // and glyph rows already offset, so texture coordinates come out right.
    stbtt_aligned_quad q;
    stbtt_GetBakedQuad(impl_->chars[size].data(), kAtlas, kAtlas, i, &cx, &cy, &q, 1);
    const Vertex2D a{q.x0, q.y0, q.s0, q.t0, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D b{q.x1, q.y0, q.s1, q.t0, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D c{q.x1, q.y1, q.s1, q.t1, rgba[0], rgba[1], rgba[2], rgba[3]};
    const Vertex2D d{q.x0, q.y1, q.s0, q.t1, rgba[0], rgba[1], rgba[2], rgba[3]};
    out.insert(out.end(), {a, b, c, a, c, d});
  }
}

}  // namespace pourlab::render
